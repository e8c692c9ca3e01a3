// The planar-motion fundamental matrix (planar_fundamental.h): Eigen only, no allocation once the
// workspace holds the points.
#include "episervo/vision/planar_fundamental.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace episervo {
namespace vision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The row rho = (u_t v_c, v_t u_c, v_t, v_c) of x_t^T F x_c = rho . f, for points scaled by s.
Eigen::Vector4d row(const Eigen::Vector2d& c, const Eigen::Vector2d& t, double s) {
  const double uc = s * c.x(), vc = s * c.y(), ut = s * t.x(), vt = s * t.y();
  return {ut * vc, vt * uc, vt, vc};
}

/// f of the points scaled by s -> f of the points in pixels: a = s^2 a', b = s^2 b', c = s c', d = s d'.
PlanarFundamental fromNormalised(const Eigen::Vector4d& fn, double s) {
  PlanarFundamental m;
  m.f << s * s * fn(0), s * s * fn(1), s * fn(2), s * fn(3);
  m.f.normalize();
  return m;
}

Eigen::Vector4d toNormalised(const PlanarFundamental& m, double s) {
  const Eigen::Vector4d fn(m.f(0) / (s * s), m.f(1) / (s * s), m.f(2) / s, m.f(3) / s);
  return fn.normalized();
}

/// Residual r = rho . f and its gradient with respect to the point coordinates,
/// q = (dr/du_c, dr/dv_c, dr/du_t, dr/dv_t) = (b v_t, a u_t + d, a v_c, b u_c + c), for points scaled by s.
struct Residual {
  double r = 0.0;
  Eigen::Vector4d q = Eigen::Vector4d::Zero();
};
Residual residual(const Eigen::Vector4d& f, const Eigen::Vector2d& c, const Eigen::Vector2d& t, double s) {
  const double uc = s * c.x(), vc = s * c.y(), ut = s * t.x(), vt = s * t.y();
  const double a = f(0), b = f(1), cc = f(2), d = f(3);
  Residual out;
  out.r = a * ut * vc + b * vt * uc + cc * vt + d * vc;
  out.q << b * vt, a * ut + d, a * vc, b * uc + cc;
  return out;
}

/// Sum of w v v^T over the points, in scalars (the 10 entries of a symmetric 4x4; Eigen temporaries in the
/// per-point loop cost twice the instructions).
struct SymmetricSum4 {
  double m00 = 0, m10 = 0, m20 = 0, m30 = 0, m11 = 0, m21 = 0, m31 = 0, m22 = 0, m32 = 0, m33 = 0;
  void add(double v0, double v1, double v2, double v3, double w) {
    const double w0 = w * v0, w1 = w * v1, w2 = w * v2, w3 = w * v3;
    m00 += w0 * v0, m10 += w1 * v0, m20 += w2 * v0, m30 += w3 * v0;
    m11 += w1 * v1, m21 += w2 * v1, m31 += w3 * v1;
    m22 += w2 * v2, m32 += w3 * v2;
    m33 += w3 * v3;
  }
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d M;
    M << m00, m10, m20, m30, m10, m11, m21, m31, m20, m21, m22, m32, m30, m31, m32, m33;
    return M;
  }
};

/// splitmix64: the sampler's generator (local state, seeded per call).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n) (modulo: the bias is below n / 2^64).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

/// MSAC cost sum_i min(d_i^2, t^2), the inlier count and (if mask) the inlier mask d_i^2 < t^2.
double scoreModel(const PlanarPoints& p, const PlanarFundamental& m, double threshold_px, std::uint8_t* mask,
                  std::size_t& inliers) {
  const double t2 = threshold_px * threshold_px;
  double cost = 0.0;
  inliers = 0;
  for (std::size_t i = 0; i < p.size; ++i) {
    const double d2 = planarSampsonSquared(m, p.current[i], p.target[i]);
    const bool in = d2 < t2;
    if (mask) mask[i] = in ? 1 : 0;
    inliers += in;
    cost += in ? d2 : t2;
  }
  return cost;
}

/// Sampson weights 1 / |grad r|^2 (in pixels) on the points with mask[i] != 0 (nullptr: all) whose Sampson
/// distance is below threshold_px (infinity: no threshold); 0 elsewhere.
void sampsonWeights(const PlanarPoints& p, const PlanarFundamental& m, double threshold_px, const std::uint8_t* mask,
                    double* w) {
  const double t2 = threshold_px * threshold_px;
  for (std::size_t i = 0; i < p.size; ++i) {
    const Residual e = residual(m.f, p.current[i], p.target[i], 1.0);
    const double g2 = e.q.squaredNorm();
    w[i] = ((!mask || mask[i]) && g2 > 0.0 && e.r * e.r < t2 * g2) ? 1.0 / g2 : 0.0;
  }
}

/// fitPlanarLinear with the normalising scale given.
bool fitLinearScaled(const PlanarPoints& points, double s, const double* weights, PlanarFundamental& out) {
  if (!(s > 0.0)) return false;
  SymmetricSum4 sum;
  std::size_t used = 0;
  for (std::size_t i = 0; i < points.size; ++i) {
    const double w = weights ? weights[i] : 1.0;
    if (!(w > 0.0)) continue;
    const double uc = s * points.current[i].x(), vc = s * points.current[i].y();
    const double ut = s * points.target[i].x(), vt = s * points.target[i].y();
    sum.add(ut * vc, vt * uc, vt, vc, w);
    ++used;
  }
  if (used < 3) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(sum.matrix());
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector4d& lambda = eig.eigenvalues();   // increasing
  if (!(lambda(1) > 1e-12 * lambda(3))) return false;  // a null space of dimension >= 2
  out = fromNormalised(eig.eigenvectors().col(0), s);
  return out.f.allFinite();
}

/// RMS Sampson distance [px] over the points with mask[i] != 0 (nullptr: all); -1 if there are none.
double rmsSampson(const PlanarPoints& p, const PlanarFundamental& m, const std::uint8_t* mask) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size; ++i) {
    if (mask && !mask[i]) continue;
    sum += planarSampsonSquared(m, p.current[i], p.target[i]);
    ++count;
  }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : -1.0;
}

/// planarCheirality with R = R_y(theta) computed once.
int cheiralitySide(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, const PlanarIntrinsics& K,
                   const Eigen::Vector2d& current, const Eigen::Vector2d& target) {
  // lambda_t x_t = lambda_c R x_c + t (normalised rays x = K^-1 (u, v, 1)): with m = R x_c,
  // lambda_c (x_t x m) = -(x_t x t), lambda_t (m x x_t) = m x t.
  const Eigen::Vector3d xc(current.x() / K.alpha_x, current.y() / K.alpha_y, 1.0);
  const Eigen::Vector3d xt(target.x() / K.alpha_x, target.y() / K.alpha_y, 1.0);
  const Eigen::Vector3d m = R * xc;
  const Eigen::Vector3d n = xt.cross(m);
  if (!(n.squaredNorm() > 0.0)) return 0;
  const double lc = -xt.cross(t).dot(n);  // sign of lambda_c
  const double lt = -m.cross(t).dot(n);   // sign of lambda_t (m x x_t = -n)
  if (lc > 0.0 && lt > 0.0) return 1;
  if (lc < 0.0 && lt < 0.0) return -1;
  return 0;
}

/// LO+: least squares on the inliers at thresholds shrinking from max_scale t to t, each pass weighted by
/// the Sampson gradients of the previous model. Returns false if a pass fails (the input is kept).
bool localOptimise(const PlanarPoints& p, double s, const PlanarRansacOptions& o, double* weights,
                   PlanarFundamental& m) {
  PlanarFundamental current = m;
  const int passes = o.lo_iterations;
  for (int k = 0; k < passes; ++k) {
    const double scale = passes > 1 ? o.lo_max_scale - (o.lo_max_scale - 1.0) * k / (passes - 1) : 1.0;
    sampsonWeights(p, current, scale * o.threshold_px, nullptr, weights);
    if (!fitLinearScaled(p, s, weights, current)) return false;
  }
  m = current;
  return true;
}

}  // namespace

Eigen::Matrix3d PlanarFundamental::centred() const {
  Eigen::Matrix3d F;
  F << 0.0, f(0), 0.0, f(1), 0.0, f(2), 0.0, f(3), 0.0;
  return F;
}

Eigen::Matrix3d PlanarFundamental::absolute(const Eigen::Vector2d& principal_point) const {
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();  // centred = C absolute
  C(0, 2) = -principal_point.x();
  C(1, 2) = -principal_point.y();
  return C.transpose() * centred() * C;
}

double PlanarFundamental::ecx() const { return f(1) != 0.0 ? -f(2) / f(1) : std::copysign(kInf, -f(2)); }

double PlanarFundamental::etx() const { return f(0) != 0.0 ? -f(3) / f(0) : std::copysign(kInf, -f(3)); }

double planarSampsonSquared(const PlanarFundamental& model, const Eigen::Vector2d& current,
                            const Eigen::Vector2d& target) {
  const Residual e = residual(model.f, current, target, 1.0);
  const double g2 = e.q.squaredNorm();
  return g2 > 0.0 ? e.r * e.r / g2 : 0.0;
}

double planarNormalisingScale(const PlanarPoints& points) {
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size; ++i) sum += points.current[i].squaredNorm() + points.target[i].squaredNorm();
  const double mean = points.size > 0 ? sum / (2.0 * static_cast<double>(points.size)) : 0.0;
  return mean > 0.0 && std::isfinite(mean) ? std::sqrt(2.0 / mean) : 0.0;
}

bool fitPlanarLinear(const PlanarPoints& points, PlanarFundamental& out, const double* weights) {
  return fitLinearScaled(points, planarNormalisingScale(points), weights, out);
}

bool solvePlanarMinimal(const Eigen::Vector2d current[3], const Eigen::Vector2d target[3], double scale,
                        PlanarFundamental& out) {
  if (!(scale > 0.0)) return false;
  Eigen::Matrix<double, 3, 4> A;
  for (int i = 0; i < 3; ++i) A.row(i) = row(current[i], target[i], scale).transpose();
  // The null vector of a 3x4 matrix: f_j = (-1)^j det(A without column j).
  Eigen::Vector4d fn;
  for (int j = 0; j < 4; ++j) {
    Eigen::Matrix3d minor;
    for (int k = 0, col = 0; k < 4; ++k) {
      if (k == j) continue;
      minor.col(col++) = A.col(k);
    }
    fn(j) = ((j % 2) ? -1.0 : 1.0) * minor.determinant();
  }
  const double rows = A.row(0).norm() * A.row(1).norm() * A.row(2).norm();
  if (!(fn.norm() > 1e-10 * rows)) return false;  // rank < 3: no unique solution
  out = fromNormalised(fn, scale);
  return out.f.allFinite();
}

double refinePlanarSampson(const PlanarPoints& points, PlanarFundamental& model, PlanarWorkspace& workspace,
                           const std::uint8_t* mask, const PlanarRefineOptions& options) {
  const double s = planarNormalisingScale(points);
  if (!(s > 0.0)) return -1.0;
  // 1. Sampson-weighted least squares (the weights of the previous model): brings a linear fit into the
  //    basin of the Sampson minimum (biased, but where Gauss-Newton converges).
  workspace.weights.resize(points.size);
  for (int pass = 0; pass < options.reweighted_passes; ++pass) {
    sampsonWeights(points, model, kInf, mask, workspace.weights.data());
    PlanarFundamental reweighted;
    if (!fitLinearScaled(points, s, workspace.weights.data(), reweighted)) break;
    model = reweighted;
  }
  // 2. Gauss-Newton on the Sampson distances.
  const int max_iterations = options.gauss_newton_iterations;
  // Cost and normal equations in normalised coordinates (Sampson distances there are s times the pixel ones).
  auto evaluate = [&](const Eigen::Vector4d& f, Eigen::Matrix4d* H, Eigen::Vector4d* grad, std::size_t& used) {
    const double a = f(0), b = f(1), c = f(2), d = f(3);
    SymmetricSum4 normal;
    double cost = 0.0, g0 = 0.0, g1 = 0.0, g2 = 0.0, g3 = 0.0;
    used = 0;
    for (std::size_t i = 0; i < points.size; ++i) {
      if (mask && !mask[i]) continue;
      const double uc = s * points.current[i].x(), vc = s * points.current[i].y();
      const double ut = s * points.target[i].x(), vt = s * points.target[i].y();
      const double rho0 = ut * vc, rho1 = vt * uc;  // rho = (rho0, rho1, vt, vc)
      const double r = a * rho0 + b * rho1 + c * vt + d * vc;
      const double q0 = b * vt, q1 = a * ut + d, q2 = a * vc, q3 = b * uc + c;
      const double gg = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3;
      if (!(gg > 0.0)) continue;
      ++used;
      // Residual r / g; its derivative J = (rho - k h) / g with k = r / g^2 and h = (dg^2/df) / 2
      // = (q1 u_t + q2 v_c, q0 v_t + q3 u_c, q3, q1): J J^T = v v^T / g^2, (r / g) J = k v, v = rho - k h.
      const double inverse = 1.0 / gg, k = r * inverse;
      const double v0 = rho0 - k * (q1 * ut + q2 * vc), v1 = rho1 - k * (q0 * vt + q3 * uc);
      const double v2 = vt - k * q3, v3 = vc - k * q1;
      cost += r * k;
      normal.add(v0, v1, v2, v3, inverse);
      g0 += k * v0, g1 += k * v1, g2 += k * v2, g3 += k * v3;
    }
    *H = normal.matrix();
    *grad << g0, g1, g2, g3;
    return cost;
  };
  Eigen::Vector4d f = toNormalised(model, s);
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();  // (initialised for GCC's -Wmaybe-uninitialized)
  Eigen::Vector4d grad;
  std::size_t used = 0;
  double cost = evaluate(f, &H, &grad, used);
  if (used < 3) return -1.0;
  // Levenberg-Marquardt: a step is kept only if it lowers the cost. Stop when the step is below 1e-9 (f is a
  // unit vector), or when the cost fell by less than 1e-3 / n of itself: the cost is ~n sigma^2 and rises by
  // ~sigma^2 per standard deviation of the estimate, so the minimum is then within ~0.03 of one (Gauss-Newton
  // converges linearly here, by a factor 10-100 per step, as the residuals are not zero).
  double lambda = 1e-6;
  for (int it = 0, rejected = 0; it < max_iterations && rejected < 8 && cost > 0.0; ++it) {
    // The cost is homogeneous of degree 0 in f (J f = 0): f f^T fixes the gauge, the step is tangent.
    const double diag = H.diagonal().maxCoeff();
    Eigen::Matrix4d A = H + diag * f * f.transpose();
    A.diagonal().array() += lambda * diag;
    const Eigen::Vector4d step = A.ldlt().solve(-grad);
    if (!(step.norm() > 1e-9)) break;
    const Eigen::Vector4d f_new = (f + step).normalized();
    Eigen::Matrix4d H_new = Eigen::Matrix4d::Zero();
    Eigen::Vector4d grad_new;
    std::size_t used_new = 0;
    const double cost_new = f_new.allFinite() ? evaluate(f_new, &H_new, &grad_new, used_new) : kInf;
    if (!(cost_new < cost)) {
      lambda *= 10.0;
      ++rejected;
      continue;
    }
    const double decrease = (cost - cost_new) / cost;
    f = f_new;
    cost = cost_new;
    H = H_new;
    grad = grad_new;
    used = used_new;
    lambda = std::max(lambda * 0.1, 1e-12);
    rejected = 0;
    if (decrease * static_cast<double>(used) < 1e-3) break;
  }
  model.f = fromNormalised(f, s).f;
  return std::sqrt(cost / static_cast<double>(used)) / s;  // Sampson distances are s times those in pixels
}

Eigen::Matrix3d PlanarMotion::R() const {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d R;
  R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return R;
}

int planarCheirality(const PlanarMotion& motion, const PlanarIntrinsics& K, const Eigen::Vector2d& current,
                     const Eigen::Vector2d& target) {
  return cheiralitySide(motion.R(), motion.t, K, current, target);
}

std::size_t planarRelativePose(const PlanarFundamental& model, const PlanarIntrinsics& K, const PlanarPoints& points,
                               const std::uint8_t* mask, PlanarMotion& out, std::uint8_t* in_front) {
  // E = K^T F K: E_01 = a ax ay, E_10 = b ax ay, E_12 = c ay, E_21 = d ay.
  const double ax = K.alpha_x, ay = K.alpha_y;
  const double e01 = model.f(0) * ax * ay, e10 = model.f(1) * ax * ay, e12 = model.f(2) * ay, e21 = model.f(3) * ay;
  const Eigen::Vector2d t_xz(e21, -e01);  // (t_x, t_z), for this scale of E
  const double t2 = t_xz.squaredNorm();
  if (!(t2 > 0.0) || !(ax > 0.0) || !(ay > 0.0)) return 0;
  // [E_10; E_12] = [[t_z, t_x], [-t_x, t_z]] [c; s]  ->  [c; s] = [[t_z, -t_x], [t_x, t_z]] [E_10; E_12] / |t|^2.
  const double c = (t_xz.y() * e10 - t_xz.x() * e12) / t2, s = (t_xz.x() * e10 + t_xz.y() * e12) / t2;
  PlanarMotion candidate[2];
  for (int k = 0; k < 2; ++k) {
    candidate[k].theta = std::atan2(s, c);
    const double sign = k == 0 ? 1.0 : -1.0;
    candidate[k].t = sign * Eigen::Vector3d(t_xz.x(), 0.0, t_xz.y()) / std::sqrt(t2);
  }
  // A point in front of both cameras for one sign is behind both for the other: one pass counts both.
  // in_front holds the side for +t (0 behind, 1 mixed, 2 in front) until the sign is chosen.
  const Eigen::Matrix3d R = candidate[0].R();
  std::size_t front[2] = {0, 0};
  for (std::size_t i = 0; i < points.size; ++i) {
    const int side = cheiralitySide(R, candidate[0].t, K, points.current[i], points.target[i]);
    if (in_front) in_front[i] = static_cast<std::uint8_t>(side + 1);
    if (mask && !mask[i]) continue;
    front[0] += side > 0;
    front[1] += side < 0;
  }
  const int best = front[1] > front[0] ? 1 : 0;
  out = candidate[best];
  if (in_front) {
    const std::uint8_t want = best == 0 ? 2 : 0;
    for (std::size_t i = 0; i < points.size; ++i) in_front[i] = in_front[i] == want ? 1 : 0;
  }
  return front[best];
}

PlanarRansacStats ransacPlanar(const PlanarPoints& points, const PlanarRansacOptions& options,
                               PlanarWorkspace& workspace, PlanarFundamental& out) {
  PlanarRansacStats stats;
  const std::size_t n = points.size;
  workspace.inliers.assign(n, 0);
  workspace.candidate.resize(n);
  workspace.weights.resize(n);
  const double s = planarNormalisingScale(points);
  if (n < 3 || !(s > 0.0)) return stats;

  SplitMix64 rng{options.seed};
  double best_cost = kInf;
  std::size_t best_inliers = 0;
  long needed = options.max_iterations;
  const double log_fail = std::log(1.0 - options.confidence);
  for (long it = 0; it < options.max_iterations && (it < needed || it < options.min_iterations); ++it) {
    ++stats.iterations;
    std::size_t idx[3] = {rng.below(n), 0, 0};
    while ((idx[1] = rng.below(n)) == idx[0]) {
    }
    while ((idx[2] = rng.below(n)) == idx[0] || idx[2] == idx[1]) {
    }
    const Eigen::Vector2d c[3] = {points.current[idx[0]], points.current[idx[1]], points.current[idx[2]]};
    const Eigen::Vector2d t[3] = {points.target[idx[0]], points.target[idx[1]], points.target[idx[2]]};
    PlanarFundamental model;
    if (!solvePlanarMinimal(c, t, s, model)) continue;
    std::size_t count = 0;
    double cost = scoreModel(points, model, options.threshold_px, nullptr, count);
    if (!(cost < best_cost)) continue;
    // A new best sample: local optimisation, kept if it scores better still.
    PlanarFundamental optimised = model;
    if (options.lo_iterations > 0 && count >= 3 &&
        localOptimise(points, s, options, workspace.weights.data(), optimised)) {
      ++stats.local_optimisations;
      std::size_t count_lo = 0;
      const double cost_lo = scoreModel(points, optimised, options.threshold_px, nullptr, count_lo);
      if (cost_lo < cost) {
        model = optimised;
        cost = cost_lo;
        count = count_lo;
      }
    }
    best_cost = cost;
    best_inliers = count;
    out = model;
    const double w = static_cast<double>(count) / static_cast<double>(n);
    const double p_good = w * w * w;
    if (p_good >= 1.0) {
      needed = 0;
    } else if (p_good > 0.0) {
      needed = static_cast<long>(std::min<double>(options.max_iterations, std::ceil(log_fail / std::log1p(-p_good))));
    }
  }
  if (best_inliers < 3) {
    std::fill(workspace.inliers.begin(), workspace.inliers.end(), 0);
    return stats;
  }
  // Final: Sampson refinement on the inliers (in front of both cameras), classified again.
  const bool cheirality = options.cheirality.alpha_x > 0.0 && options.cheirality.alpha_y > 0.0;
  workspace.front.resize(n);
  auto classify = [&](const PlanarFundamental& model, std::uint8_t* mask) {
    std::size_t inliers = 0;
    scoreModel(points, model, options.threshold_px, mask, inliers);
    PlanarMotion motion;
    if (!cheirality || planarRelativePose(model, options.cheirality, points, mask, motion, workspace.front.data()) == 0)
      return inliers;
    inliers = 0;
    for (std::size_t i = 0; i < n; ++i) inliers += (mask[i] = mask[i] && workspace.front[i]);
    return inliers;
  };
  std::size_t count = classify(out, workspace.inliers.data());
  for (int pass = 0; pass < 2 && options.refine; ++pass) {
    PlanarFundamental refined = out;
    if (refinePlanarSampson(points, refined, workspace, workspace.inliers.data(), options.refinement) < 0.0) break;
    const std::size_t count_refined = classify(refined, workspace.candidate.data());
    if (count_refined < 3) break;
    out = refined;
    const bool same = workspace.inliers == workspace.candidate;
    workspace.inliers.swap(workspace.candidate);
    count = count_refined;
    if (same) break;  // the next refinement would start from the same set
  }
  stats.inliers = count;
  stats.inlier_rms_px = rmsSampson(points, out, workspace.inliers.data());
  stats.success = count >= 3;
  return stats;
}

}  // namespace vision
}  // namespace episervo
