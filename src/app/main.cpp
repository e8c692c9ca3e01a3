// episervo: the command line. Thin: parse the arguments, call the subcommand (src/app/*_command.cpp).
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/compare_command.h"
#include "episervo/app/interrupt.h"
#include "episervo/app/keys_command.h"
#include "episervo/app/merge_command.h"
#include "episervo/app/plot_command.h"
#include "episervo/app/reproduce_command.h"
#include "episervo/app/run_command.h"
#include "episervo/app/sweep_command.h"
#include "episervo/app/version.h"

namespace {

namespace app = episervo::app;

struct RunArguments {
  app::RunOptions options;
  bool no_progress = false, plots = false;
  CLI::App* command = nullptr;

  explicit RunArguments(CLI::App& cli) {
    command = cli.add_subcommand("run", "Run one scenario; writes config.resolved.yaml, log.csv, summary.json");
    command->add_option("SCENARIO", options.scenario_path, "scenario file (YAML)")->required();
    command->add_option("--set", options.overrides, "override a key: --set robot.initial_pose=[7,-18,9] (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_option("--out", options.out_dir, "output directory (default: out/<scenario name>)");
    command->add_flag("--no-progress", no_progress, "no progress line, even on a terminal");
    command->add_flag("--plots", plots,
                      "also write the figures in DIR/plots/ (gnuplot; same as --set output.plots=true)");
  }
  int execute() {
    options.progress = !no_progress;
    if (plots) options.overrides.push_back("output.plots=true");  // applied last: forces plots on
    return app::runScenario(options, std::cout, std::cerr);
  }
};

struct SweepArguments {
  app::SweepOptions options;
  bool no_progress = false;
  CLI::App* command = nullptr;

  explicit SweepArguments(CLI::App& cli) {
    command =
        cli.add_subcommand("sweep", "Run the trials of a sweep file in parallel; writes trials.csv, summary.json");
    command->add_option("SWEEP", options.sweep_path, "sweep file (YAML)")->required();
    command->add_option("--out", options.out_dir, "output directory (default: out/<sweep name>[.shard-I-of-N])");
    command->add_option("--jobs,-j", options.jobs, "worker threads (default: the number of cores)")
        ->check(CLI::PositiveNumber);
    command->add_option("--shard", options.shard,
                        "run the trials with id mod N = I (default: the Slurm array task's, else 0/1)");
    command->add_flag("--keep-runs", options.keep_runs, "also write each trial's run directory in DIR/runs/");
    command->add_flag("--no-progress", no_progress, "no progress output");
    command->add_flag("--check", options.check_only, "validate the sweep file and print the plan; run nothing");
  }
  int execute() {
    options.progress = !no_progress;
    return app::runSweep(options, std::cout, std::cerr);
  }
};

struct CompareArguments {
  app::CompareOptions options;
  bool no_progress = false;
  CLI::App* command = nullptr;

  explicit CompareArguments(CLI::App& cli) {
    command = cli.add_subcommand(
        "compare", "Run several controllers on the same trials; writes compare.md, compare.csv, figures/");
    command->add_option("COMPARE", options.compare_path, "comparison file (YAML)")->required();
    command->add_option("--out", options.out_dir, "output directory (default: out/<name>)");
    command->add_option("--jobs,-j", options.jobs, "worker threads (default: the number of cores)")
        ->check(CLI::PositiveNumber);
    command->add_option("--set", options.overrides, "override a key for every controller (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_flag("--no-progress", no_progress, "no progress output");
  }
  int execute() {
    options.progress = !no_progress;
    return app::runCompare(options, std::cout, std::cerr);
  }
};

struct MergeArguments {
  app::MergeOptions options;
  CLI::App* command = nullptr;

  explicit MergeArguments(CLI::App& cli) {
    command = cli.add_subcommand("merge", "Combine the output directories of a sweep's shards");
    command->add_option("DIR", options.inputs, "shard output directories")->required();
    command->add_option("--out", options.out_dir, "output directory")->required();
  }
  int execute() { return app::mergeSweeps(options, std::cout, std::cerr); }
};

struct ReproduceArguments {
  app::ReproduceOptions options;
  CLI::App* command = nullptr;

  explicit ReproduceArguments(CLI::App& cli) {
    command = cli.add_subcommand(
        "reproduce", "Run every simulation of the paper's Section VI; writes DIR/runs/, DIR/figures/, DIR/report.md");
    command->add_option("--out", options.out_dir, "output directory (default: out/reproduce)");
    command->add_flag("--quick", options.quick, "coarser steps (dt = 20 ms, camera at 10 Hz): well under a minute");
    command->add_option("--source-dir", options.source_dir,
                        "source tree holding config/scenarios/ and scenes/ (default: the one episervo was built from)");
    command->add_option("--jobs,-j", options.jobs, "runs in parallel (default: the number of cores)")
        ->check(CLI::PositiveNumber);
  }
  int execute() { return app::runReproduce(options, std::cout, std::cerr); }
};

struct PlotArguments {
  app::PlotCommandOptions options;
  CLI::App* command = nullptr;

  explicit PlotArguments(CLI::App& cli) {
    command = cli.add_subcommand("plot",
                                 "Draw the figures of an existing run folder "
                                 "into RUN_DIR/plots/ (gnuplot)");
    command->add_option("RUN_DIR", options.run_dir, "run folder (holding log.csv)")->required();
  }
  int execute() { return app::plotRun(options, std::cout, std::cerr); }
};

}  // namespace

int main(int argc, char** argv) {
  app::setCommandLine(argc, argv);
  app::installInterruptHandlers();
  CLI::App cli{
      "episervo: epipolar visual servoing of differential-drive robots\n"
      "(commuted sliding-mode law of Becerra & Sagues)"};
  cli.set_version_flag("--version", std::string("episervo ") + app::versionText());
  cli.require_subcommand(1);
  RunArguments run(cli);
  SweepArguments sweep(cli);
  MergeArguments merge(cli);
  CompareArguments compare(cli);
  ReproduceArguments reproduce(cli);
  PlotArguments plot(cli);
  CLI::App* keys = cli.add_subcommand("keys", "Print every scenario key with its default, unit and meaning (Markdown)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return app::kExitBadInput;
  }
  if (*run.command) return run.execute();
  if (*sweep.command) return sweep.execute();
  if (*merge.command) return merge.execute();
  if (*compare.command) return compare.execute();
  if (*reproduce.command) return reproduce.execute();
  if (*plot.command) return plot.execute();
  if (*keys) return app::printKeys(std::cout);
  return app::kExitBadInput;
}
