#pragma once
/// \file run_summary.h
/// \brief Statistics of a run (the content of summary.json), accumulated step by step.

#include <cmath>
#include <string>

#include "episervo/sim/faults.h"
#include "episervo/sim/step_record.h"

namespace episervo {
namespace sim {

/// Chattering of one command signal u_0, u_1, ... (one value per row), README "summary.json keys":
///  - a **reversal** is a row whose value is outside the dead zone (|u_k| > dead_zone) with the sign
///    opposite to the last value outside it; rows inside the dead zone are skipped, so
///    +, 0, 0, - is one reversal and +, 0, + none (a stop is not a reversal, going back is);
///  - the **total variation** is the sum over rows k >= 1 of |u_k - u_{k-1}|.
struct ReversalCounter {
  static constexpr double kDeadZone = 1e-3;  ///< [m/s] or [rad/s]
  long reversals = 0;
  double total_variation = 0.0;
  void add(double u) {
    if (has_prev_) total_variation += std::fabs(u - prev_);
    prev_ = u;
    has_prev_ = true;
    const int s = u > kDeadZone ? 1 : (u < -kDeadZone ? -1 : 0);
    if (s == 0) return;
    if (last_sign_ != 0 && s != last_sign_) ++reversals;
    last_sign_ = s;
  }

private:
  double prev_ = 0.0;
  bool has_prev_ = false;
  int last_sign_ = 0;
};

/// Reversals and total variation of v and w.
struct CommandChattering {
  ReversalCounter v, w;
  void add(const robot::Twist& u) {
    v.add(u.v);
    w.add(u.w);
  }
};

/// The bounds a run's outcome is judged by (sim.converged_x_m, sim.converged_phi_deg,
/// sim.converged_z_m, sim.passed_target_m, sim.lost_after_s).
struct OutcomeBounds {
  double x_m = 0.01, phi_rad = 0.5 * 3.14159265358979323846 / 180.0, z_m = 0.1;
  double passed_target_m = 0.01;
  double lost_after_s = 1.0;
};

/// How a run ended, in the order it is decided:
///  - `converged`: |x_f|, |phi_f| and |z_f| within their bounds (and the target not passed);
///  - `lateral_only`: the paper's criterion, |x_f| and |phi_f| (target not passed), with more than
///    sim.converged_z_m of depth left;
///  - `stopped`: the servo ended itself (law `stop`: stop_reason, stop_t_s, stop_pose);
///  - `lost`: no valid measurement during the last sim.lost_after_s;
///  - `failed`: anything else.
const char* const kOutcomes[] = {"converged", "lateral_only", "stopped", "lost", "failed"};

struct RunSummary {
  std::string scenario;
  /// The lateral criterion (= lateral_converged): |x_f| <= sim.converged_x_m and |phi_f| <=
  /// sim.converged_phi_deg, and the target was not passed. The depth is not judged (outcome).
  bool converged = false;
  const char* outcome = "failed";  ///< one of kOutcomes
  double final_distance_m = 0.0;   ///< hypot(x_f, z_f): the distance to the target's position [m]
  /// "" when the servo did not stop; `degenerate_frames`: epipoles.degenerate_frames_to_stop in a row.
  const char* stop_reason = "";
  double stop_t_s = -1.0;          ///< time of the first row under law `stop` [s]; -1 if none
  geometry::Pose2 stop_pose;       ///< pose at that row
  geometry::Pose2 final_pose;      ///< pose at the last row
  double mse_xi_c_px2 = 0.0;       ///< mean of xi_c^2 over rows with t <= T [px^2]
  double mse_xi_t_px2 = 0.0;       ///< mean of xi_t^2 over rows with t <= T [px^2]
  double max_abs_v_mps = 0.0;      ///< max |v| applied [m/s]
  double max_abs_w_radps = 0.0;    ///< max |w| applied [rad/s]
  double max_abs_v_cmd_mps = 0.0;  ///< max |v| asked by the law [m/s]
  double max_abs_w_cmd_radps = 0.0;///< max |w| asked by the law [rad/s]
  CommandChattering applied_chattering;    ///< of what the robot did (v_mps, w_radps)
  CommandChattering commanded_chattering;  ///< of what the law asked (v_cmd_mps, w_cmd_radps)
  double bounded_law_fraction = 0.0;  ///< fraction of rows under (15) (bounded or terminal)
  long law_switches = 0;           ///< changes of the law in force between consecutive rows
  long hold_steps = 0;             ///< rows with no valid measurement
  bool passed_target = false;      ///< z > sim.passed_target_m at some row
  double max_z_m = -1e300;         ///< largest z over the run [m]
  long steps = 0;                  ///< rows
  bool crossed_singularity = false;  ///< the measured e_cx took the sign opposite to e_cx(0) during t <= T/2
  double simulated_time_s = 0.0;   ///< duration covered [s]
  FaultCounts faults;              ///< rows with each injected fault, frames refused as frozen (sim/faults.h)
  /// Depth correction (step 2): "off", "unobservable" (initial pose on the target's axis),
  /// "not_started" (the switching condition never held) or "started".
  const char* depth_correction = "off";
  double depth_step_start_s = -1.0;  ///< time step 2 started [s]; -1 if it did not
  /// Fewest scene landmarks inside the current image over the run (StepRecord::visible); -1 without a scene.
  int min_visible = -1;
  /// Time with fewer than epipoles.min_points landmarks inside the image [s] (rows x dt); 0 without a scene.
  double view_lost_s = 0.0;
  double path_length_m = 0.0;  ///< length of the path driven, sum of |v| times the period [m]
  /// First time from which |x| <= sim.converged_x_m and |phi| <= sim.converged_phi_deg hold to the end [s];
  /// -1 if they do not hold at the last row.
  double settle_time_s = -1.0;
  /// Near-goal hand-over: "off" (not asked), "unavailable" (the reconstruction of the pair (initial,
  /// target) was refused: the run is the epipolar one), "not_used" (no frame after t = 0 was measured
  /// from the resection) or "used".
  const char* handover = "off";
  double handover_start_s = -1.0;  ///< first time after t = 0 a measurement came from the resection [s]; -1 if none
  long resection_rows = 0;         ///< rows whose measurement came from the resection (t > 0)
  /// `epipoles.source: images`: means over the camera frames (summary.json `pixels`; frames = 0 otherwise).
  struct Pixels {
    long frames = 0;
    double features = 0.0, matches = 0.0, inliers = 0.0;
    double true_inlier_share = 0.0;  ///< mean over the frames with inliers
    long share_frames = 0;           ///< frames with inliers (true_inlier_share's count)
    double render_ms = 0.0, detect_ms = 0.0, match_ms = 0.0, estimate_ms = 0.0;
  } pixels;
};

/// Accumulates a RunSummary from StepRecords.
class RunStatistics {
public:
  RunStatistics(std::string scenario, double T, const OutcomeBounds& bounds);
  void add(const StepRecord& r);
  RunSummary finish() const;

private:
  RunSummary s_;
  double T_;
  OutcomeBounds bounds_;
  double last_valid_t_ = -1.0;  ///< time of the last row with a valid measurement [s]
  double sum_c_ = 0.0, sum_t_ = 0.0;
  long n_track_ = 0, n_bounded_ = 0;
  bool has_prev_ = false;
  control::Law prev_law_ = control::Law::Hold;
  double first_ecx_sign_ = 0.0;
  bool depth_enabled_ = false;
  int min_points_ = 8;
  double dt_ = 0.0;
  long lost_rows_ = 0;
  double prev_t_ = 0.0, prev_v_ = 0.0;
  double settle_ = -1.0;

public:
  /// Whether the run asked for the depth correction (sets RunSummary::depth_correction).
  void setDepthCorrection(bool enabled) { depth_enabled_ = enabled; }
  /// Visibility: a row with fewer than \p min_points visible landmarks adds \p dt [s] to view_lost_s.
  void setVisibility(int min_points, double dt) {
    min_points_ = min_points;
    dt_ = dt;
  }
  /// Whether the run asked for the hand-over, and whether its reconstruction was accepted.
  void setHandover(bool enabled, bool ready) {
    handover_enabled_ = enabled;
    handover_ready_ = ready;
  }

private:
  bool handover_enabled_ = false, handover_ready_ = false;
};

}  // namespace sim
}  // namespace episervo
