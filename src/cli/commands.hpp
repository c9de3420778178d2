// Registration of the subcommands on the CLI11 application. Each command
// lives in its own file and adds itself with one of these functions; the
// `action` it stores runs after parsing and returns the exit code.
#pragma once

#include <functional>
#include <iosfwd>

#include <CLI/CLI.hpp>

namespace bladesail::cli {

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

using Action = std::function<int()>;

void add_validate_command(CLI::App& app, const Streams& io, Action& action);
void add_modal_command(CLI::App& app, const Streams& io, Action& action);    // modal_command.cpp
void add_aero_command(CLI::App& app, const Streams& io, Action& action);     // aero_command.cpp
void add_run_command(CLI::App& app, const Streams& io, Action& action);      // run_command.cpp
void add_shol_command(CLI::App& app, const Streams& io, Action& action);     // shol_command.cpp
void add_study_command(CLI::App& app, const Streams& io, Action& action);    // study_command.cpp
void add_regress_command(CLI::App& app, const Streams& io, Action& action);  // regress_command.cpp
void add_report_command(CLI::App& app, const Streams& io, Action& action);   // report_command.cpp

}  // namespace bladesail::cli
