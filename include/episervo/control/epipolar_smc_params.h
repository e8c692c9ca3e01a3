#pragma once

#include <algorithm>
/// \file epipolar_smc_params.h
/// \brief The parameters of the commuted sliding-mode servo (control/epipolar_smc_task.h), with
///        their defaults (the paper's, Section VI) and validate() (epipolar_smc_params.cpp).
///
/// A scenario holds them as `controller.smc` (sim/scenario.h); the key table maps the keys
/// `controller.kc`, `controller.d_m`, ... onto these members (io/scenario_yaml.cpp).

#include <cmath>

#include "episervo/control/laws.h"

namespace episervo {
namespace control {

/// Parameters of the task, the paper's values by default (Section VI). The gains of the
/// decoupling-based law (14), with alpha_x and d, are its DecouplingGains (control/laws.h).
struct EpipolarSmcParams : DecouplingGains {
  double T = 100.0;                   ///< time to zero the epipoles (18) [s], > 0
  double Th = 0.03;                   ///< switching threshold T_h [rad], in (0, pi/2)
  double M = 0.5;                     ///< (15) [m/s], > 0
  double N = 0.4;                     ///< (15) [rad/s], > 0
  double singular_amplitude = 100.0;  ///< |e^d_cx(0)| for a singular start [px], >= 0
  double boundary_layer = 2.0;        ///< Phi_0, boundary-layer width of the terminal phase [px], >= 0
  double control_period = 0.01;       ///< Delta t [s], > 0
  /// Interval at which the measurement changes [s]: the control period with analytic epipoles, the
  /// camera's frame interval (rounded up to control periods) otherwise; 0 means control_period.
  /// The smooth switching functions size their layers on max(control_period, measurement_period).
  double measurement_period = 0.0;
  Switching switching = Switching::Saturation;  ///< function replacing sign() (laws.h); Sign = the paper's laws
  double layer_margin = 3.0;  ///< m: parameter mismatch (true / believed loop gain) the layers tolerate, >= 1
  double sta_L = 1.0;         ///< super-twisting: bound L on the disturbance's derivative [px/s^2], > 0
  /// Smooth modes: the terminal phase starts once the scheduled distance falls below this [m], > 0.
  double arrival_distance = 0.01;
  /// The drive the smooth layers are sized for (robot/actuator.h): first-order lag tau [s] and
  /// angular acceleration limit [rad/s^2], each >= 0, 0 = none.
  double actuator_lag = 0.0;
  double max_w_rate = 0.0;
  bool depth_correction = false;      ///< enable step 2 (depth from the third view)
  double Mz = 0.5;                    ///< step-2 translational gain M_z [m/s], > 0
  double depth_boundary_layer = 0.2;  ///< delta_z, boundary layer of s_z as a depth [m], > 0: Phi_z = |b_z| delta_z
  double depth_min_bearing = 0.05;    ///< |atan(e_tx(0)/alpha)| below this: depth unobservable [rad], in (0, pi/2)
  /// Field of view (README, "Keeping the scene in view"). false: the paper's references (18) and laws.
  /// true: the FOV-aware references (EpipoleReferenceTrajectory::fovAware()) and the FOV guard:
  /// whenever |e_cx| >= ecx_max, no component of the command moves e_cx outwards.
  bool fov_aware = false;
  double fov_half_width = 320.0;  ///< half the image width the controller sees [px], > 0 (derived in a scenario)
  /// |e_cx| <= ecxMax() = fov_half_width - fov_margin [px], in [0, fov_half_width)
  double fov_margin = 40.0;
  double fov_ratio = 1.0;  ///< rho of the FOV-aware references: |e^d_cx| ~ rho |e^d_tx|, > 0
  /// The references stay within this fraction of both bounds (A_max = this x ecxMax()), in (0, 1]
  double fov_reference_fraction = 0.9;
  /// The target's axis point stays within fov_half_width - this of the centre [px], in [0, fov_half_width)
  double fov_axis_margin = 0.0;
  double fov_reverse_bearing = 40.0 * M_PI / 180.0;  ///< beta_rev: a start beyond this bearing reverses first [rad]
  double fov_switch_bearing = 36.0 * M_PI / 180.0;   ///< beta_sw: the reverse ends at this bearing [rad], < beta_rev
  /// The bound on |e_cx| [px]: fov_half_width - fov_margin.
  double ecxMax() const { return fov_half_width - fov_margin; }
  /// The interval between measurement updates [s]: max(control_period, measurement_period). The
  /// paper's (Sign) terminal and depth layers are sized on it.
  double updatePeriod() const { return std::max(control_period, measurement_period); }
  /// Throws ConfigError (a std::invalid_argument, common/config_error.h) naming the first bad member.
  /// The margins are checked against fov_half_width by the task (validateFieldOfView()), since a scenario
  /// derives the half width from its camera (it checks the margins against the image itself).
  void validate() const;
  /// validate(), and the margins inside fov_half_width (fov_margin, fov_axis_margin < fov_half_width).
  void validateFieldOfView() const;
};

}  // namespace control
}  // namespace episervo
