/// \file feature_camera.cpp
/// \brief The rendering feature camera of `epipoles.source: images`, in the media module
///        (libepiservo_media.so; built by makeRenderedFeatureCamera() of run_images_open.cpp).

#include "episervo/app/feature_camera.h"

#include <omp.h>
#include <visp3/core/vpImageConvert.h>

#include <chrono>
#include <cmath>

#include "episervo/geometry/pose.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/render/osmesa_renderer.h"
#include "episervo/render/texture.h"
#include "episervo/vision/features.h"

namespace episervo {
namespace app {

namespace {

double seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

class RenderedFeatureCamera final : public sim::FeatureCamera {
 public:
  RenderedFeatureCamera(const sim::Scenario& sc, const vision::Scene& scene)
      : camera_(sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0], sc.camera.image_size_px[1]),
        renderer_(scene, camera_.parameters(), static_cast<unsigned int>(sc.camera.image_size_px[0]),
                  static_cast<unsigned int>(sc.camera.image_size_px[1]), options()),
        matcher_(sc.features) {
    // ViSP's colour conversion is an OpenMP loop, whose team of workers then spins between frames: a third of the
    // frame's CPU time (bench_pixels), taken from the renderer's threads and a sweep's other trials. One thread: the
    // same grey image. (This thread's setting: a sweep builds and runs each trial's camera on its worker.)
    omp_set_num_threads(1);
    renderer_.render(geometry::Pose2{}, rgba_);
    vpImageConvert::convert(rgba_, grey_);
    matcher_.setTarget(grey_);
    renderer_.readDepth(target_depth_);  // left empty if the renderer has no depth: no check
  }

  const std::vector<Eigen::Vector2d>& targetFeatures() const override { return matcher_.targetKeypoints(); }

  void match(const geometry::Pose2& pose, vision::Correspondences& out, sim::FeatureFrameStats& stats) override {
    const double t0 = seconds();
    renderer_.render(pose, rgba_);
    vpImageConvert::convert(rgba_, grey_);
    const double t1 = seconds();
    matcher_.detect(grey_);
    const double t2 = seconds();
    const vision::MatchStats m = matcher_.match(out);
    const double t3 = seconds();
    check(pose, out);
    const double t4 = seconds();
    stats.features = m.features;
    stats.matches = m.matches;
    stats.render_ms = 1e3 * (t1 - t0);
    stats.detect_ms = 1e3 * (t2 - t1);
    stats.match_ms = 1e3 * (t3 - t2);
    stats.check_ms = 1e3 * (t4 - t3);
  }

  double now() const override { return seconds(); }

 private:
  static render::OsmesaRendererOptions options() {
    render::OsmesaRendererOptions o;
    o.draw_landmarks = false;  // no landmark marker helps the detector
    return o;
  }

  /// Sets is_outlier of every match from the target's depth buffer, read once (evaluation only). The current
  /// view's depth is not needed: the target point is projected at the true pose.
  void check(const geometry::Pose2& pose, vision::Correspondences& out) {
    if (target_depth_.getSize() == 0) return;
    const vpHomogeneousMatrix cMw = geometry::worldPoseInCamera(pose);
    const double ax = camera_.alphaX(), ay = camera_.alphaY();
    const double u0 = camera_.u0(), v0 = camera_.v0();
    const int W = static_cast<int>(target_depth_.getWidth()), H = static_cast<int>(target_depth_.getHeight());
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Eigen::Vector2d& t = out.target[k];
      const Eigen::Vector2d& c = out.current[k];
      const int ti = static_cast<int>(std::lround(t.y())), tj = static_cast<int>(std::lround(t.x()));
      bool ok = false;
      for (int di = -1; di <= 1 && !ok; ++di) {
        for (int dj = -1; dj <= 1 && !ok; ++dj) {
          const int i = ti + di, j = tj + dj;
          if (i < 0 || j < 0 || i >= H || j >= W) continue;
          const double Z = target_depth_[i][j];
          if (!std::isfinite(Z)) continue;
          // The world frame is the target camera's (README, Conventions).
          const double X = Z * (t.x() - u0) / ax, Y = Z * (t.y() - v0) / ay;
          const double Xc = cMw[0][0] * X + cMw[0][1] * Y + cMw[0][2] * Z + cMw[0][3];
          const double Yc = cMw[1][0] * X + cMw[1][1] * Y + cMw[1][2] * Z + cMw[1][3];
          const double Zc = cMw[2][0] * X + cMw[2][1] * Y + cMw[2][2] * Z + cMw[2][3];
          if (!(Zc > 0.0)) continue;
          const double du = u0 + ax * Xc / Zc - c.x(), dv = v0 + ay * Yc / Zc - c.y();
          ok = du * du + dv * dv <= kTrueMatchPx * kTrueMatchPx;
        }
      }
      out.is_outlier[k] = ok ? 0 : 1;
    }
  }

  vision::CameraModel camera_;
  render::OsmesaRenderer renderer_;
  vision::FeatureMatcher matcher_;
  vpImage<vpRGBa> rgba_;
  vpImage<unsigned char> grey_;
  vpImage<float> target_depth_;
};

}  // namespace

/// The module's builder of the camera (feature_camera.h: makeRenderedFeatureCamera, through the loader).
sim::FeatureCamera* makeCamera(const sim::Scenario& scenario, const vision::Scene& scene) {
  try {
    return new RenderedFeatureCamera(scenario, scene);
  } catch (const render::TextureError& e) {
    throw io::textureError(scene, scenario.scene, e.path(), std::string("texture image cannot be read: ") + e.what());
  }
}

}  // namespace app
}  // namespace episervo

extern "C" __attribute__((visibility("default"))) episervo::sim::FeatureCamera* episervo_media_make_feature_camera(
    const episervo::sim::Scenario& scenario, const episervo::vision::Scene& scene) {
  return episervo::app::makeCamera(scenario, scene);
}
