// `bladesail validate FILE...`: checks any JSON input, and the files it refers to.
#include <ostream>

#include <nlohmann/json.hpp>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/input_kinds.hpp"

namespace bladesail::cli {

void add_validate_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::vector<std::string> files;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("validate",
                                     "Check rotor, case, SHOL, study and regression files (kind "
                                     "from the top-level \"kind\" key) and the "
                                     "files they refer to. Exit 0 if all are valid, 2 otherwise.");
  cmd->add_option("files", options->files, "Input files")->required();
  cmd->add_flag("--json", options->json, "Print a machine-readable report on stdout");
  cmd->callback([&io, &action, options] {
    action = [&io, options] {
      nlohmann::json report = nlohmann::json::array();
      bool all_valid = true;
      for (const auto& file : options->files) {
        const auto issues = validate_file(file);
        all_valid = all_valid && issues.empty();
        nlohmann::json entry{
            {"file", file}, {"valid", issues.empty()}, {"issues", nlohmann::json::array()}};
        for (const auto& issue : issues) {
          entry["issues"].push_back(
              {{"file", issue.file}, {"pointer", issue.pointer}, {"message", issue.message}});
          if (!options->json) io.err << issue.str() << "\n";
        }
        if (!options->json && issues.empty()) io.out << file << ": valid\n";
        report.push_back(entry);
      }
      if (options->json)
        io.out << nlohmann::json{{"files", report}, {"valid", all_valid}}.dump(2) << "\n";
      return all_valid ? kExitOk : kExitBadInput;
    };
  });
}

}  // namespace bladesail::cli
