#include "episervo/sim/faults.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "episervo/sim/epipole_sensor.h"

namespace episervo {
namespace sim {

namespace {
constexpr const char* kNames[kFaultKinds] = {"dropped", "frozen", "feature_loss", "outlier_burst", "nan", "jittered"};

bool within(double t, double start, double duration) {
  return duration > 0.0 && t + 1e-9 >= start && t + 1e-9 < start + duration;
}
}  // namespace

const char* faultKindName(int i) { return i >= 0 && i < kFaultKinds ? kNames[i] : ""; }

const char* faultName(std::uint32_t bits) {
  for (int i = 0; i < kFaultKinds; ++i)
    if (bits & (1u << i)) return kNames[i];
  return "";
}

void FaultCounts::add(std::uint32_t bits, bool frozen_image) {
  for (int i = 0; i < kFaultKinds; ++i)
    if (bits & (1u << i)) ++by_kind[i];
  if (frozen_image) ++frozen_image_refused;
}

std::uint32_t FrameFaults::bits() const {
  return (dropped ? kFaultDropped : 0u) | (frozen ? kFaultFrozen : 0u) |
         (loss_fraction > 0.0 ? kFaultFeatureLoss : 0u) | (outlier_ratio > 0.0 ? kFaultOutlierBurst : 0u) |
         (nan ? kFaultNan : 0u) | (jittered ? kFaultJittered : 0u);
}

FaultInjector::FaultInjector(const FaultsConfig& config, std::uint64_t seed, double camera_period)
    : config_(config),
      period_(camera_period),
      rng_drop_(seed, kStreamDrop),
      rng_jitter_(seed, kStreamJitter),
      rng_loss_(seed, kStreamFeatureLoss),
      rng_burst_(seed, kStreamOutlierBurst) {}

double FaultInjector::dueTime(long j) {
  const double nominal = static_cast<double>(j) * period_;
  if (j <= 0 || !(config_.period_jitter_s > 0.0)) return nominal;
  while (jitter_frame_ < j) {  // one draw per frame, in order
    jitter_ = rng_jitter_.uniform(-config_.period_jitter_s, config_.period_jitter_s);
    ++jitter_frame_;
  }
  return nominal + jitter_;
}

const FrameFaults& FaultInjector::beginFrame(long j, double t) {
  frame_ = FrameFaults{};
  if (j <= 0) return frame_;
  // One drop draw per frame whatever else happens, so the drop pattern depends only on the seed.
  frame_.dropped = config_.drop_probability > 0.0 && rng_drop_.uniform() < config_.drop_probability;
  frame_.jittered = config_.period_jitter_s > 0.0;
  if (frame_.dropped) return frame_;
  frame_.frozen = within(t, config_.freeze_start_s, config_.freeze_duration_s);
  // A frozen frame is the previous image again: nothing new happens to its points.
  if (!frame_.frozen && within(t, config_.feature_loss_start_s, config_.feature_loss_duration_s))
    frame_.loss_fraction = config_.feature_loss_fraction;
  if (!frame_.frozen && within(t, config_.outlier_burst_start_s, config_.outlier_burst_duration_s))
    frame_.outlier_ratio = config_.outlier_burst_ratio;
  if (config_.nan_at_s >= 0.0 && t + 1e-9 >= config_.nan_at_s) {
    frame_.nan = true;
    config_.nan_at_s = -1.0;  // once
  }
  return frame_;
}

void FaultInjector::corruptImage(const vision::CameraModel& camera, vision::Correspondences& m) {
  if (frame_.loss_fraction > 0.0) {
    // Selection sampling (Knuth, TAOCP 3.4.2, algorithm S): exactly round(fraction n) removed, uniformly.
    const std::size_t n = m.size();
    const auto lost = static_cast<std::size_t>(std::lround(frame_.loss_fraction * static_cast<double>(n)));
    std::size_t removed = 0, kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double p = static_cast<double>(lost - removed) / static_cast<double>(n - i);
      if (removed < lost && rng_loss_.uniform() < p) {
        ++removed;
        continue;
      }
      m.ids[kept] = m.ids[i];
      m.current[kept] = m.current[i];
      m.target[kept] = m.target[i];
      m.is_outlier[kept] = m.is_outlier[i];
      if (!m.target_depths.empty()) m.target_depths[kept] = m.target_depths[i];
      ++kept;
    }
    m.ids.resize(kept);
    m.current.resize(kept);
    m.target.resize(kept);
    m.is_outlier.resize(kept);
    if (!m.target_depths.empty()) m.target_depths.resize(kept);
  }
  if (frame_.outlier_ratio > 0.0) vision::corruptCurrentPoints(m, {0.0, frame_.outlier_ratio}, camera, rng_burst_);
}

bool FrozenImageMonitor::update(const double* data, std::size_t n, const geometry::Pose2& pose) {
  const bool same = has_previous_ && previous_.size() == n &&
                    (n == 0 || std::memcmp(previous_.data(), data, n * sizeof(double)) == 0);
  if (!same) {
    previous_.assign(data, data + n);
    content_pose_ = pose;
    has_previous_ = true;
    return false;
  }
  // Moved: beyond the rounding of the integration (a zero command still re-wraps phi by an ulp: an
  // exact comparison refused every later frame of a noise-free robot at rest, which then never moved).
  constexpr double kRounding = 1e-9;  // [m], [rad]
  return std::hypot(pose.x - content_pose_.x, pose.z - content_pose_.z) > std::max(min_translation_, kRounding) ||
         std::fabs(pose.phi - content_pose_.phi) > std::max(min_rotation_, kRounding);
}

bool FrozenImageMonitor::update(const vision::Correspondences& m, const geometry::Pose2& pose) {
  static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double), "Eigen::Vector2d is two packed doubles");
  return update(m.current.empty() ? nullptr : m.current.front().data(), 2 * m.current.size(), pose);
}

void markFrozenImage(EstimateRecord& rec, std::size_t points) {
  rec.frame = true;
  rec.points = static_cast<int>(points);
  rec.inliers = 0;
  rec.sampson_rms_px = -1.0;
  rec.parallax_ratio = -1.0;
  rec.flags = kFlagFrozenImage;
  rec.refusal = "frozen_image";
}

}  // namespace sim
}  // namespace episervo
