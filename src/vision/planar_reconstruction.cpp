#include "episervo/vision/planar_reconstruction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "episervo/common/random.h"

namespace episervo {
namespace vision {

namespace {

[[noreturn]] void fail(const char* type, const char* field, const char* rule) {
  throw std::invalid_argument(std::string(type) + "." + field + " " + rule);
}

/// Normalised image coordinates K^-1 x of an absolute pixel.
Eigen::Vector3d normalised(const Eigen::Vector2d& px, const CameraModel& camera) {
  return {(px.x() - camera.u0()) / camera.alphaX(), (px.y() - camera.v0()) / camera.alphaY(), 1.0};
}

/// Columns of the camera frame in the world for a planar pose: x_c = (cos, 0, sin), y_c = (0, 1, 0), z_c = (-sin, 0,
/// cos) (geometry::cameraPoseInWorld). X_w = C + R X_c.
Eigen::Matrix3d rotationWorldFromCamera(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Eigen::Matrix3d R;
  R << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return R;
}

/// The planar essential matrix of the pair (initial, target): x_t^T E x_1 = 0 in normalised coordinates, E = [C0]_x R0
/// with C0 = (x0, 0, z0), R0 = rotationWorldFromCamera(phi0): [[0, -z0, 0], [z0 cos - x0 sin, 0, -(z0 sin + x0 cos)],
/// [0, x0, 0]].
Eigen::Vector4d planarE(double x0, double z0, double phi0) {
  const double c = std::cos(phi0), s = std::sin(phi0);
  return {-z0, z0 * c - x0 * s, -(z0 * s + x0 * c), x0};
}

/// The linear row of a pair for e = (a, b, c, d): x_t^T E x_1 = a u_t v_1 + b v_t u_1 + c v_t + d v_1.
Eigen::Vector4d planarRow(const Eigen::Vector3d& n1, const Eigen::Vector3d& nt) {
  return {nt.x() * n1.y(), nt.y() * n1.x(), nt.y(), n1.y()};
}

/// F = K^-T E K^-1 for e = (a, b, c, d).
Eigen::Matrix3d fundamentalOf(const Eigen::Vector4d& e, const Eigen::Matrix3d& Kinv) {
  Eigen::Matrix3d E;
  E << 0.0, e(0), 0.0, e(1), 0.0, e(2), 0.0, e(3), 0.0;
  return Kinv.transpose() * E * Kinv;
}

/// Signed Sampson distance [px] of a pair (absolute pixels) to x_t^T F x_1 = 0.
double sampson(const Eigen::Matrix3d& F, const Eigen::Vector2d& p1, const Eigen::Vector2d& pt) {
  const Eigen::Vector3d x1(p1.x(), p1.y(), 1.0), xt(pt.x(), pt.y(), 1.0);
  const Eigen::Vector3d Fx1 = F * x1, Ftxt = F.transpose() * xt;
  const double g2 = Fx1.head<2>().squaredNorm() + Ftxt.head<2>().squaredNorm();
  return g2 > 0.0 ? xt.dot(Fx1) / std::sqrt(g2) : 0.0;
}

/// Decomposes e = (a, b, c, d) into the bearing of C0 (one sign of the two) and phi0.
bool decompose(const Eigen::Vector4d& e, double& x0, double& z0, double& phi0) {
  const double n = std::hypot(e(0), e(3));
  if (!(n > 0.0) || !e.allFinite()) return false;
  x0 = e(3) / n;
  z0 = -e(0) / n;
  const double c = z0 * e(1) - x0 * e(2), s = -x0 * e(1) - z0 * e(2);
  if (!(std::hypot(c, s) > 0.0)) return false;
  phi0 = std::atan2(s, c);
  return true;
}

/// Midpoint triangulation of the rays x = s_t n_t (target camera) and x = C0 + s_1 R0 n_1 (initial camera), then
/// Gauss-Newton on the reprojection error in both views (normalised coordinates). Returns false when a depth is not
/// positive. \p angle: the angle between the rays [rad].
bool triangulate(const Eigen::Vector3d& C0, const Eigen::Matrix3d& R0, const Eigen::Vector3d& n1,
                 const Eigen::Vector3d& nt, Eigen::Vector3d& X, double& angle) {
  const Eigen::Vector3d d1 = R0 * n1, dt = nt;
  angle = std::acos(std::clamp(d1.normalized().dot(dt.normalized()), -1.0, 1.0));
  // min |s_t dt - C0 - s_1 d1|^2
  Eigen::Matrix2d A;
  A << dt.dot(dt), -dt.dot(d1), -dt.dot(d1), d1.dot(d1);
  const Eigen::Vector2d b(dt.dot(C0), -d1.dot(C0));
  const double det = A.determinant();
  if (!(std::fabs(det) > 1e-15)) return false;
  const Eigen::Vector2d s = A.inverse() * b;
  if (!(s(0) > 0.0 && s(1) > 0.0)) return false;
  X = 0.5 * (s(0) * dt + C0 + s(1) * d1);
  // Gauss-Newton on the 4 normalised reprojection residuals.
  const Eigen::Matrix3d R0t = R0.transpose();
  for (int it = 0; it < 5; ++it) {
    const Eigen::Vector3d Xt = X, X1 = R0t * (X - C0);
    if (!(Xt.z() > 0.0 && X1.z() > 0.0)) return false;
    Eigen::Matrix<double, 4, 3> J;
    Eigen::Vector4d r;
    r << Xt.x() / Xt.z() - nt.x(), Xt.y() / Xt.z() - nt.y(), X1.x() / X1.z() - n1.x(), X1.y() / X1.z() - n1.y();
    const double it2 = 1.0 / (Xt.z() * Xt.z()), i12 = 1.0 / (X1.z() * X1.z());
    J.row(0) << 1.0 / Xt.z(), 0.0, -Xt.x() * it2;
    J.row(1) << 0.0, 1.0 / Xt.z(), -Xt.y() * it2;
    Eigen::Matrix<double, 2, 3> P;
    P << 1.0 / X1.z(), 0.0, -X1.x() * i12, 0.0, 1.0 / X1.z(), -X1.y() * i12;
    J.bottomRows<2>() = P * R0t;
    const Eigen::Matrix3d JtJ = J.transpose() * J;
    const Eigen::Vector3d step = JtJ.ldlt().solve(J.transpose() * r);
    if (!step.allFinite()) return false;
    X -= step;
    if (step.norm() < 1e-12 * X.norm()) break;
  }
  const Eigen::Vector3d X1 = R0t * (X - C0);
  return X.z() > 0.0 && X1.z() > 0.0 && X.allFinite();
}

/// The smallest-eigenvalue eigenvector of A^T A for the given rows.
Eigen::Vector4d leastSquaresE(const std::vector<Eigen::Vector4d>& rows, const std::vector<std::size_t>& use) {
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  for (std::size_t k : use) AtA.noalias() += rows[k] * rows[k].transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(AtA);
  return eig.eigenvectors().col(0);
}

}  // namespace

void ReconstructionOptions::validate() const {
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px))
    fail("ReconstructionOptions", "threshold_px", "must be > 0");
  if (ransac_iterations <= 0) fail("ReconstructionOptions", "ransac_iterations", "must be > 0");
  if (!(min_triangulation_angle_rad >= 0.0) || !std::isfinite(min_triangulation_angle_rad))
    fail("ReconstructionOptions", "min_triangulation_angle_rad", "must be >= 0");
}

const char* ReconstructionStats::refusalReason() const {
  if (too_few_points) return "too_few_points";
  if (degenerate) return "degenerate";
  return "";
}

void ResectionOptions::validate() const {
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px)) fail("ResectionOptions", "threshold_px", "must be > 0");
  if (!(max_rms_px > 0.0) || !std::isfinite(max_rms_px)) fail("ResectionOptions", "max_rms_px", "must be > 0");
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0))
    fail("ResectionOptions", "min_inlier_fraction", "must be in [0, 1]");
  if (max_iterations <= 0) fail("ResectionOptions", "max_iterations", "must be > 0");
}

const char* ResectionStats::refusalReason() const {
  if (too_few_points) return "too_few_points";
  if (not_converged) return "not_converged";
  if (high_residual) return "high_residual";
  return "";
}

bool projectPlanar(const geometry::Pose2& pose, const Eigen::Vector3d& X, const CameraModel& camera,
                   Eigen::Vector2d& pixel) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double dx = X.x() - pose.x, dz = X.z() - pose.z;
  const double xc = dx * c + dz * s, zc = -dx * s + dz * c;
  if (!(zc > 0.0)) return false;
  pixel = {camera.u0() + camera.alphaX() * xc / zc, camera.v0() + camera.alphaY() * X.y() / zc};
  return true;
}

ReconstructionStats reconstructPlanar(const Correspondences& pair, const CameraModel& camera,
                                      const ReconstructionOptions& options, Reconstruction& out) {
  options.validate();
  if (pair.current.size() != pair.ids.size() || pair.target.size() != pair.ids.size())
    throw std::invalid_argument("reconstructPlanar: correspondences of unequal sizes");
  ReconstructionStats st;
  st.points_given = pair.size();
  out = Reconstruction{};
  const std::size_t min_points = static_cast<std::size_t>(std::max(8, options.min_points));

  // Usable pairs, in normalised coordinates.
  std::vector<std::size_t> usable;
  std::vector<Eigen::Vector3d> n1(pair.size()), nt(pair.size());
  std::vector<Eigen::Vector4d> rows(pair.size());
  for (std::size_t i = 0; i < pair.size(); ++i) {
    if (!pair.current[i].allFinite() || !pair.target[i].allFinite()) continue;
    n1[i] = normalised(pair.current[i], camera);
    nt[i] = normalised(pair.target[i], camera);
    rows[i] = planarRow(n1[i], nt[i]);
    usable.push_back(i);
  }
  if (usable.size() < min_points) {
    st.too_few_points = true;
    return st;
  }
  const Eigen::Matrix3d Kinv = camera.K().inverse();
  const double thr = options.threshold_px;
  auto inliersOf = [&](const Eigen::Vector4d& e, std::vector<std::size_t>& in, double& rms, double scale = 1.0) {
    const Eigen::Matrix3d F = fundamentalOf(e, Kinv);
    in.clear();
    double sum = 0.0;
    for (std::size_t i : usable) {
      const double d = sampson(F, pair.current[i], pair.target[i]);
      if (std::fabs(d) < scale * thr) {
        in.push_back(i);
        sum += d * d;
      }
    }
    rms = in.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(in.size()));
  };

  // 1. RANSAC on 3-point linear fits (4 unknowns up to scale), best by inlier count then RMS.
  common::Random rng(options.seed, 7);
  std::vector<std::size_t> best, in, sample(3);
  double best_rms = std::numeric_limits<double>::infinity();
  Eigen::Vector4d best_e = Eigen::Vector4d::Zero();
  for (int it = 0; it < options.ransac_iterations; ++it) {
    for (int k = 0; k < 3; ++k) {
      bool fresh;
      do {
        sample[k] = usable[rng.uniformInt(usable.size())];
        fresh = true;
        for (int j = 0; j < k; ++j) fresh = fresh && sample[j] != sample[k];
      } while (!fresh);
    }
    const Eigen::Vector4d e = leastSquaresE(rows, sample);
    double rms = 0.0;
    inliersOf(e, in, rms);
    if (in.size() > best.size() || (in.size() == best.size() && rms < best_rms)) {
      best.swap(in);
      best_rms = rms;
      best_e = e;
    }
  }
  // 2. Local optimisation: least squares on the inliers, re-classified with a threshold shrinking
  //    from 3 to 1 times threshold_px: the sample's model is a little off, and
  //    a fixed threshold would leave out exactly the pairs that would correct
  //    it (with 20 % outliers, a few trials lost 5 of 53 true points and their
  //    bearing of C0 was 1.5-2.7 deg off).
  Eigen::Vector4d e = best_e;
  for (double scale : {3.0, 2.0, 1.0, 1.0}) {
    if (best.size() < min_points) break;
    e = leastSquaresE(rows, best);
    inliersOf(e, best, best_rms, scale);
  }
  double x0 = 0.0, z0 = 0.0, phi0 = 0.0;
  if (best.size() < min_points) {
    st.too_few_points = true;
    return st;
  }
  if (!decompose(e, x0, z0, phi0)) {
    st.degenerate = true;
    return st;
  }
  // 3. Gauss-Newton on (theta, phi0), C0 = (sin theta, 0, cos theta), residuals = Sampson distances
  //    of the set, then the set re-classified by the refined E.
  double theta = std::atan2(x0, z0);
  auto residuals = [&](double th, double ph, Eigen::VectorXd& r) {
    const Eigen::Matrix3d F = fundamentalOf(planarE(std::sin(th), std::cos(th), ph), Kinv);
    r.resize(static_cast<Eigen::Index>(best.size()));
    for (std::size_t k = 0; k < best.size(); ++k)
      r(static_cast<Eigen::Index>(k)) = sampson(F, pair.current[best[k]], pair.target[best[k]]);
  };
  auto refine = [&]() {
    Eigen::VectorXd r, rp, rm;
    for (int it = 0; it < 15; ++it) {
      residuals(theta, phi0, r);
      Eigen::MatrixXd J(r.size(), 2);
      const double h = 1e-6;
      residuals(theta + h, phi0, rp);
      residuals(theta - h, phi0, rm);
      J.col(0) = (rp - rm) / (2.0 * h);
      residuals(theta, phi0 + h, rp);
      residuals(theta, phi0 - h, rm);
      J.col(1) = (rp - rm) / (2.0 * h);
      const Eigen::Matrix2d JtJ = J.transpose() * J;
      const Eigen::Vector2d step = JtJ.ldlt().solve(J.transpose() * r);
      if (!step.allFinite()) break;
      theta -= step(0);
      phi0 -= step(1);
      if (step.norm() < 1e-13) break;
    }
  };
  for (int round = 0; round < 2 && best.size() >= min_points; ++round) {
    refine();
    inliersOf(planarE(std::sin(theta), std::cos(theta), phi0), best, best_rms);
  }
  if (best.size() < min_points) {
    st.too_few_points = true;
    return st;
  }

  // 4. The sign of the baseline by cheirality: the candidate with more points in front of both cameras.
  Eigen::Matrix3d R0 = rotationWorldFromCamera(phi0);
  int best_front = -1;
  Eigen::Vector3d C0;
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector3d C(sign * std::sin(theta), 0.0, sign * std::cos(theta));
    int front = 0;
    for (std::size_t i : best) {
      Eigen::Vector3d X;
      double angle = 0.0;
      if (triangulate(C, R0, n1[i], nt[i], X, angle)) ++front;
    }
    if (front > best_front) {
      best_front = front;
      C0 = C;
    }
  }
  const double sign = C0.z() * std::cos(theta) + C0.x() * std::sin(theta) > 0.0 ? 1.0 : -1.0;

  // 5. Triangulation of the set. A pair that passes the Sampson test but triangulates behind a camera,
  //    or reprojects beyond the threshold, is a random point that fell near its
  //    epipolar line: it is dropped and E refined again without it (such points
  //    double the bearing error of C0 with 20 % outliers). Points whose rays
  //    are closer than min_triangulation_angle_rad are not kept in the scene.
  const geometry::Pose2 target{};
  std::vector<std::size_t> kept;
  for (int round = 0; round < 2; ++round) {
    C0 = Eigen::Vector3d(sign * std::sin(theta), 0.0, sign * std::cos(theta));
    R0 = rotationWorldFromCamera(phi0);
    out.initial = geometry::Pose2{C0.x(), C0.z(), geometry::wrapAngle(phi0)};
    out.ids.clear();
    out.points.clear();
    kept.clear();
    double sum2 = 0.0;
    std::size_t terms = 0;
    for (std::size_t i : best) {
      Eigen::Vector3d X;
      double angle = 0.0;
      if (!triangulate(C0, R0, n1[i], nt[i], X, angle)) continue;
      Eigen::Vector2d p1, pt;
      if (!projectPlanar(out.initial, X, camera, p1) || !projectPlanar(target, X, camera, pt)) continue;
      const double r1 = (p1 - pair.current[i]).squaredNorm(), rt = (pt - pair.target[i]).squaredNorm();
      if (!(std::sqrt(std::max(r1, rt)) < thr)) continue;
      kept.push_back(i);
      if (angle < options.min_triangulation_angle_rad) continue;
      out.ids.push_back(pair.ids[i]);
      out.points.push_back(X);
      sum2 += r1 + rt;
      terms += 2;
    }
    st.triangulated = out.size();
    st.reprojection_rms_px = terms ? std::sqrt(sum2 / static_cast<double>(terms)) : -1.0;
    if (round == 1 || kept.size() == best.size() || kept.size() < min_points) break;
    best.swap(kept);
    refine();
  }
  Eigen::VectorXd r_final;
  residuals(theta, phi0, r_final);
  st.inliers = best.size();
  st.sampson_rms_px = best.empty() ? -1.0 : std::sqrt(r_final.squaredNorm() / static_cast<double>(best.size()));
  if (out.size() < min_points) st.too_few_points = true;
  return st;
}

ResectionStats PlanarResection::resect(const Reconstruction& scene, const std::vector<int>& ids,
                                       const std::vector<Eigen::Vector2d>& pixels, const CameraModel& camera,
                                       const ResectionOptions& options, geometry::Pose2& pose) {
  options.validate();
  if (ids.size() != pixels.size())
    throw std::invalid_argument("PlanarResection::resect: ids and pixels of unequal sizes");
  ResectionStats st;
  // Match the image points to the reconstructed landmarks (both in increasing id).
  points_.clear();
  pixels_.clear();
  for (std::size_t i = 0, j = 0; i < ids.size() && j < scene.ids.size();) {
    if (ids[i] < scene.ids[j]) {
      ++i;
    } else if (scene.ids[j] < ids[i]) {
      ++j;
    } else {
      if (pixels[i].allFinite()) {
        points_.push_back(scene.points[j]);
        pixels_.push_back(pixels[i]);
      }
      ++i;
      ++j;
    }
  }
  st.points = points_.size();
  const std::size_t min_points = static_cast<std::size_t>(std::max(3, options.min_points));
  if (st.points < min_points) {
    st.too_few_points = true;
    return st;
  }
  const double ax = camera.alphaX(), ay = camera.alphaY(), u0 = camera.u0(), v0 = camera.v0();
  Eigen::Vector3d p(pose.x, pose.z, pose.phi);
  inlier_.assign(points_.size(), 1);

  // One weighted Gauss-Newton step; mode 0: Huber weights on all points, 1: inliers only. Returns false when a used
  // point is behind the camera or the system is singular. Mode 0's Huber width is max(huber_k, 2 x the median
  // reprojection error): from a distant guess (every residual large) the step is nearly least squares, and it shrinks
  // to huber_k as the pose settles (a fixed small width would make the first steps those of an L1 fit: tens of
  // iterations).
  auto step = [&](int mode, double huber_k, Eigen::Vector3d& delta) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    const double c = std::cos(p(2)), s = std::sin(p(2));
    if (mode == 0) {
      norms_.clear();
      for (std::size_t k = 0; k < points_.size(); ++k) {
        Eigen::Vector2d px;
        if (projectPlanar(geometry::Pose2{p(0), p(1), p(2)}, points_[k], camera, px))
          norms_.push_back((px - pixels_[k]).norm());
      }
      if (norms_.size() < 3) return false;
      auto mid = norms_.begin() + static_cast<std::ptrdiff_t>(norms_.size() / 2);
      std::nth_element(norms_.begin(), mid, norms_.end());
      huber_k = std::max(huber_k, 2.0 * *mid);
    }
    std::size_t used = 0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      if (mode == 1 && !inlier_[k]) continue;
      const Eigen::Vector3d& X = points_[k];
      const double dx = X.x() - p(0), dz = X.z() - p(1);
      const double xc = dx * c + dz * s, zc = -dx * s + dz * c;
      if (!(zc > 1e-9)) {
        if (mode == 1) return false;
        continue;  // behind the camera for this guess: no weight
      }
      const double iz = 1.0 / zc;
      const Eigen::Vector2d r(u0 + ax * xc * iz - pixels_[k].x(), v0 + ay * X.y() * iz - pixels_[k].y());
      // d(xc)/d(x, z, phi) = (-c, -s, zc); d(zc)/d(x, z, phi) = (s, -c, -xc).
      const Eigen::Vector3d dxc(-c, -s, zc), dzc(s, -c, -xc);
      Eigen::Matrix<double, 2, 3> J;
      J.row(0) = ax * (dxc * zc - xc * dzc).transpose() * iz * iz;
      J.row(1) = -ay * X.y() * dzc.transpose() * iz * iz;
      double w = 1.0;
      if (mode == 0) {
        const double n = r.norm();
        if (n > huber_k) w = huber_k / n;
      }
      JtJ.noalias() += w * J.transpose() * J;
      Jtr.noalias() += w * J.transpose() * r;
      ++used;
    }
    if (used < 3) return false;
    delta = JtJ.ldlt().solve(Jtr);
    return delta.allFinite();
  };
  // Positions are in initial distances and the heading in radians: 1e-9 of either is far below the noise.
  auto converged = [](const Eigen::Vector3d& d) { return d.cwiseAbs().maxCoeff() < 1e-9; };
  // After max_iterations, a step this small is convergence too (reweighting can creep).
  auto settled = [](const Eigen::Vector3d& d) { return d.cwiseAbs().maxCoeff() < 1e-6; };
  // Reprojection errors [px] of every point at p; +inf behind the camera.
  auto classify = [&](double& rms) {
    std::size_t n = 0;
    double sum = 0.0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      Eigen::Vector2d px;
      const bool front = projectPlanar(geometry::Pose2{p(0), p(1), p(2)}, points_[k], camera, px);
      const double e2 = front ? (px - pixels_[k]).squaredNorm() : std::numeric_limits<double>::infinity();
      inlier_[k] = e2 < options.threshold_px * options.threshold_px ? 1 : 0;
      if (inlier_[k]) {
        sum += e2;
        ++n;
      }
    }
    rms = n ? std::sqrt(sum / static_cast<double>(n)) : -1.0;
    return n;
  };

  // Gauss-Newton from p: Huber-weighted on all points (a few steps: reweighting converges only linearly, and it need
  // not, it only has to bring the outliers out of the threshold), then least squares on the inliers, re-classified,
  // three times; the last must converge.
  auto solve = [&](ResectionStats& out) {
    Eigen::Vector3d delta;
    int iterations = 0;
    for (; iterations < options.max_iterations / 3; ++iterations) {
      if (!step(0, 0.5 * options.threshold_px, delta)) break;
      p -= delta;
      if (settled(delta)) break;
    }
    double rms = -1.0;
    std::size_t inliers = p.allFinite() ? classify(rms) : 0;
    bool ok = false;
    for (int pass = 0; pass < 3 && inliers >= min_points; ++pass) {
      ok = false;
      for (int it = 0; it < options.max_iterations; ++it, ++iterations) {
        if (!step(1, 0.0, delta)) break;
        p -= delta;
        ok = settled(delta);
        if (converged(delta)) break;
      }
      if (!ok) break;
      inliers = classify(rms);
    }
    out.iterations += iterations;
    out.inliers = inliers;
    out.rms_px = rms;
    out.too_few_points = inliers < min_points ||
                         static_cast<double>(inliers) < options.min_inlier_fraction * static_cast<double>(out.points);
    out.not_converged = !out.too_few_points && (!ok || !p.allFinite());
    out.high_residual = !out.too_few_points && !out.not_converged && !(rms <= options.max_rms_px);
    return out.accepted();
  };
  // From the guess (the last pose: the usual case), else from the linear planar resection.
  if (!solve(st) && linearGuess(camera, options.threshold_px, p)) solve(st);
  if (st.accepted()) pose = geometry::Pose2{p(0), p(1), geometry::wrapAngle(p(2))};
  return st;
}

bool PlanarResection::linearGuess(const CameraModel& camera, double threshold_px, Eigen::Vector3d& pose) {
  // With (c, s) = (cos phi, sin phi), p = x s - z c, q = x c + z s, a point (X, Y, Z) seen at the normalised (u, v)
  // gives two equations linear in w = (c, s, p, q):
  //   u Z_c - X_c = 0:  c (u Z - X) + s (-u X - Z) + p u + q = 0,
  //   v Z_c = Y:        c (v Z) - s (v X) + p v = Y. Two points determine w; a RANSAC over pairs (fixed seed:
  //   deterministic), the least-squares w on the inliers, then (phi, x, z) = (atan2(s, c), s p + c q, -c p + s q) with
  //   (p, q) / |(c, s)|.
  const std::size_t n = points_.size();
  auto rowsOf = [&](std::size_t k, Eigen::Matrix<double, 2, 4>& A, Eigen::Vector2d& y) {
    const Eigen::Vector3d& X = points_[k];
    const double u = (pixels_[k].x() - camera.u0()) / camera.alphaX();
    const double v = (pixels_[k].y() - camera.v0()) / camera.alphaY();
    A << u * X.z() - X.x(), -u * X.x() - X.z(), u, 1.0, v * X.z(), -v * X.x(), v, 0.0;
    y << 0.0, X.y();
  };
  auto poseOf = [](const Eigen::Vector4d& w, Eigen::Vector3d& out) {
    const double k = std::hypot(w(0), w(1));
    if (!(k > 0.0) || !w.allFinite()) return false;
    const double c = w(0) / k, s = w(1) / k, pp = w(2) / k, qq = w(3) / k;
    out << s * pp + c * qq, -c * pp + s * qq, std::atan2(s, c);
    return true;
  };
  auto fit = [&](const std::vector<std::size_t>& use, Eigen::Vector3d& out) {
    Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Aty = Eigen::Vector4d::Zero();
    Eigen::Matrix<double, 2, 4> A;
    Eigen::Vector2d y;
    for (std::size_t k : use) {
      rowsOf(k, A, y);
      AtA.noalias() += A.transpose() * A;
      Aty.noalias() += A.transpose() * y;
    }
    const Eigen::FullPivLU<Eigen::Matrix4d> lu(AtA);
    if (lu.rank() < 4) return false;
    return poseOf(lu.solve(Aty), out);
  };
  auto inliersAt = [&](const Eigen::Vector3d& q, std::vector<std::size_t>& in) {
    in.clear();
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector2d px;
      if (projectPlanar(geometry::Pose2{q(0), q(1), q(2)}, points_[k], camera, px) &&
          (px - pixels_[k]).norm() < threshold_px)
        in.push_back(k);
    }
  };
  common::Random rng(0, 11);
  std::vector<std::size_t> sample(2), in, best;
  Eigen::Vector3d candidate, found = pose;
  for (int it = 0; it < 100; ++it) {
    sample[0] = rng.uniformInt(n);
    do sample[1] = rng.uniformInt(n);
    while (sample[1] == sample[0]);
    if (!fit(sample, candidate)) continue;
    inliersAt(candidate, in);
    if (in.size() > best.size()) {
      best.swap(in);
      found = candidate;
    }
  }
  if (best.size() < 3 || !fit(best, found)) return false;
  pose = found;
  return true;
}

}  // namespace vision
}  // namespace episervo
