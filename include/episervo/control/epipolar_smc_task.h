#pragma once
/// \file epipolar_smc_task.h
/// \brief EpipolarSmcTask: the commuted sliding-mode epipolar servo of Becerra & Sagüés.
///
/// H. M. Becerra and C. Sagüés, "A Sliding Mode Control Law for Epipolar Visual Servoing
/// of Differential-Drive Robots", IROS 2008. Equation numbers are the paper's.
///
/// Outputs: the x-coordinates of the current and target epipoles, \f$e_{cx}, e_{tx}\f$ (5).
/// Sliding surfaces (10): \f$\mathbf s = [e_{cx}-e^d_{cx},\ e_{tx}-e^d_{tx}]^T\f$ with the
/// references (18). The command \f$\mathbf u = [v,\ \omega]^T\f$ is
///  - away from the singularity, the decoupling-based law (14)
///    \f[ \mathbf u_{db} = \mathbf M^{-1}(\phi,\psi)\Big(\dot{\mathbf e}^d
///        - \begin{bmatrix}k_c^{sm}\operatorname{sign}(s_c)\\ k_t^{sm}\operatorname{sign}(s_t)\end{bmatrix}
///        - \begin{bmatrix}k_c & 0\\ 0 & k_t\end{bmatrix}\xi\Big); \f]
///  - when \f$\phi-\psi\f$ is within \f$T_h\f$ of a multiple of \f$\pi\f$ (Proposition 1),
///    the bounded law (15) \f$\mathbf u_b = [-M\operatorname{sign}(s_t b),\ -N\operatorname{sign}(s_c)]^T\f$,
///    \f$b = -\sin(\phi-\psi)\f$ (17);
///  - terminal phase (episervo's end-game, not in the paper), from t > T or from the first
///    measurement saying the current camera is no longer behind the target camera (it has
///    reached the target's principal plane; latched): the references are zero and the robot is
///    on the zero dynamics (19) within its tracking error. Translation stops, \f$v = 0\f$: near
///    the goal the decoupling gain \f$d_e/d\f$ is unbounded and a switched v chatters through
///    the target. The rotation \f$\omega = -N\,\mathrm{sat}((e_{cx}-e_{tx})/\Phi)\f$ turns the
///    robot in place until \f$e_{cx} = e_{tx}\f$, which holds iff \f$\phi = 0\f$
///    (\f$e_{cx} = \alpha_x\tan(\phi-\psi)\f$, \f$e_{tx} = -\alpha_x\tan\psi\f$), whatever the
///    true \f$\alpha_x\f$ and d; \f$\Phi = \max(\Phi_0, \alpha_{x,e} N\,\Delta t)\f$ keeps the
///    discrete loop gain at most 1 (no limit cycle). When a measurement is rotation-only
///    (no parallax: estimated epipoles at the goal), or carries a measured heading (the near-goal
///    hand-over), the same rotation uses \f$\alpha_{x,e}\tan\phi\f$ in place of \f$e_{cx}-e_{tx}\f$
///    (equal to first order).
///
/// The quantities \f$\sin(\phi-\psi), \cos^2(\phi-\psi), \cos^2\psi\f$ come from the epipoles and the
/// branch (geometry::anglesFromEpipoles), with \f$d = d_e > 0\f$ and \f$\alpha_x = \alpha_{x,e}\f$ the
/// values the controller believes. A measurement marked invalid gives a zero command (law Hold).
///
/// Usage, in the style of vpServo:
/// \code
/// episervo::control::EpipolarSmcParams p;      // the paper's gains by default
/// p.alpha_x = 600.0; p.d = 12.0; p.control_period = 0.01;
/// episervo::control::EpipolarSmcTask task(p);
/// episervo::control::EpipoleMeasurement m = measure(pose);   // e_cx, e_tx, branch
/// task.initialize(m);                                        // references (18) from e(0)
/// for (double t = 0; t < 120.0; t += p.control_period) {
///   const vpColVector& u = task.computeControlLaw(t, measure(pose));  // [v, w]
///   pose = episervo::robot::integrate(pose, {u[0], u[1]}, p.control_period);
/// }
/// \endcode
/// computeControlLaw() allocates nothing and does no I/O.
///
/// Step 2, depth correction (`depth_correction`, off by default; control/depth_correction.h):
/// once the terminal phase is in force (t > T or arrival) and the heading measured from the third
/// view is aligned, \f$|\alpha_{x,e}\tan\hat\phi| \le \Phi\f$, the task switches (latched) to
/// \f$v = -M_z\,\mathrm{sat}((e_i - e_{cx}(0))/\Phi_z)\,\mathrm{sign}(b_z)\f$,
/// \f$\omega = -N\,\mathrm{sat}(\alpha_{x,e}\tan\hat\phi/\Phi)\f$ on the epipoles of the pair
/// (initial, current) given in EpipoleMeasurement::initial. When the initial pose is on the target's
/// axis (|atan(e_tx(0)/alpha)| < depth_min_bearing) the third view carries no depth information:
/// step 2 never starts (Step::DepthUnobservable) and step 1's terminal behaviour is kept.

#include <limits>

#include <visp3/core/vpColVector.h>

#include "episervo/control/depth_correction.h"
#include "episervo/control/epipolar_smc_params.h"
#include "episervo/control/law_in_force.h"
#include "episervo/control/laws.h"
#include "episervo/control/measurement.h"
#include "episervo/control/references.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"

namespace episervo {
namespace control {

class EpipolarSmcTask {
public:
  explicit EpipolarSmcTask(const EpipolarSmcParams& params = EpipolarSmcParams());

  /// Replaces the parameters (validated). The references are kept until the next initialize().
  void setParameters(const EpipolarSmcParams& params);
  const EpipolarSmcParams& getParameters() const { return params_; }

  /// Builds the references (18) from the epipoles at t = 0 (teach-by-showing start).
  /// Throws std::invalid_argument if the measurement is invalid or not finite.
  void initialize(const EpipoleMeasurement& m0);
  bool isInitialized() const { return initialized_; }

  /// One control period at time t [s]: returns [v (m/s), w (rad/s)], always finite, with
  /// |v| bounded by max(M, the decoupling law's value) — actuator limits are applied by the caller.
  const vpColVector& computeControlLaw(double t, const EpipoleMeasurement& m);

  /// Ends the servo: every later computeControlLaw() returns zero with Law::Stop, until
  /// initialize(). The simulation calls it when the images show no parallax left (goal reached).
  void stop() { stopped_ = true; }
  bool isStopped() const { return stopped_; }
  /// True once the terminal phase was entered before T: the images showed the target's plane
  /// reached (branch) or no parallax left (rotation-only measurement).
  bool hasArrived() const { return arrived_; }

  /// This step's sliding surfaces (10) [px]: [s_c, s_t] (= the tracking errors xi).
  const vpColVector& getError() const { return s_; }
  /// This step's references and their derivatives.
  const EpipoleReference& getReference() const { return ref_; }
  const EpipoleReferenceTrajectory& getReferenceTrajectory() const { return traj_; }
  /// Angles recovered from the last measurement.
  const geometry::EpipolarAngles& getAngles() const { return angles_; }
  /// The law in force at the last step.
  Law getLaw() const { return law_; }
  /// The last command [v (m/s), w (rad/s)] (what computeControlLaw() returned).
  const vpColVector& getCommand() const { return u_; }
  /// Boundary-layer width used in the terminal phase [px] (at cos^2(phi - psi) = 1): sign,
  /// max(Phi_0, alpha_e N dt); smooth modes, max(Phi_0, m alpha_e N T) with T = samplingPeriod().
  double terminalBoundaryLayer() const;
  /// Period T the smooth layers are sized on [s]: max(control_period, measurement_period) + 4 tau
  /// (laws.h loopPeriod).
  double samplingPeriod() const;
  /// The rotation layers' period [s]: samplingPeriod() + N / max_w_rate (with a rate limit).
  double rotationPeriod() const;
  /// Distance the smooth modes use in (9), in the layers and for the arrival [m]: d_e scheduled along
  /// the references (laws.h scheduledDepth) at the progress g = max(g(t), e_tx / e^d_tx(0)) (the
  /// slower of the time t [s] and the measured e_tx [px], if finite); d_e itself with Switching::Sign.
  double scheduledDistance(double t, double etx = std::numeric_limits<double>::quiet_NaN()) const;
  /// True if the FOV guard changed the last command (fov_aware only).
  bool fovGuardActive() const { return fov_guard_; }

  /// The step in force at the last computeControlLaw() (Step::Epipoles before any).
  Step getStep() const { return step_; }
  /// Time step 2 started [s], or a negative value if it has not.
  double depthStepStartTime() const { return depth_start_; }
  /// Step-2 quantities of the last step: heading from the three views [rad], s_z [px] (0 outside step 2).
  double getThirdViewHeading() const { return phi_hat_; }
  double getDepthError() const { return sz_; }
  /// Boundary-layer width of s_z [px]: Phi_z = |b_z| max(delta_z, 2 M_z dt), |b_z| from depthGainAtGoal():
  /// a depth error delta_z (at the believed d) fills it; the discrete gain |b_z| M_z dt / Phi_z is <= 1/2.
  double depthBoundaryLayer() const;
  /// Boundary layer of step 2's rotation [px]: max(terminalBoundaryLayer(), alpha tan T_h). Step 2
  /// starts with |phi_hat| <= T_h, so the rotation is proportional (gain N / T_h) in that band: it
  /// filters the heading's measurement noise instead of switching on it.
  double depthHeadingBoundaryLayer() const;

private:
  EpipolarSmcParams params_;
  EpipoleReferenceTrajectory traj_;
  EpipoleReference ref_;
  geometry::EpipolarAngles angles_;
  vpColVector u_{2, 0.0};
  vpColVector s_{2, 0.0};
  Law law_ = Law::Hold;
  bool initialized_ = false;
  bool arrived_ = false;
  bool stopped_ = false;
  /// Step 1's command from a valid measurement with parallax: the law in force (terminal, (15) or
  /// (14)) at time \p t, references at \p t_ref, then the FOV guard. Sets angles_, s_, law_, arrived_.
  robot::Twist epipolesStep(double t, double t_ref, const EpipoleMeasurement& m);
  /// The inputs of (14)/(15) from s_, ref_, angles_ and \p m.
  LawInputs lawInputs(const EpipoleMeasurement& m) const;
  /// Updates phi_hat_ and sz_ from the third view and latches step 2 when its condition holds;
  /// returns whether the third view was valid and finite.
  bool updateDepthStep(double t, const EpipoleMeasurement& m);
  // Smooth switching (Switching::Saturation, Switching::SuperTwisting).
  /// (14) with the switching function in force; \p d the distance used in (9).
  robot::Twist decouplingStep(const LawInputs& in, double d);
  /// (15) with the switching function in force.
  robot::Twist boundedStep(const LawInputs& in, double d);
  /// The switching terms sigma_c, sigma_t of (14) for the smooth modes (advances the super-twisting state).
  void smoothSigmas(const LawInputs& in, double& sigma_c, double& sigma_t);
  /// Terminal rotation on the error e (e_cx - e_tx, or alpha tan(phi) rotation-only) [px].
  robot::Twist terminalStep(double e);
  SuperTwisting sta_c_, sta_t_, sta_term_;
  bool fov_guard_ = false;
  /// The FOV guard: with |e_cx| >= ecx_max, removes the parts of u that move e_cx outwards by (8);
  /// the same for the target's axis point (angle a - beta/2).
  void guardFieldOfView(const geometry::Epipoles& e, robot::Twist& u);
  /// One image point at angle \p angle from the optical axis, bound \p max_angle [rad]; its rate is
  /// w - k sin(phi - psi) v / d with k > 0 (k = 1 for the target centre, 1/2 for the axis point).
  void guardAngle(double angle, double max_angle, robot::Twist& u);
  // Step 2 (depth correction).
  /// Step 2's command from this step's phi_hat_ and sz_ (set by computeControlLaw); \p third_view:
  /// the third view was valid and finite (else hold).
  const vpColVector& depthStep(bool third_view);
  double ecx0_ = 0.0, etx0_ = 0.0;  ///< measured e(0) [px]
  double depth_start_ = -1.0;
  double phi_hat_ = 0.0, sz_ = 0.0;
  Step step_ = Step::Epipoles;
};

}  // namespace control
}  // namespace episervo
