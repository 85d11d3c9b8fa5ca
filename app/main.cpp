// tandem: stability-and-control design convergence for tandem-wing eVTOL aircraft
// (Schoser, Cuadrat-Grzybowski, Castro, AIAA SciTech 2022).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/optimize_command.hpp"
#include "app/sweep_command.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tandem: preliminary stability-and-control design of tandem-wing eVTOL aircraft"};
  app.set_version_flag("--version", tandem::kVersion);
  app.require_subcommand(1);
  bool verbose = false, quiet = false;
  app.add_flag("-v,--verbose", verbose, "log every step (debug level)");
  app.add_flag("-q,--quiet", quiet, "log warnings and errors only");

  tandem::app::ConvergeOptions converge;
  auto* converge_cmd = app.add_subcommand("converge", "converge a design from a JSON config");
  converge_cmd->add_option("config", converge.config_path, "config file (JSON)")->required();
  converge_cmd->add_option("-o,--output", converge.output_path, "write the result as JSON here");
  converge_cmd->add_option("--warm-start", converge.warm_start_path,
                           "start from the outputs of a previous result JSON");
  converge_cmd->add_flag("--all", converge.all,
                         "print every constraint and every output, not one screen");

  std::string discipline, input_path;
  auto* eval_cmd = app.add_subcommand("eval", "evaluate one discipline on its own");
  eval_cmd->add_option("discipline", discipline, "discipline name (see tandem list)")->required();
  eval_cmd->add_option("input", input_path, "its inputs as JSON (keys of its config section)")
      ->required();

  std::string optimize_config;
  std::optional<std::string> optimize_output;
  auto* optimize_cmd = app.add_subcommand(
      "optimize", "optimise design variables of a config (its \"optimization\" section)");
  optimize_cmd->add_option("config", optimize_config, "config file (JSON)")->required();
  optimize_cmd->add_option("-o,--output", optimize_output, "write the result as JSON here");

  tandem::app::SweepCommandOptions sweep;
  auto* sweep_cmd = tandem::app::add_sweep_subcommand(app, sweep);

  std::optional<std::string> list_config;
  auto* list_cmd = app.add_subcommand("list", "list every discipline with its inputs and outputs");
  list_cmd->add_option("config", list_config,
                       "take the structure (items, rotors) from this config");

  // The first word that is not an option must name a command; CLI11 alone would only say that
  // a subcommand is required, without naming the word it did not know.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.starts_with("-")) continue;
    std::vector<std::string> names;
    for (const auto* command : app.get_subcommands({})) names.push_back(command->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) break;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::cerr << "error: unknown command \"" << word << "\"" << tandem::did_you_mean(word, names)
              << " (the commands are " << list << "; see tandem --help)\n";
    return tandem::app::kExitBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : tandem::app::kExitBadInput;
  }

  auto logger = spdlog::stderr_color_mt("tandem");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(verbose ? spdlog::level::debug
                            : (quiet ? spdlog::level::warn : spdlog::level::info));

  try {
    if (*converge_cmd) return tandem::app::converge_command(converge);
    if (*eval_cmd) return tandem::app::eval_command(discipline, input_path);
    if (*optimize_cmd) return tandem::app::optimize_command(optimize_config, optimize_output);
    if (*sweep_cmd) return tandem::app::sweep_command(sweep);
    if (*list_cmd) return tandem::app::list_command(list_config);
  } catch (const tandem::InputError& error) {
    spdlog::error("{}", error.what());
    return tandem::app::kExitBadInput;
  } catch (const tandem::AnalysisError& error) {
    spdlog::error("{}", error.what());
    return tandem::app::kExitNotConverged;
  } catch (const std::exception& error) {
    spdlog::critical("internal error (please report it): {}", error.what());
    return 1;
  }
  return tandem::app::kExitOk;
}
