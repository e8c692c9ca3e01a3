#pragma once
/// \file plot_command.h
/// \brief `episervo plot RUN_DIR`: the figures of an existing run folder
/// (app/plots.h), in RUN_DIR/plots/.

#include <ostream>
#include <string>

#include "episervo/app/exit_status.h"

namespace episervo {
namespace app {

struct PlotCommandOptions {
  std::string run_dir;  ///< RUN_DIR: a run folder (`episervo run`'s, a sweep
                        ///< trial's, reproduce's runs/<case>)
};

/// Draws the figures of \p options.run_dir (writeRunPlots()) and prints one
/// line on \p out. Returns kExitOk; kExitBadInput when RUN_DIR holds no log.csv
/// or its plots/ may not be written (app/atomic_output_dir.h); kExitFailure
/// when gnuplot is missing or fails (RUN_DIR untouched).
int plotRun(const PlotCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
}  // namespace episervo
