#include "episervo/app/run_images.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpFont.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpRect.h>
#include <visp3/io/vpImageIo.h>

#include "episervo/app/video_file.h"
#include "episervo/common/units.h"
#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/pose.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/render/composite.h"
#include "episervo/render/osmesa_renderer.h"
#include "episervo/render/texture.h"

namespace episervo {
namespace app {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// RenderedRunImages: the media module's RunImageWriter

namespace {

std::string lawLabel(control::Law law) {
  switch (law) {
    case control::Law::Decoupling: return "decoupling (14)";
    case control::Law::Bounded: return "bounded (15)";
    case control::Law::Terminal: return "terminal (v = 0)";
    case control::Law::Hold: return "hold (no measurement)";
    case control::Law::Stop: return "stop (degenerate)";
    case control::Law::Depth: return "depth (step 2)";
    case control::Law::Pbvs: return "pbvs (polar law)";
    case control::Law::Ibvs: return "ibvs (image points)";
    case control::Law::TwoStepEpipoles: return "two-step 1 (epipoles)";
    case control::Law::TwoStepPoints: return "two-step 2 (points)";
  }
  return control::toString(law);
}

/// "123.4" or "inf" / "-inf" / "n/a".
std::string number(double x, int precision) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return x > 0 ? "+inf" : "-inf";
  const double scale = std::pow(10.0, precision);
  double rounded = std::round(x * scale) / scale;
  if (rounded == 0.0) rounded = 0.0;  // no "-0.00"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", precision, rounded);
  return buf;
}

/// A line of text with a white box, top-left corner at (u, v); nothing if it does not fit in
/// columns [u, u_max).
void textLine(vpImage<vpRGBa>& I, const vpFont& font, const std::string& s, double u, double v, double u_max,
              const vpColor& color = vpColor(0, 0, 0)) {
  const vpImagePoint m = font.getMeasure(s);  // (i = height, j = width)
  if (u + m.get_j() + 2.0 > u_max || v + m.get_i() + 2.0 > I.getHeight()) return;
  font.drawText(I, s, vpImagePoint(v, u), color, vpColor(255, 255, 255));
}

/// A filled triangle centred at (u, v), pointing up, of side about \p size px.
void triangleGlyph(vpImage<vpRGBa>& I, double u, double v, double size, const vpColor& fill) {
  const vpRGBa c(fill.R, fill.G, fill.B, vpRGBa::alpha_default);
  const int rows = static_cast<int>(size);
  for (int r = 0; r < rows; ++r) {
    const int i = static_cast<int>(v - 0.5 * size) + r;
    const double half = 0.5 * size * (r + 1) / rows;
    for (int j = static_cast<int>(std::lround(u - half)); j <= static_cast<int>(std::lround(u + half)); ++j) {
      if (i >= 0 && j >= 0 && i < static_cast<int>(I.getHeight()) && j < static_cast<int>(I.getWidth())) I[i][j] = c;
    }
  }
}

/// Pixels of \p I in the rectangle that are drawing, not the map's white background or grey grid.
long busyPixels(const vpImage<vpRGBa>& I, int u0, int v0, int w, int h) {
  long n = 0;
  for (int i = std::max(0, v0); i < std::min<int>(I.getHeight(), v0 + h); ++i) {
    for (int j = std::max(0, u0); j < std::min<int>(I.getWidth(), u0 + w); ++j) {
      const vpRGBa& c = I[i][j];
      n += (c.R == c.G && c.G == c.B && c.R >= 160) ? 0 : 1;
    }
  }
  return n;
}

/// PNG or JPEG (quality 90), by the extension of \p path.
void writeImage(const vpImage<vpRGBa>& image, const std::string& path) {
  try {
    vpImageIo::write(image, path);
  } catch (const vpException& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.getStringMessage());
  }
}

}  // namespace

/// The colours and sizes of the composer's style that the legends repeat.
struct AnnotationStyleView {
  explicit AnnotationStyleView(const render::CompositeStyle& s)
      : font_px(static_cast<int>(std::max(8u, s.annotation.font_height_px))),
        small_px(static_cast<int>(std::max(8u, s.map.font_height_px))),
        target(s.annotation.target_color),
        current(s.annotation.current_color),
        match(s.annotation.correspondence_color),
        epipole(s.annotation.epipole_color),
        map_target(s.map.target_color),
        map_robot(s.map.robot_color),
        map_path(s.map.path_color) {}
  int font_px, small_px;
  vpColor target, current, match, epipole, map_target, map_robot, map_path;
};

/// The writer: an OsmesaRenderer, a FrameComposer, the image files and the video.
class RenderedRunImages final : public RunImageWriter {
 public:
  RenderedRunImages(const sim::Scenario& scenario, const vision::Scene& scene, const std::string& run_dir,
                    const std::string& scene_file, std::ostream& warnings);
  ~RenderedRunImages() override;
  void record(const sim::StepRecord& record, const vision::Correspondences* used) override;
  void finish() override;
  long frames() const override;
  bool videoWritten() const override;
  std::string videoFourcc() const override;
  double videoFrameRate() const override;
  const std::vector<double>& frameTimes() const override;
  unsigned int compositeWidth() const override;
  unsigned int compositeHeight() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct RenderedRunImages::Impl {
  Impl(const sim::Scenario& s, const vision::Scene& sc, const std::string& dir, std::ostream& w)
      : scenario(s),
        scene(sc),
        camera(s.camera.alphaX(), s.camera.alphaY(), s.camera.image_size_px[0], s.camera.image_size_px[1]),
        schedule(s),
        run_dir(dir),
        images_dir((fs::path(dir) / "images").string()),
        ext(imageExtension(s.output.image_format)),
        warnings(w) {}

  sim::Scenario scenario;
  vision::Scene scene;
  vision::CameraModel camera;
  ImageSchedule schedule;
  std::string run_dir;
  std::string images_dir;
  const char* ext;  ///< "png" or "jpg" (output.image_format)
  std::ostream& warnings;

  std::unique_ptr<render::OsmesaRenderer> renderer;
  render::FrameComposer composer;
  std::unique_ptr<vpFont> font;        ///< text lines of the view (as the composer's)
  std::unique_ptr<vpFont> small_font;  ///< legends (as the map's labels)
  int map_corner = 1;                  ///< corner of the map legend: 0 TL, 1 TR, 2 BR, 3 BL
  render::MapBounds bounds;

  vpImage<vpRGBa> view;   ///< the current camera view
  vpImage<vpRGBa> frame;  ///< the composite, with the text lines and legends
  std::vector<geometry::Pose2> path;
  render::ViewAnnotation annotation;
  vision::ImagePoints target_points;   ///< analytic source: landmarks at the target pose
  vision::ImagePoints current_points;
  vision::Correspondences matches;

  std::unique_ptr<VideoFile> video;   ///< opened at the first frame (its size); closed by finish()
  std::vector<double> frame_times_s;  ///< the simulated time of each output frame
  long frames = 0;
  bool finished = false;

  void drawTexts(const sim::StepRecord& r, bool estimated);
  void drawViewLegend();  ///< the glyphs of the view, bottom left
  void drawMapLegend();   ///< the map's legend, in its least busy corner (kept while it stays free)
  void writeFrame(const sim::StepRecord& r, const vision::Correspondences* used);
  /// After the first frame: the disk use of all of them, from its size (one line on `warnings`).
  void printDiskEstimate(const fs::path& cam, const fs::path& composite_file);
};

void RenderedRunImages::Impl::printDiskEstimate(const fs::path& cam, const fs::path& composite_file) {
  std::error_code ec;
  const double per_frame =
      static_cast<double>(fs::file_size(cam, ec)) + static_cast<double>(fs::file_size(composite_file, ec));
  if (ec) return;
  // Frames to come: one per 1/frameRateHz() of simulated time, t = 0 included.
  const double count = std::floor(scenario.sim.duration_s * schedule.frameRateHz() + 1e-9) + 1.0;
  const double mb = per_frame * count / 1e6;
  char text[256];
  std::snprintf(text, sizeof text,
                "episervo: images: about %.0f frames of %.0f kB (measured on the first), about %.0f MB in images/%s\n",
                count, per_frame / 1e3, mb,
                scenario.output.image_format == sim::OutputConfig::ImageFormat::Png && mb > 100.0
                    ? " (output.image_format: jpg is about 35 % smaller)"
                    : "");
  warnings << text;
}

void RenderedRunImages::Impl::drawTexts(const sim::StepRecord& r, bool estimated) {
  const AnnotationStyleView st{composer.style()};
  const double W = view.getWidth();
  const double line_h = st.font_px + 6.0;

  // Under the composer's "<law>  t = <time> s": the epipoles and their references, the command, the pose.
  std::vector<std::string> lines;
  lines.push_back("e_cx " + number(r.measured.ecx, 1) + " px (ref " + number(r.reference.ecx, 1) + ")  e_tx " +
                  number(r.measured.etx, 1) + " px (ref " + number(r.reference.etx, 1) + ")");
  lines.push_back("v " + number(r.applied.v, 2) + " m/s  w " + number(r.applied.w, 2) + " rad/s  robot (" +
                  number(r.pose.x, 2) + ", " + number(r.pose.z, 2) + ") m " +
                  number(r.pose.phi * common::kRadToDeg, 1) + " deg");
  if (estimated) {
    std::string est = "estimated: " + std::to_string(r.estimate.inliers) + "/" + std::to_string(r.estimate.points) +
                      " inliers";
    if (r.estimate.refusal != nullptr && r.estimate.refusal[0] != '\0') est += std::string(", refused: ") + r.estimate.refusal;
    lines.push_back(est);
  }
  for (std::size_t k = 0; k < lines.size(); ++k) textLine(frame, *font, lines[k], 4.0, 4.0 + (k + 1) * line_h, W);
  drawViewLegend();
  drawMapLegend();
}

void RenderedRunImages::Impl::drawViewLegend() {
  const AnnotationStyleView st{composer.style()};
  const double W = view.getWidth(), H = view.getHeight();
  {
    const double v = H - st.small_px - 8.0, mid = v + 0.5 * st.small_px + 1.0;
    const vpImagePoint box = small_font->getMeasure("target  current  match  epipole e_c");
    const double box_w = box.get_j() + 4 * 16.0 + 12.0;
    if (box_w + 8.0 <= W) {
      vpImageDraw::drawRectangle(frame, vpRect(2.0, v - 4.0, box_w, st.small_px + 8.0), vpColor(255, 255, 255), true);
      double u = 8.0;
      auto label = [&](const std::string& text) {
        small_font->drawText(frame, text, vpImagePoint(v, u), vpColor(0, 0, 0));
        u += small_font->getMeasure(text).get_j() + 10.0;
      };
      vpImageDraw::drawRectangle(frame, vpRect(u - 3.0, mid - 3.0, 7.0, 7.0), st.target);
      u += 10.0;
      label("target");
      vpImageDraw::drawCross(frame, vpImagePoint(mid, u + 1.0), 7, st.current);
      u += 10.0;
      label("current");
      vpImageDraw::drawLine(frame, vpImagePoint(mid, u - 2.0), vpImagePoint(mid, u + 10.0), st.match);
      u += 14.0;
      label("match");
      vpImageDraw::drawCross(frame, vpImagePoint(mid, u + 2.0), 11, st.epipole, 2);
      u += 12.0;
      label("epipole e_c");
    }
  }
}

void RenderedRunImages::Impl::drawMapLegend() {
  const AnnotationStyleView st{composer.style()};
  const double W = view.getWidth(), H = view.getHeight();
  const double M = frame.getWidth() - W;
  const int row = st.small_px + 4;
  const int lw = static_cast<int>(small_font->getMeasure("target").get_j()) + 26, lh = 3 * row + 6;
  if (M >= lw + 16 && H >= lh + 40) {
    auto corner = [&](int c, int& u0, int& v0) {
      u0 = static_cast<int>(W) + ((c == 1 || c == 2) ? static_cast<int>(M) - lw - 4 : 4);
      v0 = (c >= 2) ? static_cast<int>(H) - lh - 4 - (c == 3 ? st.small_px + 8 : 0) : 4;
    };
    int u0 = 0, v0 = 0;
    corner(map_corner, u0, v0);
    if (busyPixels(frame, u0, v0, lw, lh) > 20) {
      long best = -1;
      for (int c = 0; c < 4; ++c) {
        int cu = 0, cv = 0;
        corner(c, cu, cv);
        const long n = busyPixels(frame, cu, cv, lw, lh);
        if (best < 0 || n < best) best = n, map_corner = c;
      }
      corner(map_corner, u0, v0);
    }
    vpImageDraw::drawRectangle(frame, vpRect(u0, v0, lw, lh), vpColor(255, 255, 255), true);
    vpImageDraw::drawRectangle(frame, vpRect(u0, v0, lw, lh), vpColor(200, 200, 200), false);
    const double gu = u0 + 10.0;
    triangleGlyph(frame, gu, v0 + 3.0 + 0.5 * row, 9.0, st.map_target);
    small_font->drawText(frame, "target", vpImagePoint(v0 + 3.0, u0 + 20.0), vpColor(0, 0, 0));
    triangleGlyph(frame, gu, v0 + 3.0 + 1.5 * row, 9.0, st.map_robot);
    small_font->drawText(frame, "robot", vpImagePoint(v0 + 3.0 + row, u0 + 20.0), vpColor(0, 0, 0));
    vpImageDraw::drawLine(frame, vpImagePoint(v0 + 3.0 + 2.5 * row, gu - 6.0), vpImagePoint(v0 + 3.0 + 2.5 * row, gu + 6.0),
                          st.map_path, 2);
    small_font->drawText(frame, "path", vpImagePoint(v0 + 3.0 + 2 * row, u0 + 20.0), vpColor(0, 0, 0));
  }
}

void RenderedRunImages::Impl::writeFrame(const sim::StepRecord& r, const vision::Correspondences* used) {
  renderer->render(r.pose, view);

  // Points: what the estimator used, or the scene's landmarks projected now and at the target.
  annotation.current_points.clear();
  annotation.target_points.clear();
  const vision::Correspondences* pairs = used;
  if (pairs == nullptr && !scene.landmarks.empty()) {
    vision::projectLandmarks(scene, r.pose, camera, current_points);
    vision::matchCorrespondences(current_points, target_points, matches);
    pairs = &matches;
  }
  if (pairs != nullptr) {
    for (std::size_t k = 0; k < pairs->size(); ++k) {
      annotation.current_points.push_back({pairs->current[k].x(), pairs->current[k].y()});
      annotation.target_points.push_back({pairs->target[k].x(), pairs->target[k].y()});
    }
  }
  annotation.current_epipole = render::ImageEpipole::fromXCoordinate(r.measured.ecx, camera.u0(), camera.v0());
  annotation.law = lawLabel(r.law);
  annotation.time_s = r.t;

  // The path so far, ending at the current pose.
  const bool extra = path.empty() || path.back().x != r.pose.x || path.back().z != r.pose.z ||
                     path.back().phi != r.pose.phi;
  if (extra) path.push_back(r.pose);
  const vpImage<vpRGBa>& composite = composer.compose(view, annotation, scene, path, r.pose, bounds);
  if (extra) path.pop_back();
  frame = composite;

  drawTexts(r, used != nullptr);

  char name[32];
  std::snprintf(name, sizeof name, "cam_%05ld.%s", frames, ext);
  const fs::path cam = fs::path(images_dir) / name;
  writeImage(view, cam.string());
  std::snprintf(name, sizeof name, "view_%05ld.%s", frames, ext);
  const fs::path composite_file = fs::path(images_dir) / name;
  writeImage(frame, composite_file.string());
  if (frames == 0) printDiskEstimate(cam, composite_file);

  if (scenario.output.video) {
    if (!video)
      video = std::make_unique<VideoFile>((fs::path(run_dir) / "video.mp4").string(), schedule.videoFrameRate(),
                                          frame.getWidth(), frame.getHeight(), warnings);
    video->write(frame);
  }
  frame_times_s.push_back(r.t);
  ++frames;
}

RenderedRunImages::RenderedRunImages(const sim::Scenario& scenario, const vision::Scene& scene,
                                     const std::string& run_dir, const std::string& scene_file, std::ostream& warnings)
    : impl_(std::make_unique<Impl>(scenario, scene, run_dir, warnings)) {
  Impl& d = *impl_;
  const unsigned int W = static_cast<unsigned int>(scenario.camera.image_size_px[0]);
  const unsigned int H = static_cast<unsigned int>(scenario.camera.image_size_px[1]);
  try {
    d.renderer = std::make_unique<render::OsmesaRenderer>(d.scene, d.camera.parameters(), W, H);
  } catch (const render::TextureError& e) {
    throw io::textureError(d.scene, scene_file, e.path(), std::string("texture image cannot be read: ") + e.what());
  }
  d.font = std::make_unique<vpFont>(std::max(8u, d.composer.style().annotation.font_height_px),
                                    vpFont::GENERIC_MONOSPACE);
  d.small_font = std::make_unique<vpFont>(std::max(8u, d.composer.style().map.font_height_px), vpFont::GENERIC_MONOSPACE);
  d.bounds = render::mapBounds(d.scene, {scenario.robot.initial_pose});
  d.path.reserve(4096);
  if (!d.scene.landmarks.empty()) vision::projectLandmarks(d.scene, geometry::Pose2{}, d.camera, d.target_points);

  std::error_code ec;
  fs::create_directories(d.images_dir, ec);
  if (ec) throw std::runtime_error("cannot create " + d.images_dir + ": " + ec.message());
  writeImage(d.renderer->render(geometry::Pose2{0.0, 0.0, 0.0}),
             (fs::path(d.images_dir) / ("target." + std::string(d.ext))).string());
}

RenderedRunImages::~RenderedRunImages() = default;

void RenderedRunImages::record(const sim::StepRecord& r, const vision::Correspondences* used) {
  Impl& d = *impl_;
  if (d.finished) throw std::logic_error("RunImageWriter::record after finish()");
  // The path, thinned to 1 cm steps (a polyline of every control period would be redrawn per frame).
  if (d.path.empty() || std::hypot(r.pose.x - d.path.back().x, r.pose.z - d.path.back().z) >= 0.01) {
    d.path.push_back(r.pose);
  }
  if (d.schedule.due(r.step, r.t)) d.writeFrame(r, used);
}

void RenderedRunImages::finish() {
  Impl& d = *impl_;
  if (d.finished) return;
  d.finished = true;
  if (d.video) d.video->close();
}

long RenderedRunImages::frames() const { return impl_->frames; }
bool RenderedRunImages::videoWritten() const { return impl_->video && impl_->video->frames() > 0; }
std::string RenderedRunImages::videoFourcc() const { return impl_->video ? impl_->video->fourcc() : std::string(); }
double RenderedRunImages::videoFrameRate() const { return impl_->schedule.videoFrameRate(); }
const std::vector<double>& RenderedRunImages::frameTimes() const { return impl_->frame_times_s; }
unsigned int RenderedRunImages::compositeWidth() const {
  const unsigned int h = static_cast<unsigned int>(impl_->scenario.camera.image_size_px[1]);
  const unsigned int map = impl_->composer.style().map_width_px == 0 ? h : impl_->composer.style().map_width_px;
  return static_cast<unsigned int>(impl_->scenario.camera.image_size_px[0]) + map;
}
unsigned int RenderedRunImages::compositeHeight() const {
  return static_cast<unsigned int>(impl_->scenario.camera.image_size_px[1]);
}

}  // namespace app
}  // namespace episervo

extern "C" __attribute__((visibility("default"))) episervo::app::RunImageWriter* episervo_media_open_run_images(
    const episervo::sim::Scenario& scenario, const episervo::vision::Scene& scene, const std::string& run_dir,
    const std::string& scene_file, std::ostream& warnings) {
  return new episervo::app::RenderedRunImages(scenario, scene, run_dir, scene_file, warnings);
}
