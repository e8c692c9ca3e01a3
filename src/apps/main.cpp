// episervo: the command line. Thin: parse arguments, call the io library, map errors to exit statuses.
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "episervo/io/run_command.h"
#include "episervo/io/scenario_yaml.h"

int main(int argc, char** argv) {
  namespace io = episervo::io;
  CLI::App app{"episervo: epipolar visual servoing of differential-drive robots\n"
               "(commuted sliding-mode law of Becerra & Sagues)"};
  app.require_subcommand(1);

  io::RunOptions run_options;
  bool no_progress = false;
  CLI::App* run = app.add_subcommand("run", "Run one scenario; writes config.resolved.yaml, log.csv, summary.json");
  run->add_option("SCENARIO", run_options.scenario_path, "scenario file (YAML)")->required();
  run->add_option("--set", run_options.overrides, "override a key: --set robot.initial_pose=[7,-18,9] (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--out", run_options.out_dir, "output directory (default: out/<scenario name>)");
  run->add_flag("--no-progress", no_progress, "no progress line, even on a terminal");

  CLI::App* keys = app.add_subcommand("keys", "Print every scenario key with its default, unit and meaning (Markdown)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return io::kExitBadInput;
  }

  if (*run) {
    run_options.progress = !no_progress;
    return io::runScenario(run_options, std::cout, std::cerr);
  }
  if (*keys) {
    std::cout << io::scenarioKeysMarkdown();
    return io::kExitOk;
  }
  return io::kExitBadInput;
}
