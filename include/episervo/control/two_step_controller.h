#pragma once
/// \file two_step_controller.h
/// \brief Two-step epipolar servo, after G. L. Mariottini, G. Oriolo, D. Prattichizzo, "Image-based
///        visual servoing for nonholonomic mobile robots using epipolar geometry", IEEE T-RO 23(1), 2007.
///
/// Step 1 zeroes both epipoles with v of fixed magnitude (towards the target) and w from an
/// approximate input-output linearisation of e_cx; step 2 translates (w = 0) on the image-point error.
/// Written in this README's notation (Conventions; (8): e_cx = alpha tan(phi - psi), e_tx = -alpha tan psi):
///
///   psi' = (v / d) sin(phi - psi),  e_cx' = alpha / cos^2(phi - psi) (w - psi'),
///   e_tx' = -alpha v sin(phi - psi) / (d cos^2 psi).
///
/// Step 1. v = sigma V (sigma = +1 when the target camera centre is in front of the current camera,
/// -1 otherwise). The output e_cx tracks e^r_cx = -lambda_t e_tx: then, on either branch, sin(phi - psi)
/// has the sign that makes e_tx' = -(|v| lambda_t / d) e_tx to first order, so e_tx -> 0 and with it
/// e^r_cx -> 0. Cancelling psi' and imposing e_cx' - e^r_cx' = -k_c (e_cx - e^r_cx) with the believed
/// distance d_e (`controller.d_m`; the true d is unknown, hence "approximate"):
///
///   w = (v / d_e) sin(phi - psi) + cos^2(phi - psi) / alpha (e^r_cx' - k_c (e_cx - e^r_cx)),
///   e^r_cx' = -lambda_t e_tx' = lambda_t alpha v sin(phi - psi) / (d_e cos^2 psi).
///
/// Step 1 ends (latched) when |e_cx| and |e_tx| are both within `two_step_tol_px`, or when the
/// branch says the current camera is no longer behind the target's (it reached the target's plane),
/// or on a rotation-only measurement (no parallax left). The robot is then on the target's optical
/// axis facing it, at the wrong depth.
/// Step 2. w = 0 and v = -lambda_z L_v^+ (s - s*), L_v the image points' interaction with a
/// translation along the optical axis at the desired pose (x*_i / Z*_i, y*_i / Z*_i): ibvsLaw()
/// with the translation alone.

#include <vector>

#include "episervo/control/controller.h"
#include "episervo/control/ibvs_controller.h"

namespace episervo {
namespace control {

/// The two-step servo's gains, `controller.two_step_*`.
struct TwoStepParams {
  double v = 0.3;         ///< step 1: |v| [m/s], > 0
  double lambda_t = 2.0;  ///< step 1: e^r_cx = -lambda_t e_tx [-], > 0
  double kc = 1.0;        ///< step 1: tracking gain of e_cx [1/s], > 0
  double tol_px = 2.0;    ///< step 1 ends when |e_cx|, |e_tx| <= this [px], > 0
  double lambda_z = 0.3;  ///< step 2: gain of the translation on the point error [1/s], > 0
  /// Throws ConfigError naming the first member out of range.
  void validate() const;
};

/// Step 1's command from the epipoles \p e [px] and the angles recovered from them (\p a), \p alpha_x
/// [px] and \p d_e [m] believed: v = sigma V, w as above; sigma = +1 if \p target_in_front, else -1.
robot::Twist twoStepEpipoleLaw(const geometry::Epipoles& e, const geometry::EpipolarAngles& a, bool target_in_front,
                               double alpha_x, double d_e, const TwoStepParams& p);

class TwoStepController : public Controller {
 public:
  /// \p alpha_x, \p d_e: the believed focal length [px] and distance [m]; \p camera for the points.
  TwoStepController(const TwoStepParams& params, double alpha_x, double d_e, const IbvsCamera& camera);

  /// \throws std::invalid_argument if the first measurement is not valid or not finite.
  void initialize(const EpipoleMeasurement& first) override;
  robot::Twist update(double t, const EpipoleMeasurement& m) override;
  ControllerState state() const override;
  /// Step 1 needs the epipoles of the pair (current, target); step 2 servos on points.
  bool needsTargetParallax() const override { return !translating_; }
  void stop() override { stopped_ = true; }
  bool translating() const { return translating_; }

 private:
  TwoStepParams params_;
  double alpha_x_, d_e_;
  IbvsCamera camera_;
  std::vector<Eigen::Vector2d> x_, xd_;
  std::vector<double> zd_;
  geometry::EpipolarAngles angles_;
  double ecx_ref_ = 0.0, etx_ = 0.0, ecx_ = 0.0;
  bool translating_ = false;
  Law law_ = Law::Hold;
  bool stopped_ = false;
};

}  // namespace control
}  // namespace episervo
