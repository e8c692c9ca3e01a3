// Numerical routines of the fixed-size two-view algebra (src/vision/two_view.h, internal to the vision
// library) against Eigen's reference solver.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cfloat>
#include <cmath>

#include "episervo/common/random.h"
#include "two_view.h"

namespace tv = episervo::vision::two_view;

namespace {

/// The 4x4 normal matrix of OpenCV's linear triangulation as the cheirality builds it: a landmark at depth \p depth
/// [baselines] seen from the current camera [I 0] and the target camera [R t], the rays' normalised coordinates
/// perturbed by \p noise (the image noise over the focal length), \p bearing rad off the optical axis.
Eigen::Matrix4d triangulationMatrix(double depth, double angle, double noise, double bearing,
                                    episervo::common::Random& rng) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d t =
      Eigen::Vector3d(rng.uniform(-1.0, 1.0), rng.uniform(-0.2, 0.2), rng.uniform(-1.0, 1.0)).normalized();
  const Eigen::Vector3d X(depth * std::tan(bearing), depth * rng.uniform(-0.2, 0.2), depth);
  const Eigen::Vector3d Xt = R * X + t;
  const Eigen::Vector3d fc(X.x() / X.z() + noise * rng.normal(), X.y() / X.z() + noise * rng.normal(), 1.0);
  const Eigen::Vector3d ft(Xt.x() / Xt.z() + noise * rng.normal(), Xt.y() / Xt.z() + noise * rng.normal(), 1.0);
  return tv::triangulationNormalMatrix(fc, ft, R, t);
}

/// Distance between two unit vectors up to their sign.
double unsignedDistance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

// The secular-equation eigenvector against Eigen's solver, on the triangulations the cheirality
// meets: depths 0.05-1000 baselines (the vote's max_depth), noise 0-2 px at a 600 px focal length
// (also on the wrong side of a camera: negative depths). Tolerance: both are eigenvectors to rounding,
// the secular one with a residual below 1e-14 trace M (its acceptance test), Eigen's below ~1e-15
// |M|; an eigenvector with residual r is within r / (lambda_2 - lambda_1) of the true one
// (Davis-Kahan), so they agree within 2e-14 trace M / (lambda_2 - lambda_1).
TEST(SmallestEigenvector4, AgreesWithEigenOnTriangulationMatrices) {
  episervo::common::Random rng(16, 7);
  int settled = 0, trials = 0;
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double depth = (k % 3 == 0 ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-1.3, 3.0));
    const Eigen::Matrix4d M =
        triangulationMatrix(depth, rng.uniform(-0.6, 0.6), rng.uniform(0.0, 2.0) / 600.0, rng.uniform(-0.5, 0.5), rng);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(M);
    ASSERT_EQ(eig.info(), Eigen::Success);
    const Eigen::Vector4d lambda = eig.eigenvalues();
    ++trials;
    Eigen::Vector4d x;
    if (!tv::smallestEigenvector4(M, x)) continue;
    ++settled;
    EXPECT_NEAR(x.norm(), 1.0, 1e-14);
    EXPECT_GT(x(3), 0.0);
    const double tolerance = 2e-14 * M.trace() / (lambda(1) - lambda(0)) + 1e-15;
    const double error = unsignedDistance(x, eig.eigenvectors().col(0));
    EXPECT_LE(error, tolerance) << "trial " << k << ", eigenvalues " << lambda.transpose();
    worst = std::max(worst, error / tolerance);
  }
  // It is the cheirality's fast path: it must settle on most of them (here 88 %: the far points,
  // w ~ 0, are refused; on the exact triangulations of the estimated fig2_a run at sigma = 1 px, 98 %).
  EXPECT_GT(settled, 0.8 * trials);
  std::printf("settled on %d of %d; worst error %.3g of the tolerance\n", settled, trials, worst);
}

// Where it cannot be trusted it says so (the caller falls back to an eigen solver): a zero matrix,
// a non-finite one, and a smallest eigenvector with w = 0 (a point at infinity: M3 - lambda I singular).
TEST(SmallestEigenvector4, RefusesWhatItCannotSolve) {
  Eigen::Vector4d x;
  EXPECT_FALSE(tv::smallestEigenvector4(Eigen::Matrix4d::Zero(), x));
  Eigen::Matrix4d nan = Eigen::Matrix4d::Identity();
  nan(1, 2) = nan(2, 1) = std::nan("");
  EXPECT_FALSE(tv::smallestEigenvector4(nan, x));
  // diag(0, 1, 2, 3): the smallest eigenvector is (1, 0, 0, 0), w = 0.
  EXPECT_FALSE(tv::smallestEigenvector4(Eigen::Vector4d(0.0, 1.0, 2.0, 3.0).asDiagonal(), x));
  // The same rotated a little out of w = 0: solved, or refused, never wrong.
  Eigen::Matrix4d M = Eigen::Vector4d(1e-9, 1.0, 2.0, 3.0).asDiagonal();
  const double c = std::cos(1e-6), s = std::sin(1e-6);
  Eigen::Matrix4d G = Eigen::Matrix4d::Identity();
  G(0, 0) = G(3, 3) = c;
  G(0, 3) = -s;
  G(3, 0) = s;
  M = G * M * G.transpose();
  if (tv::smallestEigenvector4(M, x)) {
    EXPECT_LT(unsignedDistance(x, G.col(0)), 1e-12);
  }
}

}  // namespace
