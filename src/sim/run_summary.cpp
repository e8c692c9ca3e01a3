#include "episervo/sim/run_summary.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "episervo/sim/epipole_sensor.h"

namespace episervo {
namespace sim {

RunStatistics::RunStatistics(std::string scenario, double T, const OutcomeBounds& bounds) : T_(T), bounds_(bounds) {
  s_.scenario = std::move(scenario);
}

void RunStatistics::add(const StepRecord& r) {
  if (s_.steps > 0) s_.path_length_m += std::fabs(prev_v_) * (r.t - prev_t_);
  prev_t_ = r.t;
  prev_v_ = r.applied.v;
  const bool within = std::fabs(r.pose.x) <= bounds_.x_m && std::fabs(r.pose.phi) <= bounds_.phi_rad;
  if (!within) {
    settle_ = -1.0;
  } else if (settle_ < 0.0) {
    settle_ = r.t;
  }
  ++s_.steps;
  s_.final_pose = r.pose;
  s_.simulated_time_s = r.t;
  s_.max_z_m = std::max(s_.max_z_m, r.pose.z);
  if (r.pose.z > bounds_.passed_target_m) s_.passed_target = true;
  if (r.measurement_valid) last_valid_t_ = r.t;
  if (r.law == control::Law::Stop && s_.stop_t_s < 0.0) {
    s_.stop_t_s = r.t;
    s_.stop_pose = r.pose;
    s_.stop_reason = "degenerate_frames";  // the only way the servo stops (Simulation::step)
  }
  s_.max_abs_v_mps = std::max(s_.max_abs_v_mps, std::fabs(r.applied.v));
  s_.max_abs_w_radps = std::max(s_.max_abs_w_radps, std::fabs(r.applied.w));
  s_.max_abs_v_cmd_mps = std::max(s_.max_abs_v_cmd_mps, std::fabs(r.commanded.v));
  s_.max_abs_w_cmd_radps = std::max(s_.max_abs_w_cmd_radps, std::fabs(r.commanded.w));
  s_.applied_chattering.add(r.applied);
  s_.commanded_chattering.add(r.commanded);
  if (r.law == control::Law::Bounded || r.law == control::Law::Terminal) ++n_bounded_;
  if (r.law == control::Law::Hold) ++s_.hold_steps;
  if (has_prev_ && r.law != prev_law_) ++s_.law_switches;
  prev_law_ = r.law;
  has_prev_ = true;
  s_.faults.add(r.faults, r.estimate.frame && (r.estimate.flags & kFlagFrozenImage));
  if (r.visible >= 0) {
    s_.min_visible = s_.min_visible < 0 ? r.visible : std::min(s_.min_visible, r.visible);
    if (r.visible < min_points_) ++lost_rows_;
  }
  if (r.third_view.step == control::Step::Depth && s_.depth_step_start_s < 0.0) s_.depth_step_start_s = r.t;
  if (r.third_view.step == control::Step::DepthUnobservable) s_.depth_correction = "unobservable";
  if (r.handover.used && r.step > 0) {
    ++s_.resection_rows;
    if (s_.handover_start_s < 0.0) s_.handover_start_s = r.t;
  }
  if (r.estimate.frame && r.estimate.features >= 0) {
    RunSummary::Pixels& p = s_.pixels;
    ++p.frames;
    p.features += r.estimate.features;
    p.matches += r.estimate.matches;
    p.inliers += r.estimate.inliers;
    if (r.estimate.true_inlier_share >= 0.0) {
      p.true_inlier_share += r.estimate.true_inlier_share;
      ++p.share_frames;
    }
    p.render_ms += r.estimate.render_ms;
    p.detect_ms += r.estimate.detect_ms;
    p.match_ms += r.estimate.match_ms;
    p.estimate_ms += std::max(0.0, r.estimate.estimate_ms);
  }
  if (r.t <= T_ && r.measurement_valid) {
    sum_c_ += r.sc * r.sc;
    sum_t_ += r.st * r.st;
    ++n_track_;
    // A crossing of e_cx = 0 in the first half, where |e^d_cx| >= |e^d_cx(0)| / 2: a genuine
    // passage through the singularity, not the end-game's chatter around zero.
    const double sg = (r.measured.ecx > 0.0) - (r.measured.ecx < 0.0);
    if (s_.steps == 1) first_ecx_sign_ = sg;
    else if (r.t <= 0.5 * T_ && first_ecx_sign_ != 0.0 && sg == -first_ecx_sign_) s_.crossed_singularity = true;
  }
}

RunSummary RunStatistics::finish() const {
  RunSummary out = s_;
  if (!depth_enabled_) out.depth_correction = "off";
  else if (out.depth_step_start_s >= 0.0) out.depth_correction = "started";
  else if (std::string(out.depth_correction) != "unobservable") out.depth_correction = "not_started";
  out.view_lost_s = static_cast<double>(lost_rows_) * dt_;
  out.settle_time_s = settle_;
  if (!handover_enabled_) out.handover = "off";
  else if (!handover_ready_) out.handover = "unavailable";
  else out.handover = out.resection_rows > 0 ? "used" : "not_used";
  if (n_track_ > 0) {
    out.mse_xi_c_px2 = sum_c_ / static_cast<double>(n_track_);
    out.mse_xi_t_px2 = sum_t_ / static_cast<double>(n_track_);
  }
  if (out.pixels.frames > 0) {
    RunSummary::Pixels& p = out.pixels;
    const double n = static_cast<double>(p.frames);
    for (double* x : {&p.features, &p.matches, &p.inliers, &p.render_ms, &p.detect_ms, &p.match_ms, &p.estimate_ms})
      *x /= n;
    p.true_inlier_share = p.share_frames > 0 ? p.true_inlier_share / static_cast<double>(p.share_frames) : -1.0;
  }
  if (out.steps > 0) out.bounded_law_fraction = static_cast<double>(n_bounded_) / static_cast<double>(out.steps);
  out.converged = out.steps > 0 && std::fabs(out.final_pose.x) <= bounds_.x_m &&
                  std::fabs(out.final_pose.phi) <= bounds_.phi_rad && !out.passed_target;
  out.final_distance_m = std::hypot(out.final_pose.x, out.final_pose.z);
  // "lost": no valid measurement in the last lost_after_s (a run that never had one counts from t = 0).
  const bool lost = out.steps > 0 && out.simulated_time_s - std::max(last_valid_t_, 0.0) >= bounds_.lost_after_s;
  if (out.converged)
    out.outcome = std::fabs(out.final_pose.z) <= bounds_.z_m ? "converged" : "lateral_only";
  else if (out.stop_t_s >= 0.0)
    out.outcome = "stopped";
  else if (lost)
    out.outcome = "lost";
  else
    out.outcome = "failed";
  return out;
}

}  // namespace sim
}  // namespace episervo
