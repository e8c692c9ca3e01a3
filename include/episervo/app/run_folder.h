#pragma once
/// \file run_folder.h
/// \brief The one run path: simulate a loaded scenario and write its run folder.
///
/// `episervo run` and every sweep trial (with `--keep-runs`, or without a folder) go through
/// runToFolder(); `episervo reproduce` goes through `episervo run`.

#include <ostream>
#include <string>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace app {

/// What a run shows and writes besides config.resolved.yaml, log.csv and summary.json.
struct RunProducts {
  bool progress = false;  ///< a progress bar on stderr (on a terminal only)
  bool images = true;     ///< images/ and video.mp4 when scenario.output.images asks; false: never
  bool plots = true;      ///< plots/ when scenario.output.plots asks; false: never
};

/// What a run produced.
struct RunResult {
  sim::RunSummary summary;
  double wall_time_s = 0.0;  ///< the simulation and its writers [s]
  std::string folder;        ///< the run folder, absolute ("" when none was written)
};

/// Simulates \p scenario (\p scene: its scene, loaded; ignored without one) and, when \p out_dir
/// is not empty, writes the run folder there atomically (AtomicOutputDir): config.resolved.yaml,
/// log.csv, summary.json and the products \p products and scenario.output ask for. A plot
/// failure is a warning on \p warnings (the run is kept); so is a missing video encoder.
/// \throws ConfigError from the simulation (a scene whose first estimate is refused, ...),
///         io::InputError for an output directory that cannot be written or an unreadable
///         texture, std::runtime_error when a file cannot be written. Nothing is left in
///         \p out_dir then.
RunResult runToFolder(const sim::Scenario& scenario, const vision::Scene& scene, const std::string& out_dir,
                      const RunProducts& products, std::ostream& warnings);

}  // namespace app
}  // namespace episervo
