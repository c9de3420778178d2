#include "cli/app.hpp"

#include <filesystem>
#include <new>
#include <ostream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace bladesail::cli {

namespace {

/// Parses the command line and runs the command chosen.
int run_parsed(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "bladesail: transient aeroelastic analysis and design of shipboard rotor "
      "engagement and disengagement (blade sailing)",
      "bladesail"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("bladesail ") + program_version());
  const Streams io{out, err};
  Action action;
  add_validate_command(app, io, action);
  add_modal_command(app, io, action);
  add_aero_command(app, io, action);
  add_run_command(app, io, action);
  add_shol_command(app, io, action);
  add_study_command(app, io, action);
  add_regress_command(app, io, action);
  add_report_command(app, io, action);

  // CLI11 wants argv without the program name, in reverse order.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    err << "bladesail: " << e.what() << "\nRun `bladesail --help` for usage.\n";
    return kExitBadInput;
  }
  return action ? action() : kExitBadInput;
}

}  // namespace

int run_guarded(const std::function<int()>& body, std::ostream& err) {
  try {
    return body();
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    err << "bladesail: " << e.what() << "\n";
    return kExitFailed;
  } catch (const ComputationError& e) {
    err << "computation failed: " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::bad_alloc&) {
    err << "bladesail: out of memory (try fewer --threads or a smaller problem)\n";
    return kExitFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "bladesail: file system error: " << e.what() << "\n";
    return kExitFailed;
  } catch (const nlohmann::json::exception& e) {
    // Validated inputs never get here; a value the schemas let through does.
    err << "bladesail: an input holds a JSON value the program could not use (" << e.what()
        << "); please report it if `bladesail validate` accepts the file\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "bladesail: internal error: " << e.what() << "\n";
    return kExitFailed;
  } catch (...) {
    err << "bladesail: internal error: an unknown exception\n";
    return kExitFailed;
  }
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return run_guarded([&] { return run_parsed(args, out, err); }, err);
}

}  // namespace bladesail::cli
