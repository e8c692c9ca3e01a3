#pragma once
/// \file run_command.h
/// \brief `episervo run`: load a scenario, simulate, write the run folder.

#include <ostream>
#include <string>
#include <vector>

#include "episervo/app/exit_status.h"
#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace app {

struct RunOptions {
  std::string scenario_path;           ///< SCENARIO.yaml
  std::vector<std::string> overrides;  ///< `--set KEY=VALUE`, in order
  std::string out_dir;                 ///< `--out DIR`; empty: defaultRunFolder(scenario name)
  bool progress = true;                ///< progress line on stderr when it is a terminal
  bool where_to_look = true;           ///< after the outcome line, printWhereToLook() (reproduce: off)
};

/// The console's word for a run's outcome (summary.json `outcome`), with the stop's reason and time.
std::string outcomeText(const sim::RunSummary& s);

/// `out/<folder name of name>` (folderNameFrom()), the default output folder of
/// a run. \throws ConfigError (key `name`) when the name makes no folder name.
std::string defaultRunFolder(const std::string& name);

/// Where to look in the run folder \p folder: one indented line per product it holds (the run page
/// index.html, video.mp4, plots/, images/), then the data files (log.csv, summary.json,
/// config.resolved.yaml). Printed by `episervo run` after its outcome line.
void printWhereToLook(std::ostream& out, const std::string& folder);

/// Runs one scenario and writes config.resolved.yaml, log.csv and summary.json (and the images
/// and plots the scenario asks for) into the output directory atomically (runToFolder()).
/// Errors are reported on `err` in one line: bad input (config, scene, arguments) gives
/// kExitBadInput, anything else kExitFailure. On success, the outcome line and printWhereToLook() on `out`; `summary`
/// (if given) receives the run's statistics and `scenario` (if given) the configuration that ran.
int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err, sim::RunSummary* summary = nullptr,
                sim::Scenario* scenario = nullptr);

}  // namespace app
}  // namespace episervo
