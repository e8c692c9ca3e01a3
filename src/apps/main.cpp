// episervo: the command line. Thin: parse arguments, call the io library, map errors to exit statuses.
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "episervo/io/reproduce.h"
#include "episervo/io/run_command.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/sweep.h"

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
  bool plots = false;
  run->add_flag("--plots", plots, "also write the figures in DIR/plots/ (gnuplot; same as --set output.plots=true)");

  io::SweepOptions sweep_options;
  bool sweep_no_progress = false;
  CLI::App* sweep = app.add_subcommand("sweep", "Run the trials of a sweep file in parallel; writes trials.csv, summary.json");
  sweep->add_option("SWEEP", sweep_options.sweep_path, "sweep file (YAML)")->required();
  sweep->add_option("--out", sweep_options.out_dir, "output directory (default: out/<sweep name>[.shard-I-of-N])");
  sweep->add_option("--jobs,-j", sweep_options.jobs, "worker threads (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--shard", sweep_options.shard,
                    "run the trials with id mod N = I (default: the Slurm array task's, else 0/1)");
  sweep->add_flag("--keep-runs", sweep_options.keep_runs, "also write each trial's run directory in DIR/runs/");
  sweep->add_flag("--no-progress", sweep_no_progress, "no progress output");
  sweep->add_flag("--check", sweep_options.check_only, "validate the sweep file and print the plan; run nothing");

  io::MergeOptions merge_options;
  CLI::App* merge = app.add_subcommand("merge", "Combine the output directories of a sweep's shards");
  merge->add_option("DIR", merge_options.inputs, "shard output directories")->required();
  merge->add_option("--out", merge_options.out_dir, "output directory")->required();

  io::ReproduceOptions repro_options;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "Run every simulation of the paper's Section VI; writes DIR/runs/, DIR/figures/, DIR/report.md");
  reproduce->add_option("--out", repro_options.out_dir, "output directory (default: out/reproduce)");
  reproduce->add_flag("--quick", repro_options.quick, "coarser steps (dt = 20 ms, camera at 10 Hz): well under a minute");
  reproduce->add_option("--source-dir", repro_options.source_dir,
                        "source tree holding config/scenarios/ and scenes/ (default: the one episervo was built from)");
  reproduce->add_option("--jobs,-j", repro_options.jobs, "runs in parallel (default: the number of cores)")
      ->check(CLI::PositiveNumber);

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
    if (plots) run_options.overrides.push_back("output.plots=true");  // applied last: forces plots on
    return io::runScenario(run_options, std::cout, std::cerr);
  }
  if (*sweep) {
    sweep_options.progress = !sweep_no_progress;
    return io::runSweep(sweep_options, std::cout, std::cerr);
  }
  if (*merge) return io::mergeSweeps(merge_options, std::cout, std::cerr);
  if (*reproduce) return io::runReproduce(repro_options, std::cout, std::cerr);
  if (*keys) {
    std::cout << io::scenarioKeysMarkdown();
    return io::kExitOk;
  }
  return io::kExitBadInput;
}
