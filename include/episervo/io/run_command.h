#pragma once
/// \file run_command.h
/// \brief `episervo run`: load a scenario, simulate, write the run directory.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace io {

struct RunOptions {
  std::string scenario_path;           ///< SCENARIO.yaml
  std::vector<std::string> overrides;  ///< `--set KEY=VALUE`, in order
  std::string out_dir;                 ///< `--out DIR`; empty: out/<scenario name>
  bool progress = true;                ///< progress line on stderr when it is a terminal
};

/// Exit statuses of the command line (DESIGN.md, "Command line").
enum ExitStatus { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

/// Runs \p body and returns its status; an exception becomes one line on \p err and a status:
/// InputError and ConfigError (bad input) `episervo: MESSAGE`, kExitBadInput; any other
/// std::exception `episervo: error: MESSAGE`, kExitFailure. Used by every subcommand.
int withExitStatus(std::ostream& err, const std::function<int()>& body);

/// Runs one scenario and writes config.resolved.yaml, log.csv and summary.json into
/// the output directory atomically. Errors are reported on `err` in one line:
/// bad input (config, scene, arguments) gives kExitBadInput, anything else kExitFailure.
/// On success, `summary` (if given) receives the run's statistics and `scenario` (if given)
/// the configuration that ran (overrides applied).
int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err,
                sim::RunSummary* summary = nullptr, sim::Scenario* scenario = nullptr);

}  // namespace io
}  // namespace episervo
