#include "episervo/vision/planar_reconstruction.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "episervo/common/random.h"
#include "episervo/vision/planar_fundamental.h"

namespace episervo {
namespace vision {

namespace {

[[noreturn]] void fail(const char *type, const char *field, const char *rule) {
  throw std::invalid_argument(std::string(type) + "." + field + " " + rule);
}

/// Normalised image coordinates K^-1 x of an absolute pixel.
Eigen::Vector3d normalised(const Eigen::Vector2d &px, const CameraModel &camera) {
  return {(px.x() - camera.u0()) / camera.alphaX(), (px.y() - camera.v0()) / camera.alphaY(), 1.0};
}

/// Columns of the camera frame in the world for a planar pose: x_c = (cos, 0,
/// sin), y_c = (0, 1, 0), z_c = (-sin, 0, cos) (geometry::cameraPoseInWorld).
/// X_w = C + R X_c.
Eigen::Matrix3d rotationWorldFromCamera(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Eigen::Matrix3d R;
  R << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return R;
}

/// Midpoint triangulation of the rays x = s_t n_t (target camera) and x = C0 +
/// s_1 R0 n_1 (initial camera), then Gauss-Newton on the reprojection error in
/// both views (normalised coordinates). Returns false when a depth is not
/// positive. \p angle: the angle between the rays [rad].
bool triangulate(const Eigen::Vector3d &C0, const Eigen::Matrix3d &R0, const Eigen::Vector3d &n1,
                 const Eigen::Vector3d &nt, Eigen::Vector3d &X, double &angle) {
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

}  // namespace

void ReconstructionOptions::validate() const {
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px))
    fail("ReconstructionOptions", "threshold_px", "must be > 0");
  if (ransac_iterations <= 0) fail("ReconstructionOptions", "ransac_iterations", "must be > 0");
  if (!(min_triangulation_angle_rad >= 0.0) || !std::isfinite(min_triangulation_angle_rad))
    fail("ReconstructionOptions", "min_triangulation_angle_rad", "must be >= 0");
}

const char *ReconstructionStats::refusalReason() const {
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

const char *ResectionStats::refusalReason() const {
  if (too_few_points) return "too_few_points";
  if (not_converged) return "not_converged";
  if (high_residual) return "high_residual";
  return "";
}

bool projectPlanar(const geometry::Pose2 &pose, const Eigen::Vector3d &X, const CameraModel &camera,
                   Eigen::Vector2d &pixel) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double dx = X.x() - pose.x, dz = X.z() - pose.z;
  const double xc = dx * c + dz * s, zc = -dx * s + dz * c;
  if (!(zc > 0.0)) return false;
  pixel = {camera.u0() + camera.alphaX() * xc / zc, camera.v0() + camera.alphaY() * X.y() / zc};
  return true;
}

ReconstructionStats reconstructPlanar(const Correspondences &pair, const CameraModel &camera,
                                      const ReconstructionOptions &options, Reconstruction &out) {
  options.validate();
  if (pair.current.size() != pair.ids.size() || pair.target.size() != pair.ids.size())
    throw std::invalid_argument("reconstructPlanar: correspondences of unequal sizes");
  ReconstructionStats st;
  st.points_given = pair.size();
  out = Reconstruction{};
  const std::size_t min_points = static_cast<std::size_t>(std::max(8, options.min_points));

  // Usable pairs: centred pixels for the planar F
  // (vision/planar_fundamental.h), normalised rays for the triangulation.
  std::vector<std::size_t> index;
  std::vector<Eigen::Vector2d> c1, ct;
  for (std::size_t i = 0; i < pair.size(); ++i) {
    if (!pair.current[i].allFinite() || !pair.target[i].allFinite()) continue;
    index.push_back(i);
    c1.push_back(camera.toCentred(pair.current[i]));
    ct.push_back(camera.toCentred(pair.target[i]));
  }
  if (index.size() < min_points) {
    st.too_few_points = true;
    return st;
  }
  const PlanarPoints points{c1.data(), ct.data(), c1.size()};
  const PlanarIntrinsics K{camera.alphaX(), camera.alphaY()};

  // 1. The planar F of the pair: 3-point RANSAC with local optimisation,
  // inliers in front of both cameras,
  //    refined on the Sampson distance (planar_ransac's solver), then its
  //    relative pose in closed form.
  PlanarRansacOptions ro;
  ro.threshold_px = options.threshold_px;
  ro.max_iterations = options.ransac_iterations;
  // Once per run, so every sample is drawn: the adaptive stop assumes one structure, and far from the target
  // (features mostly on the far walls) a wrong model can fit nearly as many pairs as the true one; its
  // samples, met first, stopped the search after 10 (ORB at (7, -18, 9): 58 against 63 inliers, C0 on
  // the wrong side of the target's axis; README, Pixels in the loop).
  ro.min_iterations = options.ransac_iterations;
  ro.cheirality = K;
  ro.seed = options.seed;
  PlanarWorkspace ws;
  PlanarFundamental model;
  const PlanarRansacStats rs = ransacPlanar(points, ro, ws, model);
  if (!rs.success) {
    st.degenerate = true;
    return st;
  }
  std::vector<std::uint8_t> mask = ws.inliers;
  const geometry::Pose2 target{};
  std::vector<std::uint8_t> kept(points.size, 0);
  for (int round = 0; round < 2; ++round) {
    if (static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1)) < min_points) {
      st.too_few_points = true;
      return st;
    }
    PlanarMotion motion;
    if (planarRelativePose(model, K, points, mask.data(), motion) == 0) {
      st.degenerate = true;
      return st;
    }
    // X_t = R_y(theta) X_1 + t: the initial centre is t, the initial camera's
    // heading is -theta.
    const Eigen::Vector3d C0 = motion.t;
    const double phi0 = geometry::wrapAngle(-motion.theta);
    const Eigen::Matrix3d R0 = rotationWorldFromCamera(phi0);
    out.initial = geometry::Pose2{C0.x(), C0.z(), phi0};
    out.ids.clear();
    out.points.clear();
    // 2. Triangulation of the inliers. A pair that passes the Sampson test but
    // triangulates behind a camera,
    //    or reprojects beyond the threshold, is a random point that fell near
    //    its epipolar line: it is dropped and F refined once more without it.
    //    Points whose rays are closer than min_triangulation_angle_rad (their
    //    depth would be noise) are not kept in the scene.
    double sum2 = 0.0;
    std::size_t terms = 0;
    bool dropped = false;
    for (std::size_t k = 0; k < points.size; ++k) {
      kept[k] = 0;
      if (!mask[k]) continue;
      const std::size_t i = index[k];
      Eigen::Vector3d X;
      double angle = 0.0;
      Eigen::Vector2d p1, pt;
      const bool good =
          triangulate(C0, R0, normalised(pair.current[i], camera), normalised(pair.target[i], camera), X, angle) &&
          projectPlanar(out.initial, X, camera, p1) && projectPlanar(target, X, camera, pt) &&
          std::max((p1 - pair.current[i]).norm(), (pt - pair.target[i]).norm()) < options.threshold_px;
      if (!good) {
        dropped = true;
        continue;
      }
      kept[k] = 1;
      if (angle < options.min_triangulation_angle_rad) continue;
      out.ids.push_back(pair.ids[i]);
      out.points.push_back(X);
      sum2 += (p1 - pair.current[i]).squaredNorm() + (pt - pair.target[i]).squaredNorm();
      terms += 2;
    }
    st.inliers = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 1));
    st.triangulated = out.size();
    st.reprojection_rms_px = terms ? std::sqrt(sum2 / static_cast<double>(terms)) : -1.0;
    st.sampson_rms_px = refinePlanarSampson(points, model, ws, kept.data(), PlanarRefineOptions{0, 0});
    if (round == 1 || !dropped) break;
    mask = kept;
    refinePlanarSampson(points, model, ws, mask.data());
  }
  if (out.size() < min_points) st.too_few_points = true;
  return st;
}

void PlanarResection::reserve(std::size_t points) {
  points_.reserve(points);
  pixels_.reserve(points);
  inlier_.reserve(points);
  norms_.reserve(points);
}

ResectionStats PlanarResection::resect(const Reconstruction &scene, const std::vector<int> &ids,
                                       const std::vector<Eigen::Vector2d> &pixels, const CameraModel &camera,
                                       const ResectionOptions &options, geometry::Pose2 &pose) {
  options.validate();
  if (ids.size() != pixels.size())
    throw std::invalid_argument("PlanarResection::resect: ids and pixels of unequal sizes");
  ResectionStats st;
  // Match the image points to the reconstructed landmarks (both in increasing
  // id).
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

  // One weighted Gauss-Newton step; mode 0: Huber weights on all points, 1:
  // inliers only. Returns false when a used point is behind the camera or the
  // system is singular. Mode 0's Huber width is max(huber_k, 2 x the median
  // reprojection error): from a distant guess (every residual large) the step
  // is nearly least squares, and it shrinks to huber_k as the pose settles (a
  // fixed small width would make the first steps those of an L1 fit: tens of
  // iterations).
  auto step = [&](int mode, double huber_k, Eigen::Vector3d &delta) {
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
      const Eigen::Vector3d &X = points_[k];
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
  // Positions are in initial distances and the heading in radians: 1e-9 of
  // either is far below the noise.
  auto converged = [](const Eigen::Vector3d &d) { return d.cwiseAbs().maxCoeff() < 1e-9; };
  // After max_iterations, a step this small is convergence too (reweighting can
  // creep).
  auto settled = [](const Eigen::Vector3d &d) { return d.cwiseAbs().maxCoeff() < 1e-6; };
  // Reprojection errors [px] of every point at p; +inf behind the camera.
  auto classify = [&](double &rms) {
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

  // Gauss-Newton from p: Huber-weighted on all points (a few steps: reweighting
  // converges only linearly, and it need not, it only has to bring the outliers
  // out of the threshold), then least squares on the inliers, re-classified,
  // three times; the last must converge.
  auto solve = [&](ResectionStats &out, bool huber) {
    Eigen::Vector3d delta;
    int iterations = 0;
    for (; huber && iterations < options.max_iterations / 3; ++iterations) {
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
  // From the guess (the last pose: the usual case); else least squares on the points the guess itself explains
  // (few points at one depth far away make x and phi nearly interchangeable, and Huber's linear pull of two gross
  // outliers then dragged a guess at the true pose away from its 16 inliers: README, Pixels in the loop); else
  // from the linear planar resection.
  const Eigen::Vector3d guess = p;
  if (!solve(st, true)) {
    p = guess;
    if (!solve(st, false) && linearGuess(camera, options.threshold_px, p)) solve(st, true);
  }
  if (st.accepted()) pose = geometry::Pose2{p(0), p(1), geometry::wrapAngle(p(2))};
  return st;
}

bool PlanarResection::linearGuess(const CameraModel &camera, double threshold_px, Eigen::Vector3d &pose) {
  // With (c, s) = (cos phi, sin phi), p = x s - z c, q = x c + z s, a point (X,
  // Y, Z) seen at the normalised (u, v) gives two equations linear in w = (c,
  // s, p, q):
  //   u Z_c - X_c = 0:  c (u Z - X) + s (-u X - Z) + p u + q = 0,
  //   v Z_c = Y:        c (v Z) - s (v X) + p v = Y. Two points determine w; a
  //   RANSAC over pairs (fixed seed: deterministic), the least-squares w on the
  //   inliers, then (phi, x, z) = (atan2(s, c), s p + c q, -c p + s q) with (p,
  //   q) / |(c, s)|.
  const std::size_t n = points_.size();
  auto rowsOf = [&](std::size_t k, Eigen::Matrix<double, 2, 4> &A, Eigen::Vector2d &y) {
    const Eigen::Vector3d &X = points_[k];
    const double u = (pixels_[k].x() - camera.u0()) / camera.alphaX();
    const double v = (pixels_[k].y() - camera.v0()) / camera.alphaY();
    A << u * X.z() - X.x(), -u * X.x() - X.z(), u, 1.0, v * X.z(), -v * X.x(), v, 0.0;
    y << 0.0, X.y();
  };
  auto poseOf = [](const Eigen::Vector4d &w, Eigen::Vector3d &out) {
    const double k = std::hypot(w(0), w(1));
    if (!(k > 0.0) || !w.allFinite()) return false;
    const double c = w(0) / k, s = w(1) / k, pp = w(2) / k, qq = w(3) / k;
    out << s * pp + c * qq, -c * pp + s * qq, std::atan2(s, c);
    return true;
  };
  auto fit = [&](const std::vector<std::size_t> &use, Eigen::Vector3d &out) {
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
  auto inliersAt = [&](const Eigen::Vector3d &q, std::vector<std::size_t> &in) {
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

void GrowthOptions::validate() const {
  if (views < 0 || views > ReconstructionGrowth::kMaxViews)
    fail("GrowthOptions", "views", "must be in [0, ReconstructionGrowth::kMaxViews]");
  if (!(min_angle_rad >= 0.0) || !std::isfinite(min_angle_rad)) fail("GrowthOptions", "min_angle_rad", "must be >= 0");
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px)) fail("GrowthOptions", "threshold_px", "must be > 0");
}

void ReconstructionGrowth::reset(const GrowthOptions &options, std::size_t capacity) {
  options.validate();
  options_ = options;
  candidates_.clear();
  candidates_.reserve(capacity);
  added_ = 0;
}

std::size_t ReconstructionGrowth::observe(const geometry::Pose2 &pose, const Correspondences &frame,
                                          const CameraModel &camera, Reconstruction &scene) {
  if (options_.views == 0) return 0;
  const Eigen::Matrix3d R = rotationWorldFromCamera(pose.phi);
  const double cos_min = std::cos(options_.min_angle_rad);
  std::size_t added = 0;
  std::size_t s = 0, c = 0;  // cursors in scene.ids and candidates_ (both increasing)
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const int id = frame.ids[i];
    if (!frame.current[i].allFinite() || !frame.target[i].allFinite()) continue;
    while (s < scene.ids.size() && scene.ids[s] < id) ++s;
    if (s < scene.ids.size() && scene.ids[s] == id) continue;  // already in the scene
    // Parallax of this observation: the angle between its ray and the target's.
    const Eigen::Vector3d d = R * normalised(frame.current[i], camera), dt = normalised(frame.target[i], camera);
    if (d.dot(dt) > cos_min * d.norm() * dt.norm()) continue;
    while (c < candidates_.size() && candidates_[c].id < id) ++c;
    if (c == candidates_.size() || candidates_[c].id != id) {
      Candidate fresh;
      fresh.id = id;
      candidates_.insert(candidates_.begin() + static_cast<std::ptrdiff_t>(c), fresh);  // within reset()'s capacity
    }
    Candidate &k = candidates_[c];
    if (k.done) continue;
    k.poses[static_cast<std::size_t>(k.n)] = Eigen::Vector3d(pose.x, pose.z, pose.phi);
    k.pixels[static_cast<std::size_t>(k.n)] = frame.current[i];
    ++k.n;
    if (k.n < options_.views) continue;
    Eigen::Vector3d X;
    int worst = 0;
    if (!triangulate(k, frame.target[i], camera, X, worst)) {
      // Drop the observation farthest from the point (e.g. one frame's random point) and collect another.
      for (int j = worst; j + 1 < k.n; ++j) {
        k.poses[static_cast<std::size_t>(j)] = k.poses[static_cast<std::size_t>(j) + 1];
        k.pixels[static_cast<std::size_t>(j)] = k.pixels[static_cast<std::size_t>(j) + 1];
      }
      --k.n;
      continue;
    }
    k.done = true;
    scene.ids.insert(scene.ids.begin() + static_cast<std::ptrdiff_t>(s), id);
    scene.points.insert(scene.points.begin() + static_cast<std::ptrdiff_t>(s), X);
    ++s;
    ++added;
  }
  added_ += added;
  return added;
}

bool ReconstructionGrowth::triangulate(const Candidate &c, const Eigen::Vector2d &target, const CameraModel &camera,
                                       Eigen::Vector3d &X, int &worst) const {
  // Weights: the target view as all n current views together.
  const double n = static_cast<double>(c.n), wt = n;
  const Eigen::Vector3d nt = normalised(target, camera);
  // Linear start: the point nearest to every ray (weighted), sum w (I - d d^T)(X - C) = 0.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  auto addRay = [&](const Eigen::Vector3d &C, const Eigen::Vector3d &dir, double w) {
    const Eigen::Vector3d d = dir.normalized();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A.noalias() += w * P;
    b.noalias() += w * P * C;
  };
  addRay(Eigen::Vector3d::Zero(), nt, wt);
  for (int j = 0; j < c.n; ++j) {
    const Eigen::Vector3d &p = c.poses[static_cast<std::size_t>(j)];
    addRay(Eigen::Vector3d(p(0), 0.0, p(1)),
           rotationWorldFromCamera(p(2)) * normalised(c.pixels[static_cast<std::size_t>(j)], camera), 1.0);
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  X = ldlt.solve(b);
  if (!X.allFinite()) return false;
  // Gauss-Newton on the normalised reprojection errors (2 per view).
  auto view = [&](int j, Eigen::Vector3d &C, Eigen::Matrix3d &Rt, Eigen::Vector3d &obs, double &w) {
    if (j < 0) {
      C.setZero();
      Rt.setIdentity();
      obs = nt;
      w = wt;
    } else {
      const Eigen::Vector3d &p = c.poses[static_cast<std::size_t>(j)];
      C = Eigen::Vector3d(p(0), 0.0, p(1));
      Rt = rotationWorldFromCamera(p(2)).transpose();
      obs = normalised(c.pixels[static_cast<std::size_t>(j)], camera);
      w = 1.0;
    }
  };
  Eigen::Vector3d C, obs;
  Eigen::Matrix3d Rt;
  double w = 1.0;
  for (int it = 0; it < 10; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (int j = -1; j < c.n; ++j) {
      view(j, C, Rt, obs, w);
      const Eigen::Vector3d Y = Rt * (X - C);
      if (!(Y.z() > 0.0)) return false;
      const double iz = 1.0 / Y.z();
      const Eigen::Vector2d r(Y.x() * iz - obs.x(), Y.y() * iz - obs.y());
      Eigen::Matrix<double, 2, 3> P;
      P << iz, 0.0, -Y.x() * iz * iz, 0.0, iz, -Y.y() * iz * iz;
      const Eigen::Matrix<double, 2, 3> J = P * Rt;
      JtJ.noalias() += w * J.transpose() * J;
      Jtr.noalias() += w * J.transpose() * r;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(Jtr);
    if (!step.allFinite()) return false;
    X -= step;
    if (step.norm() < 1e-12 * X.norm()) break;
  }
  // Every view within the threshold, in pixels; the worst current view otherwise.
  double worst_err = -1.0;
  bool ok = true;
  for (int j = -1; j < c.n; ++j) {
    view(j, C, Rt, obs, w);
    const Eigen::Vector3d Y = Rt * (X - C);
    double err = std::numeric_limits<double>::infinity();
    if (Y.z() > 0.0)
      err = std::hypot(camera.alphaX() * (Y.x() / Y.z() - obs.x()), camera.alphaY() * (Y.y() / Y.z() - obs.y()));
    if (!(err < options_.threshold_px)) ok = false;
    if (j >= 0 && err > worst_err) {
      worst_err = err;
      worst = j;
    }
  }
  return ok && X.allFinite();
}

}  // namespace vision
}  // namespace episervo
