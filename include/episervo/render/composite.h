#pragma once
/// \file composite.h
/// \brief 2-D drawing on vpImage<vpRGBa>: annotated camera view, top-down map, composite frame.
///
/// Pure ViSP drawing (vpImageDraw, vpFont); no graphics context, usable with any Renderer.
/// Image coordinates: (u, v) = (column, row) [px], row 0 at the top, pixel centres at
/// integer values (ViSP convention). Primitives partly outside an image are clipped.
///
/// The map is the x-z plane of the world (target) frame seen from above: +x to the right,
/// +z up (the target's optical axis points up the map), equal scale on both axes.
///
/// Usage:
/// \code
///   namespace er = episervo::render;
///   er::ViewAnnotation a;
///   a.current_points = {{320.5, 200.0}, {100.0, 260.0}};
///   a.target_points  = {{330.0, 210.0}, {90.0, 250.0}};
///   a.current_epipole = er::ImageEpipole::fromXCoordinate(ecx_px, cam.get_u0(), cam.get_v0());
///   a.law = "bounded (15)";  a.time_s = 12.5;
///   const er::MapBounds bounds = er::mapBounds(scene, {initial_pose});   // once per run
///   vpImage<vpRGBa> frame = er::composeFrame(view, a, scene, path, path.back(), bounds);
/// \endcode

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "episervo/geometry/pose.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace render {

/// An image point [px]: u = column, v = row. A non-finite coordinate marks a point that is
/// not available (e.g. not visible): it is not drawn, nor is its correspondence line.
struct PixelPoint {
  double u = 0.0;  ///< [px]
  double v = 0.0;  ///< [px]
};

/// An epipole in homogeneous pixel coordinates (u w, v w, w). w = 0: at infinity, in the
/// image direction (u, v) (taken as given: this direction, not its opposite).
struct ImageEpipole {
  double u = 0.0;
  double v = 0.0;
  double w = 1.0;

  /// A finite epipole at pixel (u, v).
  static ImageEpipole atPixel(double u, double v) { return ImageEpipole{u, v, 1.0}; }
  /// An epipole at infinity in the image direction (du, dv).
  static ImageEpipole atInfinity(double du, double dv) { return ImageEpipole{du, dv, 0.0}; }
  /// From the project's epipole x-coordinate (eq. 5: pixels, relative to the principal
  /// point (u0, v0)) for a planar motion: the point (u0 + x, v0); x = +/-infinity gives the
  /// epipole at infinity along +/-u. A NaN gives an epipole that is not drawn.
  static ImageEpipole fromXCoordinate(double x_px, double u0, double v0);
  /// From a homogeneous 3-vector (e.g. the null vector of F, in pixels).
  /// \throws std::invalid_argument if \p e has not 3 elements.
  static ImageEpipole fromHomogeneous(const vpColVector& e);

  /// True when w is zero or negligible (|w| <= 1e-12 max(|u|, |v|)).
  bool isAtInfinity() const;
};

/// What annotateView() draws on a camera image.
struct ViewAnnotation {
  std::vector<PixelPoint> current_points;  ///< the current image points [px]
  std::vector<PixelPoint> target_points;   ///< the target image points [px], same order: index i matches
  std::optional<ImageEpipole> current_epipole;  ///< e_c in the current image, if known
  std::string law;                         ///< the law in force, e.g. "decoupling (14)"
  double time_s = 0.0;                     ///< simulated time [s]
};

/// Colours and sizes of annotateView().
struct AnnotationStyle {
  vpColor current_color = vpColor(0, 200, 0);       ///< current points
  vpColor target_color = vpColor(230, 0, 0);        ///< target points
  vpColor correspondence_color = vpColor(255, 165, 0);  ///< lines current -> target
  vpColor epipole_color = vpColor(0, 0, 255);       ///< epipole cross / border arrow
  vpColor text_color = vpColor(0, 0, 0);
  vpColor text_background = vpColor(255, 255, 255);
  unsigned int point_size_px = 7;   ///< size of the point crosses/squares [px]
  unsigned int font_height_px = 16; ///< height of the text line [px]
};

/// Draws on \p image: lines joining corresponding current and target points, the target
/// points (hollow squares), the current points (crosses), the current epipole (a cross with
/// "e_c" when inside the image; an arrow at the border pointing toward it when outside or at
/// infinity, labelled with its u coordinate or "inf"), and a text line at the top:
/// "<law>  t = <time> s".
void annotateView(vpImage<vpRGBa>& image, const ViewAnnotation& annotation,
                  const AnnotationStyle& style = AnnotationStyle());

/// A rectangle of the x-z plane [m].
struct MapBounds {
  double x_min_m = -1.0;
  double x_max_m = 1.0;
  double z_min_m = -1.0;
  double z_max_m = 1.0;
  /// \throws std::invalid_argument unless finite with min < max on both axes.
  void validate() const;
};

/// Bounds covering the target (the origin), the landmarks, the quads, the boxes' footprints
/// and \p poses, plus \p margin_m on each side; the ground is ignored. Each side spans at
/// least 1 m. Compute it once per run (e.g. from the scene and the initial pose) so the map
/// does not rescale from frame to frame.
MapBounds mapBounds(const vision::Scene& scene, const std::vector<geometry::Pose2>& poses,
                    double margin_m = 1.0);

/// Colours and sizes of drawMap().
struct MapStyle {
  vpColor background = vpColor(255, 255, 255);
  vpColor grid_color = vpColor(225, 225, 225);
  vpColor path_color = vpColor(0, 90, 255);
  vpColor robot_color = vpColor(220, 0, 0);
  vpColor target_color = vpColor(0, 160, 0);
  vpColor outline_color = vpColor(60, 60, 60);  ///< box and quad outlines
  vpColor text_color = vpColor(0, 0, 0);
  unsigned int margin_px = 8;       ///< free border around the bounds [px]
  double robot_size_m = 0.5;        ///< length of the robot's triangle [m] (at least 10 px)
  unsigned int font_height_px = 12; ///< scale label
};

/// A \p width x \p height top-down map of the x-z plane, \p bounds scaled uniformly to fit
/// and centred: a metric grid (1-2-5 steps, labelled), boxes (filled with their colour,
/// outlined), quads (segments), landmarks (dots of their colour), the target pose (a green
/// triangle at the origin heading +z), the path (polyline, oldest first) and the robot
/// (a triangle at its position, pointing along its heading (-sin phi, cos phi)).
/// \throws std::invalid_argument if a size is below 16 px or \p bounds is invalid.
vpImage<vpRGBa> drawMap(const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                        const geometry::Pose2& robot, const MapBounds& bounds, unsigned int width,
                        unsigned int height, const MapStyle& style = MapStyle());

/// \p left and \p right side by side, top-aligned; the shorter one padded with \p fill.
vpImage<vpRGBa> sideBySide(const vpImage<vpRGBa>& left, const vpImage<vpRGBa>& right,
                           const vpRGBa& fill = vpRGBa(255, 255, 255, vpRGBa::alpha_default));

/// Options of composeFrame() and FrameComposer.
struct CompositeStyle {
  AnnotationStyle annotation;
  MapStyle map;
  unsigned int map_width_px = 0;  ///< width of the map; 0 = the view's height (a square map)
};

/// One frame for a video or an image sequence: a copy of \p view annotated with
/// \p annotation, beside a map as tall as the view. Size: (view width + map width) x view height.
/// Builds a FrameComposer (its fonts) per call: 1 ms, or tens of ms in a process where
/// llvmpipe's threads run. In a loop over frames, keep one FrameComposer instead.
/// \throws std::invalid_argument if \p view is smaller than 16 x 16 px.
vpImage<vpRGBa> composeFrame(const vpImage<vpRGBa>& view, const ViewAnnotation& annotation,
                             const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                             const geometry::Pose2& robot, const MapBounds& bounds,
                             const CompositeStyle& style = CompositeStyle());

/// The same drawing as annotateView(), drawMap() and composeFrame(), for a loop over frames:
/// the fonts are built once (about 1 ms each) and the image buffers are reused, so that a
/// frame allocates nothing once the sizes are stable. Not thread-safe; movable.
///
/// \code
///   episervo::render::FrameComposer composer;            // once per run
///   for (...) {                                          // once per recorded frame
///     renderer.render(pose, view);
///     const vpImage<vpRGBa>& frame = composer.compose(view, annotation, scene, path, pose, bounds);
///     vpImageIo::write(frame, name);
///   }
/// \endcode
class FrameComposer {
 public:
  explicit FrameComposer(const CompositeStyle& style = CompositeStyle());
  ~FrameComposer();
  FrameComposer(FrameComposer&&) noexcept;
  FrameComposer& operator=(FrameComposer&&) noexcept;
  FrameComposer(const FrameComposer&) = delete;
  FrameComposer& operator=(const FrameComposer&) = delete;

  const CompositeStyle& style() const;

  /// As annotateView().
  void annotate(vpImage<vpRGBa>& image, const ViewAnnotation& annotation) const;

  /// As drawMap(), into \p map (resized to \p width x \p height only when its size differs).
  void drawMap(const vision::Scene& scene, const std::vector<geometry::Pose2>& path, const geometry::Pose2& robot,
               const MapBounds& bounds, unsigned int width, unsigned int height, vpImage<vpRGBa>& map) const;

  /// As composeFrame(); the result is owned by the composer and valid until the next call.
  const vpImage<vpRGBa>& compose(const vpImage<vpRGBa>& view, const ViewAnnotation& annotation,
                                 const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                                 const geometry::Pose2& robot, const MapBounds& bounds);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
}  // namespace episervo
