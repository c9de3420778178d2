// `bladesail aero SECTION.json --out DIR`: one airfoil section under prescribed
// motion. Writes DIR/loads.csv (t_s,alpha_deg,cl,cd,cm,cn,cc) and prints a
// one-line summary, or the summary as JSON with --json. Writes nothing else.
#include <filesystem>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "aero/section_driver.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "core/output_file.hpp"

namespace bladesail::cli {

namespace {

void write_loads_csv(const std::filesystem::path& file, const aero::SectionRun& run) {
  AtomicFile csv(file);
  std::ostream& out = csv.stream();
  out << "t_s,alpha_deg,cl,cd,cm,cn,cc\n";
  out.precision(10);
  for (const auto& s : run.samples) {
    out << s.t_s << ',' << s.alpha_deg << ',' << s.cl << ',' << s.cd << ',' << s.cm << ',' << s.cn
        << ',' << s.cc << '\n';
  }
  csv.commit();
}

}  // namespace

void add_aero_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::string file, out;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "aero",
      "One airfoil section under prescribed pitch/plunge/ramp/step motion (kind \"section\"): "
      "writes DIR/loads.csv and prints max cn, min cm and loop areas.");
  cmd->add_option("section", options->file, "Section file (kind \"section\")")->required();
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", options->json, "Print the summary as JSON on stdout");
  cmd->callback([&io, &action, options] {
    action = [&io, options] {
      const aero::SectionCase c = aero::load_section_case(options->file);
      prepare_output_dir(options->out, "--out");
      const aero::SectionRun run = aero::run_section(c);
      const std::filesystem::path csv = std::filesystem::path(options->out) / "loads.csv";
      write_loads_csv(csv, run);
      if (options->json) {
        nlohmann::json j = run.summary.to_json();
        j["name"] = c.name;
        j["loads_csv"] = csv.string();
        io.out << j.dump(2) << "\n";
      } else {
        io.out << c.name << ": " << run.summary.one_line() << " -> " << csv.string() << "\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace bladesail::cli
