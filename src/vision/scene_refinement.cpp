#include "episervo/vision/scene_refinement.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace episervo {
namespace vision {

namespace {

constexpr int kMaxParams = 2 + 3 * SceneRefinement::kMaxKeyframes;
using CameraMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParams, kMaxParams>;
using CameraVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;

/// Reprojection residual of \p X in the planar camera \p pose (x, z, phi) against \p pixel, with its Jacobians with
/// respect to the pose and to the point; false when the point is not in front of the camera.
bool residual(const Eigen::Vector3d &pose, const Eigen::Vector3d &X, const Eigen::Vector2d &pixel,
              const CameraModel &camera, Eigen::Vector2d &r, Eigen::Matrix<double, 2, 3> *Jc,
              Eigen::Matrix<double, 2, 3> *Jx) {
  const double c = std::cos(pose(2)), s = std::sin(pose(2));
  const double dx = X.x() - pose(0), dz = X.z() - pose(1);
  const double xc = dx * c + dz * s, zc = -dx * s + dz * c;
  if (!(zc > 1e-9)) return false;
  const double ax = camera.alphaX(), ay = camera.alphaY(), iz = 1.0 / zc, iz2 = iz * iz;
  r = {camera.u0() + ax * xc * iz - pixel.x(), camera.v0() + ay * X.y() * iz - pixel.y()};
  if (Jc) {
    // d(xc)/d(x, z, phi) = (-c, -s, zc); d(zc)/d(x, z, phi) = (s, -c, -xc).
    const Eigen::Vector3d dxc(-c, -s, zc), dzc(s, -c, -xc);
    Jc->row(0) = ax * (dxc * zc - xc * dzc).transpose() * iz2;
    Jc->row(1) = -ay * X.y() * dzc.transpose() * iz2;
  }
  if (Jx) {
    // d(xc)/dX = (c, 0, s); d(zc)/dX = (-s, 0, c); d(yc)/dX = (0, 1, 0).
    const Eigen::Vector3d dxc(c, 0.0, s), dzc(-s, 0.0, c), dyc(0.0, 1.0, 0.0);
    Jx->row(0) = ax * (dxc * zc - xc * dzc).transpose() * iz2;
    Jx->row(1) = ay * (dyc * zc - X.y() * dzc).transpose() * iz2;
  }
  return true;
}

}  // namespace

void RefinementOptions::validate() const {
  auto fail = [](const char *field, const std::string &what) {
    throw std::invalid_argument(std::string("RefinementOptions::") + field + ": " + what);
  };
  if (keyframes < 0 || keyframes > SceneRefinement::kMaxKeyframes)
    fail("keyframes", "must be in [0, SceneRefinement::kMaxKeyframes]");
  if (!(min_spacing >= 0.0) || !std::isfinite(min_spacing)) fail("min_spacing", "must be finite and >= 0");
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px)) fail("threshold_px", "must be finite and > 0");
  if (iterations <= 0) fail("iterations", "must be > 0");
}

void SceneRefinement::reset(const RefinementOptions &options, const Correspondences &frame0, std::size_t capacity) {
  options.validate();
  options_ = options;
  capacity_ = std::max(capacity, frame0.size());
  const std::size_t views = static_cast<std::size_t>(kMaxKeyframes) * capacity_;
  slot_ids_.clear();
  slot_of_.clear();
  slot_ids_.reserve(capacity_);
  slot_of_.reserve(capacity_);
  target_px_.assign(capacity_, Eigen::Vector2d::Zero());
  initial_px_.assign(capacity_, Eigen::Vector2d::Zero());
  has_target_.assign(capacity_, 0);
  has_initial_.assign(capacity_, 0);
  keyframes_ = 0;
  keyframe_pose_.fill(Eigen::Vector3d::Zero());
  keyframe_px_.assign(views, Eigen::Vector2d::Zero());
  keyframe_has_.assign(views, 0);
  point_slot_.assign(capacity_, -1);
  Hpp_inv_.assign(capacity_, Eigen::Matrix3d::Zero());
  gp_.assign(capacity_, Eigen::Vector3d::Zero());
  trial_points_.assign(capacity_, Eigen::Vector3d::Zero());
  used_.assign(capacity_ * (kMaxKeyframes + 2), 0);
  W_.assign(capacity_ * (kMaxKeyframes + 2), Eigen::Matrix3d::Zero());
  stats_ = RefinementStats{};
  if (options_.keyframes == 0) return;
  for (std::size_t i = 0; i < frame0.size(); ++i) {
    const int q = slot(frame0.ids[i], true);
    if (q < 0) continue;
    if (frame0.current[i].allFinite()) {
      initial_px_[static_cast<std::size_t>(q)] = frame0.current[i];
      has_initial_[static_cast<std::size_t>(q)] = 1;
    }
    if (frame0.target[i].allFinite()) {
      target_px_[static_cast<std::size_t>(q)] = frame0.target[i];
      has_target_[static_cast<std::size_t>(q)] = 1;
    }
  }
}

int SceneRefinement::slot(int id, bool add) {
  const auto it = std::lower_bound(slot_ids_.begin(), slot_ids_.end(), id);
  const std::ptrdiff_t k = it - slot_ids_.begin();
  if (it != slot_ids_.end() && *it == id) return slot_of_[static_cast<std::size_t>(k)];
  if (!add || slot_ids_.size() >= capacity_) return -1;
  const int q = static_cast<int>(slot_ids_.size());
  slot_ids_.insert(it, id);  // within reset()'s capacity
  slot_of_.insert(slot_of_.begin() + k, q);
  return q;
}

bool SceneRefinement::observe(geometry::Pose2 &pose, const Correspondences &frame, const CameraModel &camera,
                              Reconstruction &scene) {
  if (options_.keyframes == 0 || keyframes_ >= options_.keyframes) return false;
  const Eigen::Vector2d centre(pose.x, pose.z);
  double nearest = (centre - Eigen::Vector2d(scene.initial.x, scene.initial.z)).norm();
  for (int k = 0; k < keyframes_; ++k)
    nearest = std::min(nearest, (centre - keyframe_pose_[static_cast<std::size_t>(k)].head<2>()).norm());
  if (nearest < options_.min_spacing * centre.norm()) return false;
  const std::size_t base = static_cast<std::size_t>(keyframes_) * capacity_;
  std::fill(keyframe_has_.begin() + static_cast<std::ptrdiff_t>(base),
            keyframe_has_.begin() + static_cast<std::ptrdiff_t>(base + capacity_), 0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.current[i].allFinite()) continue;
    const int q = slot(frame.ids[i], true);
    if (q < 0) continue;
    const std::size_t uq = static_cast<std::size_t>(q);
    keyframe_px_[base + uq] = frame.current[i];
    keyframe_has_[base + uq] = 1;
    if (!has_target_[uq] && frame.target[i].allFinite()) {
      target_px_[uq] = frame.target[i];
      has_target_[uq] = 1;
    }
  }
  keyframe_pose_[static_cast<std::size_t>(keyframes_)] = Eigen::Vector3d(pose.x, pose.z, pose.phi);
  ++keyframes_;
  refine(camera, scene);
  const Eigen::Vector3d &p = keyframe_pose_[static_cast<std::size_t>(keyframes_ - 1)];
  pose = geometry::Pose2{p(0), p(1), p(2)};
  return true;
}

void SceneRefinement::refine(const CameraModel &camera, Reconstruction &scene) {
  const int K = keyframes_, V = 2 + K;  // views: 0 the target (fixed), 1 the initial camera, 2 + k keyframe k
  const int D = 2 + 3 * K;              // parameters: C0's direction beta and heading phi0, then each keyframe's pose
  const std::size_t N = scene.ids.size();
  const double gate2 = options_.threshold_px * options_.threshold_px;
  // C0 = (cos beta, sin beta) keeps |C0| = 1, the unit of length; d(x0, z0)/d beta = (-z0, x0).
  double beta = std::atan2(scene.initial.z, scene.initial.x), phi0 = scene.initial.phi;

  // The pose of view v with C0 at (b, f0) and the keyframes at \p keyframes (keyframe_pose_ or a trial's).
  auto viewPose = [&](int v, double b, double f0, const std::array<Eigen::Vector3d, kMaxKeyframes> &keyframes) {
    if (v == 0) return Eigen::Vector3d::Zero().eval();
    if (v == 1) return Eigen::Vector3d(std::cos(b), std::sin(b), f0);
    return keyframes[static_cast<std::size_t>(v - 2)];
  };
  auto pixelOf = [&](int v, int q) -> const Eigen::Vector2d * {
    const std::size_t uq = static_cast<std::size_t>(q);
    if (v == 0) return has_target_[uq] ? &target_px_[uq] : nullptr;
    if (v == 1) return has_initial_[uq] ? &initial_px_[uq] : nullptr;
    const std::size_t at = static_cast<std::size_t>(v - 2) * capacity_ + uq;
    return keyframe_has_[at] ? &keyframe_px_[at] : nullptr;
  };
  auto at = [](std::size_t j, int v) { return j * (kMaxKeyframes + 2) + static_cast<std::size_t>(v); };
  auto usedAt = [&](std::size_t j, int v) -> std::uint8_t & { return used_[at(j, v)]; };

  // The observations used: those within the gate at the start, fixed for this refinement (the costs then compare).
  std::size_t used = 0;
  double cost = 0.0;
  std::array<int, kMaxKeyframes + 2> view_used{};
  if (N > capacity_) return;
  for (std::size_t j = 0; j < N; ++j) {
    point_slot_[j] = slot(scene.ids[j], false);
    double point_cost = 0.0;
    int views = 0;
    for (int v = 0; v < V; ++v) {
      usedAt(j, v) = 0;
      const Eigen::Vector2d *px = point_slot_[j] < 0 ? nullptr : pixelOf(v, point_slot_[j]);
      Eigen::Vector2d r;
      if (!px || !residual(viewPose(v, beta, phi0, keyframe_pose_), scene.points[j], *px, camera, r, nullptr, nullptr))
        continue;
      if (!(r.squaredNorm() < gate2)) continue;
      usedAt(j, v) = 1;
      point_cost += r.squaredNorm();
      ++views;
    }
    if (views < 2) {  // one view does not fix a point: it stays as it is
      for (int v = 0; v < V; ++v) usedAt(j, v) = 0;
      continue;
    }
    cost += point_cost;
    used += static_cast<std::size_t>(views);
    for (int v = 0; v < V; ++v) view_used[static_cast<std::size_t>(v)] += usedAt(j, v);
  }
  stats_.keyframes = K;
  stats_.observations = used;
  stats_.rms_before_px = used ? std::sqrt(cost / static_cast<double>(used)) : -1.0;
  stats_.rms_after_px = stats_.rms_before_px;
  if (used < static_cast<std::size_t>(D + 3 * N) / 2 + 1) return;  // too few to refine anything

  // Cost of trial parameters (a used observation behind its camera costs the gate, four times).
  auto trialCost = [&](double b, double f0) {
    double sum = 0.0;
    for (std::size_t j = 0; j < N; ++j)
      for (int v = 0; v < V; ++v) {
        if (!usedAt(j, v)) continue;
        Eigen::Vector2d r;
        sum += residual(viewPose(v, b, f0, trial_pose_), trial_points_[j], *pixelOf(v, point_slot_[j]), camera, r,
                        nullptr, nullptr)
                   ? r.squaredNorm()
                   : 4.0 * gate2;
      }
    return sum;
  };
  // The camera parameters' Jacobian of one observation in view v >= 1 (2 x 3; for C0 the columns beta, phi0, 0).
  auto cameraJacobian = [&](int v, const Eigen::Matrix<double, 2, 3> &Jpose, double b) {
    if (v >= 2) return Jpose;
    Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();
    J.col(0) = Jpose.col(0) * -std::sin(b) + Jpose.col(1) * std::cos(b);
    J.col(1) = Jpose.col(2);
    return J;
  };
  auto offset = [](int v) { return v == 1 ? 0 : 2 + 3 * (v - 2); };
  auto width = [](int v) { return v == 1 ? 2 : 3; };

  double lambda = 1e-3;
  CameraMatrix S(D, D);
  CameraVector bvec(D), dc(D);
  std::array<Eigen::Matrix<double, 2, 3>, kMaxKeyframes + 2> Jc, Jx;
  std::array<Eigen::Vector2d, kMaxKeyframes + 2> rv;
  for (int iteration = 0; iteration < options_.iterations; ++iteration) {
    S.setZero();
    bvec.setZero();
    for (std::size_t j = 0; j < N; ++j) {
      Eigen::Matrix3d Hpp = Eigen::Matrix3d::Zero();
      Eigen::Vector3d gp = Eigen::Vector3d::Zero();
      bool any = false;
      for (int v = 0; v < V; ++v) {
        if (!usedAt(j, v)) continue;
        Eigen::Matrix<double, 2, 3> Jpose;
        Eigen::Matrix3d &W = W_[at(j, v)];  // Jc^T Jx (rows beyond the view's width are 0), for the back-substitution
        if (!residual(viewPose(v, beta, phi0, keyframe_pose_), scene.points[j], *pixelOf(v, point_slot_[j]), camera,
                      rv[v], &Jpose, &Jx[v])) {
          W.setZero();
          Jx[v].setZero();
          rv[v].setZero();
          continue;
        }
        any = true;
        Hpp.noalias() += Jx[v].transpose() * Jx[v];
        gp.noalias() += Jx[v].transpose() * rv[v];
        if (v == 0) continue;
        Jc[v] = cameraJacobian(v, Jpose, beta);
        const int o = offset(v), w = width(v);
        S.block(o, o, w, w).noalias() += (Jc[v].transpose() * Jc[v]).topLeftCorner(w, w);
        bvec.segment(o, w).noalias() += (Jc[v].transpose() * rv[v]).head(w);
        W = Jc[v].transpose() * Jx[v];
      }
      if (!any) {  // also a point none of whose views is used
        Hpp_inv_[j].setZero();
        gp_[j].setZero();
        continue;
      }
      Hpp.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix3d Hinv = Hpp.inverse();
      Hpp_inv_[j] = Hinv;
      gp_[j] = gp;
      // Schur complement: S -= W H^-1 W^T over the pairs of camera views of this point, b -= W H^-1 g.
      for (int v = 1; v < V; ++v) {
        if (!usedAt(j, v)) continue;
        const Eigen::Matrix3d WH = W_[at(j, v)] * Hinv;
        const int ov = offset(v), wv = width(v);
        bvec.segment(ov, wv).noalias() -= (WH * gp).head(wv);
        for (int u = 1; u < V; ++u) {
          if (!usedAt(j, u)) continue;
          S.block(ov, offset(u), wv, width(u)).noalias() -=
              (WH * W_[at(j, u)].transpose()).topLeftCorner(wv, width(u));
        }
      }
    }
    // Levenberg-Marquardt on the cameras' diagonal (the points' was damped above).
    for (int k = 0; k < D; ++k) S(k, k) += lambda * std::max(S(k, k), 1e-9);
    // A camera with fewer than 3 observations left (3 unknowns) is held where it is.
    for (int v = 1; v < V; ++v) {
      if (view_used[static_cast<std::size_t>(v)] >= 3) continue;
      const int o = offset(v), w = width(v);
      S.middleRows(o, w).setZero();
      S.middleCols(o, w).setZero();
      S.block(o, o, w, w).setIdentity();
      bvec.segment(o, w).setZero();
    }
    const Eigen::LDLT<CameraMatrix> ldlt(S);
    dc = ldlt.solve(-bvec);
    if (ldlt.info() != Eigen::Success || !dc.allFinite()) break;
    // The points' steps by back-substitution: dp = -H^-1 (g + sum_v W_v^T dc_v).
    for (std::size_t j = 0; j < N; ++j) {
      Eigen::Vector3d g = gp_[j];
      for (int v = 1; v < V; ++v)
        if (usedAt(j, v)) g.noalias() += W_[at(j, v)].topRows(width(v)).transpose() * dc.segment(offset(v), width(v));
      trial_points_[j] = scene.points[j] - Hpp_inv_[j] * g;  // unchanged for a point without used views
    }
    for (int k = 0; k < K; ++k)
      trial_pose_[static_cast<std::size_t>(k)] = keyframe_pose_[static_cast<std::size_t>(k)] + dc.segment<3>(2 + 3 * k);
    const double b = beta + dc(0), f0 = phi0 + dc(1);
    // A point whose normal equations were singular would be non-finite (its residuals then count as the gate's
    // penalty, finite): such a step is refused outright.
    bool finite_step = true;
    for (std::size_t j = 0; j < N && finite_step; ++j) finite_step = trial_points_[j].allFinite();
    const double trial = finite_step ? trialCost(b, f0) : std::numeric_limits<double>::infinity();
    if (std::isfinite(trial) && trial < cost) {
      cost = trial;
      beta = b;
      phi0 = f0;
      for (std::size_t j = 0; j < N; ++j) scene.points[j] = trial_points_[j];
      for (int k = 0; k < K; ++k)
        keyframe_pose_[static_cast<std::size_t>(k)] = trial_pose_[static_cast<std::size_t>(k)];
      lambda = std::max(lambda / 4.0, 1e-9);
    } else {
      lambda *= 8.0;
    }
  }
  scene.initial = geometry::Pose2{std::cos(beta), std::sin(beta), geometry::wrapAngle(phi0)};
  stats_.rms_after_px = std::sqrt(cost / static_cast<double>(used));
  ++stats_.refinements;
}

}  // namespace vision
}  // namespace episervo
