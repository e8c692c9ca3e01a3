// Geometry: analytic epipoles (5) against ViSP's projection, polar coordinates (7),
// the branch, and (8) as the time derivative of (5) along (4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>

#include "episervo/control/decoupling.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/robot/unicycle.h"

using episervo::geometry::Pose2;
namespace geo = episervo::geometry;

namespace {
constexpr double kAlpha = 600.0;  // px: f = 6 mm, pixel 10 um

// Random poses behind the target (z < 0), heading within +-60 deg, away from the
// singularity |e_cx| = 0 by at least 2 deg so that (8) is well conditioned.
std::vector<Pose2> randomPoses(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-8.0, 8.0), uz(-25.0, -3.0), uphi(-1.0, 1.0);
  std::vector<Pose2> out;
  while (static_cast<int>(out.size()) < n) {
    Pose2 p{ux(rng), uz(rng), uphi(rng)};
    const double a = std::atan(geo::analyticEpipoles(p, kAlpha).ecx / kAlpha);
    if (std::fabs(a) > 2.0 * M_PI / 180.0) out.push_back(p);
  }
  return out;
}

// u coordinate (relative to the principal point) of a world point seen by camera cMw.
double projectU(const vpHomogeneousMatrix& cMw, double X, double Y, double Z) {
  vpCameraParameters cam(kAlpha, kAlpha, 320.0, 240.0);
  vpPoint P(X, Y, Z);
  P.project(cMw);
  double u = 0.0, v = 0.0;
  vpMeterPixelConversion::convertPoint(cam, P.get_x(), P.get_y(), u, v);
  return u - 320.0;
}
}  // namespace

TEST(Pose, CameraAxisFollowsHeadingOfEq4) {
  for (double phi : {-1.2, -0.3, 0.0, 0.4, 1.5}) {
    const vpHomogeneousMatrix wMc = geo::cameraPoseInWorld({1.0, -5.0, phi});
    // Third column = optical axis in the world = direction of motion of (4) for v > 0.
    EXPECT_NEAR(wMc[0][2], -std::sin(phi), 1e-15);
    EXPECT_NEAR(wMc[1][2], 0.0, 1e-15);
    EXPECT_NEAR(wMc[2][2], std::cos(phi), 1e-15);
    EXPECT_NEAR(wMc[0][3], 1.0, 1e-15);
    EXPECT_NEAR(wMc[2][3], -5.0, 1e-15);
  }
}

TEST(Pose, WrapAngleToHalfOpenInterval) {
  EXPECT_NEAR(geo::wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(geo::wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(geo::wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(geo::wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-12);
}

TEST(AnalyticEpipoles, EqualViSPProjectionOfTheOtherCameraCentre) {
  for (const Pose2& p : randomPoses(1, 200)) {
    const geo::Epipoles e = geo::analyticEpipoles(p, kAlpha);
    const vpHomogeneousMatrix cMw = geo::worldPoseInCamera(p);
    // Current image: the target camera centre (world origin) projected in the current camera.
    const double ecx = projectU(cMw, 0.0, 0.0, 0.0);
    // Target image: the current camera centre projected in the target camera (identity pose).
    const double etx = projectU(vpHomogeneousMatrix(), p.x, 0.0, p.z);
    // Relative tolerance: both sides are double-precision evaluations of the same ratio.
    EXPECT_NEAR(e.ecx, ecx, 1e-9 * (1.0 + std::fabs(ecx))) << p.x << " " << p.z << " " << p.phi;
    EXPECT_NEAR(e.etx, etx, 1e-9 * (1.0 + std::fabs(etx)));
  }
}

TEST(AnalyticEpipoles, AtInfinityWhenACentreIsInTheOtherPrincipalPlane) {
  const geo::Epipoles e = geo::analyticEpipoles({2.0, 0.0, 0.0}, kAlpha);
  EXPECT_TRUE(std::isinf(e.etx));
  EXPECT_GT(e.etx, 0.0);
}

TEST(Polar, Eq7RoundTripWithPositiveDistance) {
  for (const Pose2& p : randomPoses(2, 100)) {
    const geo::Polar pc = geo::polarFromPose(p);
    EXPECT_GT(pc.d, 0.0);
    EXPECT_NEAR(-pc.d * std::sin(pc.psi), p.x, 1e-12);
    EXPECT_NEAR(pc.d * std::cos(pc.psi), p.z, 1e-12);
  }
}

TEST(Polar, AnglesFromEpipolesAndBranchRecoverPsiAndPhiMinusPsi) {
  for (const Pose2& p : randomPoses(3, 200)) {
    const geo::Epipoles e = geo::analyticEpipoles(p, kAlpha);
    const geo::Branch b = geo::analyticBranch(p);
    const geo::EpipolarAngles a = geo::anglesFromEpipoles(e, b, kAlpha);
    const geo::Polar pc = geo::polarFromPose(p);
    EXPECT_NEAR(geo::wrapAngle(a.psi - pc.psi), 0.0, 1e-9);
    EXPECT_NEAR(geo::wrapAngle(a.phi_minus_psi - (p.phi - pc.psi)), 0.0, 1e-9);
    EXPECT_NEAR(a.singular_distance, std::fabs(std::atan(e.ecx / kAlpha)), 1e-15);
  }
}

TEST(Polar, BranchOfATeachByShowingStart) {
  // Robot behind the target, looking at it: the target is in front, the robot behind the target.
  const geo::Branch b = geo::analyticBranch({-3.0, -8.0, -30.0 * M_PI / 180.0});
  EXPECT_TRUE(b.target_in_front);
  EXPECT_TRUE(b.current_behind_target);
  // Robot past the target: the target camera centre is behind it.
  const geo::Branch past = geo::analyticBranch({0.0, 2.0, 0.0});
  EXPECT_FALSE(past.target_in_front);
  EXPECT_FALSE(past.current_behind_target);
}

// (8): d/dt [e_cx, e_tx] along (4) equals M(phi, psi) [v, w], with d > 0 and the branch
// recovered from the epipoles. Central differences of step h have error O(h^2 e''').
TEST(DecouplingMatrix, Eq8IsTheTimeDerivativeOfEq5AlongEq4) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uv(-1.0, 1.0), uw(-0.5, 0.5);
  const double h = 1e-5;
  for (const Pose2& p : randomPoses(5, 200)) {
    const episervo::robot::Twist u{uv(rng), uw(rng)};
    const geo::Epipoles ep = geo::analyticEpipoles(episervo::robot::integrate(p, u, h), kAlpha);
    const geo::Epipoles em = geo::analyticEpipoles(episervo::robot::integrate(p, u, -h), kAlpha);
    const double decx = (ep.ecx - em.ecx) / (2.0 * h), detx = (ep.etx - em.etx) / (2.0 * h);
    const geo::EpipolarAngles a =
        geo::anglesFromEpipoles(geo::analyticEpipoles(p, kAlpha), geo::analyticBranch(p), kAlpha);
    const vpMatrix M = episervo::control::decouplingMatrix(kAlpha, geo::polarFromPose(p).d, a.phi_minus_psi, a.psi);
    const double pred_c = M[0][0] * u.v + M[0][1] * u.w;
    const double pred_t = M[1][0] * u.v + M[1][1] * u.w;
    EXPECT_NEAR(decx, pred_c, 1e-5 * (1.0 + std::fabs(pred_c)));
    EXPECT_NEAR(detx, pred_t, 1e-5 * (1.0 + std::fabs(pred_t)));
  }
}

TEST(DecouplingMatrix, InverseEq9TimesEq8IsIdentity) {
  for (const Pose2& p : randomPoses(6, 200)) {
    const geo::Polar pc = geo::polarFromPose(p);
    const double pmp = p.phi - pc.psi;
    const vpMatrix I = episervo::control::decouplingMatrix(kAlpha, pc.d, pmp, pc.psi) *
                       episervo::control::decouplingMatrixInverse(kAlpha, pc.d, pmp, pc.psi);
    EXPECT_NEAR(I[0][0], 1.0, 1e-10);
    EXPECT_NEAR(I[0][1], 0.0, 1e-10);
    EXPECT_NEAR(I[1][0], 0.0, 1e-10);
    EXPECT_NEAR(I[1][1], 1.0, 1e-10);
  }
}

TEST(DecouplingMatrix, InverseRefusesTheSingularity) {
  EXPECT_THROW(episervo::control::decouplingMatrixInverse(kAlpha, 10.0, M_PI, 0.3), std::domain_error);
  EXPECT_THROW(episervo::control::decouplingMatrixInverse(kAlpha, 10.0, 0.0, 0.3), std::domain_error);
}
