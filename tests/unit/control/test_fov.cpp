// Field of view (README, "Keeping the scene in view"): the FOV-aware references and the FOV guard
// bound the image of the target camera centre, e_cx, and of the target's axis point, at random starts
// and states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/control/references.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/robot/unicycle.h"
#include "episervo/common/random.h"
#include "analytic_measurement.h"

namespace ctl = episervo::control;
namespace geo = episervo::geometry;

namespace {
constexpr double kAlpha = 600.0;
constexpr double kDeg = M_PI / 180.0;

using episervo::test::measure;  // analytic_measurement.h

ctl::EpipolarSmcParams fovParams() {
  ctl::EpipolarSmcParams p;
  p.fov_aware = true;
  p.fov_half_width = 320.0;
  p.fov_margin = 40.0;  // the scenario default: |e_cx| <= 280 px
  return p;
}

/// Angle of the target's axis point at the robot's distance, a - beta / 2 [rad].
double axisAngle(double ecx, double etx, double alpha) { return std::atan(ecx / alpha) - 0.5 * std::atan(etx / alpha); }

/// The task's FovReferenceParams for \p p (as EpipolarSmcTask::initialize builds them).
ctl::FovReferenceParams referenceParams(const ctl::EpipolarSmcParams& p) {
  ctl::FovReferenceParams f;
  f.alpha_x = p.alpha_x;
  f.amplitude_max = p.fov_reference_fraction * p.ecxMax();
  f.ratio = p.fov_ratio;
  f.min_amplitude = p.singular_amplitude;
  f.turn_rate = p.N;
  f.axis_angle_max = std::atan(p.fov_reference_fraction * (p.fov_half_width - p.fov_axis_margin) / p.alpha_x);
  f.reverse_bearing = p.fov_reverse_bearing;
  f.switch_bearing = p.fov_switch_bearing;
  return f;
}
}  // namespace

// The references at 2000 random starts, e_cx(0) in [-1500, 1500] px (far outside the image included),
// e_tx(0) in [-900, 900] px (bearings up to 56 deg): they start at the measured e_cx(0) (no reaching
// phase), never exceed max(|e_cx(0)|, A_max), are inside A_max once the first blend is over, keep the
// axis point within theta_m when e_cx(0) does, end on the paper's branch (sign opposite to e_tx), are
// zero after T, and their derivatives are those of the values (finite differences; at the kinks of
// min() the difference lies between the one-sided derivatives).
TEST(FovReferences, StartAtTheMeasuredEpipoleAndStayWithinTheBounds) {
  const ctl::FovReferenceParams f = referenceParams(fovParams());
  episervo::common::Random rng(14, 1);
  int reversing = 0, same_sign = 0;
  for (int i = 0; i < 2000; ++i) {
    const double ecx0 = rng.uniform(-1500.0, 1500.0), etx0 = rng.uniform(-900.0, 900.0);
    const double T = 100.0;
    const auto r = ctl::EpipoleReferenceTrajectory::fovAware(ecx0, etx0, T, f);
    reversing += r.reverses();
    same_sign += ecx0 * etx0 > 0.0;
    ASSERT_DOUBLE_EQ(r.at(0.0).ecx, ecx0);
    ASSERT_DOUBLE_EQ(r.at(0.0).etx, etx0);
    const double bound0 = std::max(std::fabs(ecx0), f.amplitude_max) + 1e-9;
    const bool axis_inside0 = std::fabs(axisAngle(ecx0, etx0, f.alpha_x)) <= f.axis_angle_max;
    for (double t = 0.0; t <= T + 5.0; t += 0.25) {
      const ctl::EpipoleReference e = r.at(t);
      ASSERT_LE(std::fabs(e.ecx), bound0) << "start " << ecx0 << ", " << etx0 << " t " << t;
      if (t >= r.turnDuration()) {
        ASSERT_LE(std::fabs(e.ecx), f.amplitude_max + 1e-9) << "start " << ecx0 << ", " << etx0 << " t " << t;
        ASSERT_LE(std::fabs(axisAngle(e.ecx, e.etx, f.alpha_x)), f.axis_angle_max + 1e-12)
            << "start " << ecx0 << ", " << etx0 << " t " << t;
      } else if (axis_inside0) {
        ASSERT_LE(std::fabs(axisAngle(e.ecx, e.etx, f.alpha_x)), f.axis_angle_max + 1e-12);
      }
      if (t > T) {
        ASSERT_EQ(e.ecx, 0.0);
        ASSERT_EQ(e.ecx_dot, 0.0);
      }
    }
    // On the paper's branch once the turn (and a reverse) is over.
    const double t_end = std::max(r.turnDuration(), r.switchTime() + r.switchDuration()) + 1.0;
    if (etx0 != 0.0 && t_end < T) {
      EXPECT_LT(r.at(t_end).ecx * etx0, 0.0) << ecx0 << ", " << etx0;
    }
    for (double t = 0.3; t < T; t += 3.7) {
      const double h = 1e-5;
      const double fd = (r.at(t + h).ecx - r.at(t - h).ecx) / (2.0 * h);
      const double d1 = r.at(t - h).ecx_dot, d2 = r.at(t + h).ecx_dot;
      const double tol = 1e-4 * (1.0 + std::fabs(fd));
      ASSERT_GE(fd, std::min(d1, d2) - tol) << "start " << ecx0 << ", " << etx0 << " t " << t;
      ASSERT_LE(fd, std::max(d1, d2) + tol) << "start " << ecx0 << ", " << etx0 << " t " << t;
      ASSERT_NEAR((r.at(t + h).etx - r.at(t - h).etx) / (2.0 * h), r.at(t).etx_dot, 1e-4);
    }
  }
  EXPECT_GT(reversing, 100);  // bearings beyond beta_rev occur, and same-sign starts (the paper's swing)
  EXPECT_GT(same_sign, 800);
}

// The same-sign start of issue #14, (6, -12, -15 deg): e_cx(0) = -532 px (outside the image),
// e_tx(0) = -300 px. The paper's (18) asks for +532 px at once; the FOV-aware reference starts at -532,
// turns through the singularity to the branch of opposite sign, and stays within A_max afterwards.
TEST(FovReferences, TheSameSignStartOfTheIssueTurnsInsideTheImage) {
  const ctl::EpipolarSmcParams p = fovParams();
  const geo::Epipoles e0 = geo::analyticEpipoles({6.0, -12.0, -15.0 * kDeg}, kAlpha);
  ASSERT_NEAR(e0.ecx, -532.0, 1.0);
  ASSERT_NEAR(e0.etx, -300.0, 1e-9);
  const ctl::EpipoleReferenceTrajectory paper(e0.ecx, e0.etx, p.T, std::fabs(std::atan(e0.ecx / kAlpha)), p.Th,
                                              p.singular_amplitude);
  EXPECT_NEAR(paper.at(0.0).ecx, 532.0, 1.0);  // outside the image, on the far side
  const auto r = ctl::EpipoleReferenceTrajectory::fovAware(e0.ecx, e0.etx, p.T, referenceParams(p));
  EXPECT_FALSE(r.reverses());  // bearing 26.6 deg < beta_rev
  EXPECT_GT(r.turnDuration(), 1.0);
  EXPECT_LT(r.turnDuration(), 15.0);
  EXPECT_GT(r.at(r.turnDuration()).ecx, 0.0);
  EXPECT_LE(r.at(r.turnDuration()).ecx, 0.9 * 280.0);
}

// The FOV guard at 20 000 random states whose e_cx or axis point is at or beyond its bound, with the
// controller's beliefs off the truth (alpha_x,e in [450, 750] px, d_e in [3, 40] m, true alpha 600 px)
// and random times (every law: decoupling, bounded, terminal): one tiny step of the true kinematics (4)
// with the command never moves that image point outwards. The guard uses only the sign of
// sin(phi - psi) and of the point's position: (8) holds for every d > 0.
TEST(FovGuard, NoCommandMovesAPointAtItsBoundOutwards) {
  episervo::common::Random rng(14, 2);
  int tested_ecx = 0, tested_axis = 0, guarded = 0;
  for (int i = 0; i < 200000 && (tested_ecx < 20000 || tested_axis < 20000); ++i) {
    ctl::EpipolarSmcParams p = fovParams();
    p.alpha_x = rng.uniform(450.0, 750.0);
    p.d = rng.uniform(3.0, 40.0);
    const geo::Pose2 pose{rng.uniform(-10.0, 10.0), rng.uniform(-25.0, -0.3), rng.uniform(-1.45, 1.45)};
    const ctl::EpipoleMeasurement m = measure(pose);  // true alpha: what the camera measures
    if (!std::isfinite(m.e.ecx) || !m.branch.target_in_front) continue;
    const double ecx_max = p.ecxMax();
    const double axis_max = std::atan((p.fov_half_width - p.fov_axis_margin) / p.alpha_x);
    const double axis = axisAngle(m.e.ecx, m.e.etx, p.alpha_x);
    const bool at_ecx = std::fabs(m.e.ecx) >= ecx_max, at_axis = std::fabs(axis) >= axis_max;
    if (!at_ecx && !at_axis) continue;
    ctl::EpipolarSmcTask task(p);
    const geo::Pose2 start{rng.uniform(-8.0, 8.0), rng.uniform(-25.0, -6.0), rng.uniform(-0.5, 0.5)};
    task.initialize(measure(start));
    const double t = rng.uniform(0.0, 120.0);
    const vpColVector& u = task.computeControlLaw(t, m);
    if (task.getLaw() == ctl::Law::Hold) continue;
    guarded += task.fovGuardActive();
    // One step of 1 us of (4): the true image points move by their rates times 1 us.
    const double dt = 1e-6;
    const geo::Pose2 next = episervo::robot::integrate(pose, {u[0], u[1]}, dt);
    const geo::Epipoles e1 = geo::analyticEpipoles(next, kAlpha);
    // Tolerance: the second-order term of the step, |rate|^2 dt^2-level, far below 1e-9 px.
    if (at_ecx) {
      ++tested_ecx;
      ASSERT_LE(std::fabs(e1.ecx) - std::fabs(m.e.ecx), 1e-9)
          << "pose " << pose.x << ", " << pose.z << ", " << pose.phi << " law " << ctl::toString(task.getLaw());
    }
    if (at_axis) {
      ++tested_axis;
      ASSERT_LE(std::fabs(axisAngle(e1.ecx, e1.etx, p.alpha_x)) - std::fabs(axis), 1e-12)
          << "pose " << pose.x << ", " << pose.z << ", " << pose.phi << " law " << ctl::toString(task.getLaw());
    }
  }
  EXPECT_GE(tested_ecx, 20000);
  EXPECT_GE(tested_axis, 20000);
  EXPECT_GT(guarded, 1000);  // the guard did act (the laws alone push outwards at many of these states)
}

// The closed loop (analytic epipoles, dt = 10 ms, 120 s) from 60 random starts of the sweep's box
// x in [-8, 8] m, z in [-25, -6] m, phi in [-30, 30] deg: |e_cx| never exceeds max(|e_cx(0)|, e_max) + 3 px
// and, once inside, e_max + 3 px (3 px: one period of the fastest turn, alpha N dt = 2.4 px, rounded up),
// and the runs converge (|x| <= 1 cm, |phi| <= 0.5 deg at the end). The paper's law, for contrast,
// leaves the bound on the same-sign starts.
TEST(FovLoop, RandomStartsKeepTheTargetCentreInsideTheBound) {
  const ctl::EpipolarSmcParams p = fovParams();
  episervo::common::Random rng(14, 3);
  int paper_outside = 0, same_sign = 0;
  for (int i = 0; i < 60; ++i) {
    const geo::Pose2 start{rng.uniform(-8.0, 8.0), rng.uniform(-25.0, -6.0), rng.uniform(-30.0, 30.0) * kDeg};
    const double e0 = std::fabs(geo::analyticEpipoles(start, kAlpha).ecx);
    same_sign += geo::analyticEpipoles(start, kAlpha).ecx * geo::analyticEpipoles(start, kAlpha).etx > 0.0;
    for (bool fov : {true, false}) {
      ctl::EpipolarSmcParams q = p;
      q.fov_aware = fov;
      ctl::EpipolarSmcTask task(q);
      task.initialize(measure(start));
      geo::Pose2 pose = start;
      bool inside = e0 <= p.ecxMax();
      double worst = 0.0;
      for (int k = 0; k <= 12000; ++k) {
        const ctl::EpipoleMeasurement m = measure(pose);
        const double e = std::fabs(m.e.ecx);
        // At the target (arrival, then the terminal rotation) e_cx is no longer the scene's direction.
        if (!task.hasArrived() && m.branch.target_in_front && 0.01 * k <= q.T) {
          inside = inside || e <= p.ecxMax();
          worst = std::max(worst, inside ? e - p.ecxMax() : e - e0);
        }
        const vpColVector& u = task.computeControlLaw(0.01 * k, m);
        const episervo::robot::Twist w{std::clamp(u[0], -1.2, 1.2), std::clamp(u[1], -2.0, 2.0)};
        pose = episervo::robot::integrate(pose, w, 0.01);
      }
      if (fov) {
        EXPECT_LE(worst, 3.0) << "start " << start.x << ", " << start.z << ", " << start.phi / kDeg;
        EXPECT_LE(std::fabs(pose.x), 0.01) << "start " << start.x << ", " << start.z << ", " << start.phi / kDeg;
        EXPECT_LE(std::fabs(pose.phi), 0.5 * kDeg)
            << "start " << start.x << ", " << start.z << ", " << start.phi / kDeg;
      } else {
        paper_outside += worst > 3.0;
      }
    }
  }
  EXPECT_GT(same_sign, 20);
  EXPECT_GT(paper_outside, 10);
}
