#include "episervo/vision/camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace episervo {
namespace vision {

namespace {
void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("CameraModel: ") + name + " must be positive and finite, got " +
                                std::to_string(value));
}

/// cMw as plain numbers: rotation r and translation t, X_c = r X_w + t.
struct Rigid {
  double r[3][3];
  double t[3];
};

Rigid rigidOf(const vpHomogeneousMatrix& cMw) {
  Rigid m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.r[i][j] = cMw[i][j];
    m.t[i] = cMw[i][3];
  }
  return m;
}

/// geometry::worldPoseInCamera(pose) = cameraPoseInWorld(pose).inverse() without a ViSP object (its
/// matrices allocate), with ViSP's arithmetic: wRc = [c 0 -s; 0 1 0; s 0 c], cRw = wRc^T, and
/// t = -(cRw t_w) summed over the columns in order (vpHomogeneousMatrix::inverse,
/// vpRotationMatrix * vpTranslationVector). Tested bit for bit against geometry::worldPoseInCamera.
Rigid rigidOf(const geometry::Pose2& pose) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double wRc[3][3] = {{c, 0.0, -s}, {0.0, 1.0, 0.0}, {s, 0.0, c}};
  const double tw[3] = {pose.x, 0.0, pose.z};
  Rigid m;
  for (int i = 0; i < 3; ++i) {
    double p = 0.0;
    for (int j = 0; j < 3; ++j) {
      m.r[i][j] = wRc[j][i];
      p += m.r[i][j] * tw[j];
    }
    m.t[i] = -p;
  }
  return m;
}

/// ViSP's pinhole without distortion, operation for operation: vpPoint::changeFrame (the
/// homogeneous row of cMw is (0, 0, 0, 1), so w = 1 and the division by it is exact),
/// vpPoint::projection (x = X (1 / Z), y = Y (1 / Z)) and vpMeterPixelConversion::convertPoint
/// (u = x p_x + u_0, v = y p_y + v_0). False in the principal plane (Z = 0).
inline bool projectRigid(const Rigid& m, const double p[3], double px, double py, double u0, double v0,
                         Eigen::Vector2d& pixel, double& depth) {
  const double X = m.r[0][0] * p[0] + m.r[0][1] * p[1] + m.r[0][2] * p[2] + m.t[0];
  const double Y = m.r[1][0] * p[0] + m.r[1][1] * p[1] + m.r[1][2] * p[2] + m.t[1];
  const double Z = m.r[2][0] * p[0] + m.r[2][1] * p[1] + m.r[2][2] * p[2] + m.t[2];
  if (Z == 0.0) return false;
  const double d = 1.0 / Z;
  pixel = {(X * d) * px + u0, (Y * d) * py + v0};
  depth = Z;
  return true;
}

void requireIncreasing(const std::vector<int>& ids, const char* which) {
  for (std::size_t i = 1; i < ids.size(); ++i)
    if (ids[i] <= ids[i - 1])
      throw std::invalid_argument(std::string("matchCorrespondences: ids of the ") + which +
                                  " points are not strictly increasing");
}
}  // namespace

CameraModel::CameraModel(double alpha_x, double alpha_y, int width, int height) : width_(width), height_(height) {
  requirePositive(alpha_x, "alpha_x");
  requirePositive(alpha_y, "alpha_y");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("CameraModel: the image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  parameters_.initPersProjWithoutDistortion(alpha_x, alpha_y, 0.5 * width, 0.5 * height);
}

Eigen::Matrix3d CameraModel::K() const {
  Eigen::Matrix3d k;
  k << alphaX(), 0.0, u0(), 0.0, alphaY(), v0(), 0.0, 0.0, 1.0;
  return k;
}

bool CameraModel::contains(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= 0.0 && pixel.x() < width_ && pixel.y() >= 0.0 && pixel.y() < height_;
}

Eigen::Vector2d CameraModel::toCentred(const Eigen::Vector2d& pixel) const {
  return {pixel.x() - u0(), pixel.y() - v0()};
}

bool projectPoint(const Eigen::Vector3d& point_w, const vpHomogeneousMatrix& cMw, const CameraModel& camera,
                  Eigen::Vector2d& pixel, double& depth) {
  const double p[3] = {point_w.x(), point_w.y(), point_w.z()};
  return projectRigid(rigidOf(cMw), p, camera.alphaX(), camera.alphaY(), camera.u0(), camera.v0(), pixel, depth);
}

void ImagePoints::clear() {
  ids.clear();
  pixels.clear();
  depths.clear();
}

namespace {
void projectScene(const Scene& scene, const Rigid& m, const CameraModel& camera, ImagePoints& out,
                  const ProjectionOptions& options) {
  if (!(options.near_m > 0.0)) throw std::invalid_argument("projectLandmarks: near_m must be > 0");
  out.clear();
  const std::size_t n = scene.landmarks.size();
  out.ids.reserve(n);
  out.pixels.reserve(n);
  out.depths.reserve(n);
  const double px = camera.alphaX(), py = camera.alphaY(), u0 = camera.u0(), v0 = camera.v0();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector2d pixel;
    double depth = 0.0;
    if (!projectRigid(m, scene.landmarks[i].position.data(), px, py, u0, v0, pixel, depth)) continue;
    if (!(depth > options.near_m) || !camera.contains(pixel)) continue;
    out.ids.push_back(static_cast<int>(i));
    out.pixels.push_back(pixel);
    out.depths.push_back(depth);
  }
}
}  // namespace

void projectLandmarks(const Scene& scene, const vpHomogeneousMatrix& cMw, const CameraModel& camera, ImagePoints& out,
                      const ProjectionOptions& options) {
  projectScene(scene, rigidOf(cMw), camera, out, options);
}

void projectLandmarks(const Scene& scene, const geometry::Pose2& pose, const CameraModel& camera, ImagePoints& out,
                      const ProjectionOptions& options) {
  projectScene(scene, rigidOf(pose), camera, out, options);
}

void Correspondences::clear() {
  ids.clear();
  current.clear();
  target.clear();
  is_outlier.clear();
  target_depths.clear();
}

void matchCorrespondences(const ImagePoints& current, const ImagePoints& target, Correspondences& out) {
  requireIncreasing(current.ids, "current");
  requireIncreasing(target.ids, "target");
  out.clear();
  const std::size_t capacity = std::min(current.size(), target.size());
  out.ids.reserve(capacity);
  out.current.reserve(capacity);
  out.target.reserve(capacity);
  out.is_outlier.reserve(capacity);
  const bool depths = target.depths.size() == target.size();
  if (depths) out.target_depths.reserve(capacity);
  std::size_t i = 0, j = 0;
  while (i < current.size() && j < target.size()) {
    if (current.ids[i] < target.ids[j]) {
      ++i;
    } else if (target.ids[j] < current.ids[i]) {
      ++j;
    } else {
      out.ids.push_back(current.ids[i]);
      out.current.push_back(current.pixels[i]);
      out.target.push_back(target.pixels[j]);
      out.is_outlier.push_back(0);
      if (depths) out.target_depths.push_back(target.depths[j]);
      ++i;
      ++j;
    }
  }
}

void addPixelNoise(std::vector<Eigen::Vector2d>& pixels, double sigma_px, common::Random& rng) {
  if (!(sigma_px >= 0.0) || !std::isfinite(sigma_px))
    throw std::invalid_argument("addPixelNoise: sigma_px must be finite and >= 0");
  if (sigma_px == 0.0) return;
  for (auto& p : pixels) {
    p.x() += sigma_px * rng.normal();
    p.y() += sigma_px * rng.normal();
  }
}

std::size_t corruptCurrentPoints(Correspondences& matches, const ImageNoise& noise, const CameraModel& camera,
                                 common::Random& rng) {
  if (!(noise.outlier_ratio >= 0.0 && noise.outlier_ratio <= 1.0))
    throw std::invalid_argument("corruptCurrentPoints: outlier_ratio must be in [0, 1]");
  addPixelNoise(matches.current, noise.sigma_px, rng);
  const std::size_t n = matches.size();
  matches.is_outlier.resize(n, 0);
  const auto wanted = static_cast<std::size_t>(std::lround(noise.outlier_ratio * static_cast<double>(n)));
  // Selection sampling (Knuth, TAOCP 3.4.2, algorithm S): candidate i is taken with
  // probability (still wanted) / (still available): exactly `wanted`, uniformly.
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < n && chosen < wanted; ++i) {
    const double p = static_cast<double>(wanted - chosen) / static_cast<double>(n - i);
    if (rng.uniform() < p) {
      matches.is_outlier[i] = 1;
      ++chosen;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!matches.is_outlier[i]) continue;
    matches.current[i] = {rng.uniform(0.0, camera.width()), rng.uniform(0.0, camera.height())};
  }
  return chosen;
}

}  // namespace vision
}  // namespace episervo
