#pragma once
/// \file faults.h
/// \brief Fault injection in the loop (`faults.*` keys) and the frozen-image monitor.
///
/// Faults act on camera frames. Frame j is due at t_j = j / camera.rate_hz (+ jitter) and taken
/// at the first control period at or after it. With `epipoles.source: estimated` frames exist
/// anyway; with the analytic source, turning on any of the frame faults (drop, freeze, NaN,
/// jitter) makes the analytic measurement (5) a frame at camera.rate_hz, held between frames.
/// Feature loss and outlier bursts act on image points and need the estimated source.
/// Frame 0 (t = 0: it initialises the references (18)) is never faulted.
///
/// Randomness: common::Random streams of `sim.seed`, one per fault kind (kStreamDrop, kStreamJitter,
/// kStreamFeatureLoss, kStreamOutlierBurst), so the same seed gives the same faults, turning one
/// fault on does not change another's draws, and the image-noise streams (1, 2) are untouched.
///
/// \code
///   FaultInjector faults(scenario.faults, scenario.sim.seed, 1.0 / scenario.camera.rate_hz);
///   const double due = faults.dueTime(j);            // jittered time of frame j
///   const FrameFaults& f = faults.beginFrame(j, t);  // this frame's events
///   if (!f.dropped) { /* take the frame; the sensor calls faults.corruptImage(...) */ }
/// \endcode

#include <cstdint>
#include <vector>

#include "episervo/geometry/pose.h"
#include "episervo/common/random.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/camera.h"

namespace episervo {
namespace sim {

/// Bits of StepRecord::faults (the `faults` column of log.csv): the faults injected in the
/// frame taken (or due and dropped) at that row.
enum FaultBit : std::uint32_t {
  kFaultDropped = 1u << 0,       ///< the frame was lost: the task keeps the last measurement
  kFaultFrozen = 1u << 1,        ///< the camera delivered the previous image again
  kFaultFeatureLoss = 1u << 2,   ///< faults.feature_loss_fraction of the correspondences vanished
  kFaultOutlierBurst = 1u << 3,  ///< faults.outlier_burst_ratio of the correspondences replaced by random points
  kFaultNan = 1u << 4,           ///< e_cx of the measurement is NaN
  kFaultJittered = 1u << 5,      ///< the frame was due at a jittered time (faults.period_jitter_s)
};
constexpr int kFaultKinds = 6;

/// Name of the lowest bit set ("dropped", "frozen", "feature_loss", "outlier_burst", "nan",
/// "jittered"), "" for none: the `fault` column.
const char* faultName(std::uint32_t bits);
/// Name of bit i (0 <= i < kFaultKinds).
const char* faultKindName(int i);

/// Rows of the run with each fault bit set (summary.json `faults`), plus the frames the
/// frozen-image monitor refused.
struct FaultCounts {
  long by_kind[kFaultKinds] = {0, 0, 0, 0, 0, 0};
  long frozen_image_refused = 0;
  void add(std::uint32_t bits, bool frozen_image);
};

/// What happens to one camera frame.
struct FrameFaults {
  bool dropped = false;
  bool frozen = false;
  bool nan = false;
  double loss_fraction = 0.0;  ///< fraction of the correspondences removed
  double outlier_ratio = 0.0;  ///< fraction of the correspondences replaced by random points
  bool jittered = false;
  std::uint32_t bits() const;
};

class FaultInjector {
public:
  static constexpr std::uint64_t kStreamDrop = 3;
  static constexpr std::uint64_t kStreamJitter = 4;
  static constexpr std::uint64_t kStreamFeatureLoss = 5;
  static constexpr std::uint64_t kStreamOutlierBurst = 6;

  /// \param camera_period 1 / camera.rate_hz [s]
  FaultInjector(const FaultsConfig& config, std::uint64_t seed, double camera_period);

  /// Any fault configured (with the analytic source: measure in frames at the camera rate).
  bool active() const { return config_.any(); }

  /// Due time of frame j [s]: j * period + u_j, u_j uniform in [-J, J) drawn once per frame
  /// (J = faults.period_jitter_s < period / 2, so frames stay in order); u_0 = 0.
  /// Frames must be asked in increasing j (each j at least once before j + 1).
  double dueTime(long j);

  /// The faults of frame j, taken at time t [s]; the result stays valid until the next call.
  const FrameFaults& beginFrame(long j, double t);
  const FrameFaults& current() const { return frame_; }

  /// Applies the current frame's image faults to the correspondences (after the pixel noise
  /// and the outliers of camera.*): feature loss (the chosen ones are removed) then the
  /// outlier burst (vision::corruptCurrentPoints with the burst's ratio, no further noise).
  void corruptImage(const vision::CameraModel& camera, vision::Correspondences& matches);

private:
  FaultsConfig config_;
  double period_;
  common::Random rng_drop_, rng_jitter_, rng_loss_, rng_burst_;
  long jitter_frame_ = -1;  ///< frame whose jitter is in jitter_
  double jitter_ = 0.0;
  FrameFaults frame_;
};

/// The frozen-image monitor (always on with estimated epipoles, and with faulted analytic
/// frames): a frame identical, bit for bit, to the previous one although the robot moved
/// since that image content first appeared is stale, and must not be acted on. A still robot
/// may see the same image again (noise-free, on hold): that is not stale.
class FrozenImageMonitor {
public:
  /// \p data the frame's measurement (image points or epipoles), \p pose the true pose.
  /// Returns true if the frame is stale.
  bool update(const double* data, std::size_t n, const geometry::Pose2& pose);
  /// The current image points of \p matches.
  bool update(const vision::Correspondences& matches, const geometry::Pose2& pose);
  /// Room for frames of up to \p n values, so that update() allocates nothing.
  void reserve(std::size_t n) { previous_.reserve(n); }
  /// The motion below which an identical frame is not stale: a translation up to \p translation_m [m]
  /// and a rotation up to \p rotation_rad [rad] (default 0, 0: any motion beyond 1e-9 m or rad, the
  /// rounding of the integration). Detected features sit on
  /// the pixel grid, so a rendered view after a sub-pixel motion gives the same features (images source).
  void setMinimumMotion(double translation_m, double rotation_rad) {
    min_translation_ = translation_m;
    min_rotation_ = rotation_rad;
  }

private:
  std::vector<double> previous_;
  double min_translation_ = 0.0;
  double min_rotation_ = 0.0;
  geometry::Pose2 content_pose_;  ///< pose at the first frame with the content of previous_
  bool has_previous_ = false;
};

/// Fills \p record for a frame refused as frozen (flag kFlagFrozenImage, refusal "frozen_image").
void markFrozenImage(EstimateRecord& record, std::size_t points);

}  // namespace sim
}  // namespace episervo
