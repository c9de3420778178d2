#include "cli/app.hpp"

#include <ostream>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace bladesail::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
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
  add_planned_commands(app, io, action);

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
  try {
    return action ? action() : kExitBadInput;
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const ComputationError& e) {
    err << "computation failed: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace bladesail::cli
