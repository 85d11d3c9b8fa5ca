// A stand-alone `tandem sweep` for the tests (built by optimizers/sweep/CMakeLists.txt): the same
// command and options as the tandem executable's subcommand, without depending on app/main.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/sweep_command.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tandem sweep driver (tests)"};
  app.require_subcommand(1);
  tandem::app::SweepCommandOptions options;
  tandem::app::add_sweep_subcommand(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  try {
    return tandem::app::sweep_command(options);
  } catch (const tandem::InputError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  }
}
