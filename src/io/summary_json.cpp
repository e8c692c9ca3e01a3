#include "episervo/io/summary_json.h"

#include <nlohmann/json.hpp>

#include "episervo/common/units.h"
#include "episervo/sim/faults.h"

namespace episervo {
namespace io {

std::string summaryJson(const sim::RunSummary& s, double wall_time_s) {
  using common::kRadToDeg;
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["converged"] = s.converged;
  j["lateral_converged"] = s.converged;
  j["outcome"] = s.outcome;
  j["final"] = {{"x_m", s.final_pose.x},
                {"z_m", s.final_pose.z},
                {"phi_deg", s.final_pose.phi * kRadToDeg},
                {"distance_m", s.final_distance_m}};
  j["stop"] = s.stop_t_s >= 0.0 ? nlohmann::ordered_json{{"reason", s.stop_reason},
                                                         {"t_s", s.stop_t_s},
                                                         {"x_m", s.stop_pose.x},
                                                         {"z_m", s.stop_pose.z},
                                                         {"phi_deg", s.stop_pose.phi * kRadToDeg}}
                                : nlohmann::ordered_json();
  j["mse_xi_c_px2"] = s.mse_xi_c_px2;
  j["mse_xi_t_px2"] = s.mse_xi_t_px2;
  j["max_abs_v_mps"] = s.max_abs_v_mps;
  j["max_abs_w_radps"] = s.max_abs_w_radps;
  j["max_abs_v_cmd_mps"] = s.max_abs_v_cmd_mps;
  j["max_abs_w_cmd_radps"] = s.max_abs_w_cmd_radps;
  j["reversals_v"] = s.applied_chattering.v.reversals;
  j["reversals_w"] = s.applied_chattering.w.reversals;
  j["total_variation_v_mps"] = s.applied_chattering.v.total_variation;
  j["total_variation_w_radps"] = s.applied_chattering.w.total_variation;
  j["reversals_v_cmd"] = s.commanded_chattering.v.reversals;
  j["reversals_w_cmd"] = s.commanded_chattering.w.reversals;
  j["total_variation_v_cmd_mps"] = s.commanded_chattering.v.total_variation;
  j["total_variation_w_cmd_radps"] = s.commanded_chattering.w.total_variation;
  j["bounded_law_fraction"] = s.bounded_law_fraction;
  j["law_switches"] = s.law_switches;
  j["hold_steps"] = s.hold_steps;
  j["crossed_singularity"] = s.crossed_singularity;
  j["passed_target"] = s.passed_target;
  j["max_z_m"] = s.max_z_m;
  j["steps"] = s.steps;
  j["simulated_time_s"] = s.simulated_time_s;
  j["depth_correction"] = s.depth_correction;
  j["depth_step_start_s"] =
      s.depth_step_start_s >= 0.0 ? nlohmann::ordered_json(s.depth_step_start_s) : nlohmann::ordered_json();
  j["min_visible"] = s.min_visible >= 0 ? nlohmann::ordered_json(s.min_visible) : nlohmann::ordered_json();
  j["view_lost_s"] = s.min_visible >= 0 ? nlohmann::ordered_json(s.view_lost_s) : nlohmann::ordered_json();
  j["path_length_m"] = s.path_length_m;
  j["settle_time_s"] = s.settle_time_s >= 0.0 ? nlohmann::ordered_json(s.settle_time_s) : nlohmann::ordered_json();
  j["handover"] = s.handover;
  j["handover_start_s"] =
      s.handover_start_s >= 0.0 ? nlohmann::ordered_json(s.handover_start_s) : nlohmann::ordered_json();
  j["resection_rows"] = s.resection_rows;
  j["wall_time_s"] = wall_time_s;
  j["real_time_factor"] = wall_time_s > 0.0 ? s.simulated_time_s / wall_time_s : 0.0;
  nlohmann::ordered_json faults;
  for (int i = 0; i < sim::kFaultKinds; ++i) faults[sim::faultKindName(i)] = s.faults.by_kind[i];
  faults["frozen_image_refused"] = s.faults.frozen_image_refused;
  j["faults"] = faults;
  if (s.pixels.frames > 0) {
    const sim::RunSummary::Pixels& p = s.pixels;
    nlohmann::ordered_json px;
    px["frames"] = p.frames;
    px["features_mean"] = p.features;
    px["matches_mean"] = p.matches;
    px["inliers_mean"] = p.inliers;
    px["true_inlier_share_mean"] =
        p.true_inlier_share >= 0.0 ? nlohmann::ordered_json(p.true_inlier_share) : nlohmann::ordered_json();
    px["render_ms_mean"] = p.render_ms;
    px["detect_ms_mean"] = p.detect_ms;
    px["match_ms_mean"] = p.match_ms;
    px["estimate_ms_mean"] = p.estimate_ms;
    j["pixels"] = px;
  } else {
    j["pixels"] = nullptr;
  }
  return j.dump(2) + "\n";
}

}  // namespace io
}  // namespace episervo
