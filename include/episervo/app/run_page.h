#pragma once
/// \file run_page.h
/// \brief index.html of a run with images: the video, a time slider, the plots, the summary,
///        the configuration and the outcome in words, in one self-contained page.
///
/// The page (template src/app/run_page.html, embedded at build time) needs no network and no
/// server: Chromium forbids fetch() of local files from a file:// page, so the run's series,
/// decimated to at most RunPage::kMaxRows rows, its summary and its resolved configuration are
/// inline JSON, and the plots are drawn by the page's script as SVG. Links (video.mp4,
/// images/, plots/, log.csv, ...) are relative to the run folder. The slider has one position
/// per output frame; moving it seeks the video to that frame and moves a cursor on every plot
/// (epipoles, commands, pose, and a dot on the path); `index.html#t=5` opens it at the output
/// frame nearest to t = 5 s, `#frame=K` at frame K. Without video.mp4 (output.video: false,
/// no encoder) the slider shows images/view_%05d.png.

#include <memory>
#include <string>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"

namespace episervo {
namespace app {

class RunImageWriter;

/// What a run's outcome was, in one or two sentences (converged or not and why, the final pose
/// against the tolerances, held periods, depth correction).
std::string outcomeInWords(const sim::Scenario& scenario, const sim::RunSummary& summary);

/// Collects a run's series during the run and writes its index.html.
class RunPage {
 public:
  static constexpr long kMaxRows = 1500;  ///< rows of the page's series (every k-th row of log.csv)

  /// \param steps the rows the run will have (Simulation::stepCount())
  RunPage(const sim::Scenario& scenario, long steps);
  ~RunPage();
  RunPage(const RunPage&) = delete;
  RunPage& operator=(const RunPage&) = delete;

  /// Called for every step, in order.
  void record(const sim::StepRecord& record);

  /// Writes \p run_dir/index.html. \p run_dir holds config.resolved.yaml (embedded) and the
  /// run's other files (listed when present); \p images the finished writer (frames, video).
  /// \throws std::runtime_error if a file cannot be read or written.
  void write(const std::string& run_dir, const sim::RunSummary& summary, double wall_time_s,
             const RunImageWriter& images) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace app
}  // namespace episervo
