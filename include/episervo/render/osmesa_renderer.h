#pragma once
/// \file osmesa_renderer.h
/// \brief Off-screen OpenGL rendering of a vision::Scene through OSMesa (Mesa llvmpipe).
///
/// No GPU, no display: OSMesa renders into a buffer owned by the renderer object.
/// OSMesa and GL headers appear only in osmesa_renderer.cpp.
///
/// \par Projection (exact ViSP pinhole, distortion ignored)
/// A camera point (X, Y, Z), ViSP frame (x right, y down, z forward), projects to
/// \f$u = u_0 + \alpha_x X/Z,\ v = v_0 + \alpha_y Y/Z\f$, the same as
/// vpPoint::project() followed by vpMeterPixelConversion::convertPoint(). Pixel centres
/// are at integer (u, v): pixel column j covers u in [j - 0.5, j + 0.5). The GL eye frame
/// is (x right, y up, z backward): the modelview is diag(1, -1, -1, 1) cMw, and the GL
/// projection (glProjectionMatrix()) maps that pinhole exactly onto the viewport, with
/// depth clipped to [near_m, far_m] (defaults 0.05 m and 200 m).
///
/// \par What is drawn
/// Background colour; the ground (a square at y = Ground::height); quads; boxes (6
/// faces, yaw about y); landmarks as camera-facing squares of n x n pixels (n =
/// marker_size_px): the n x n pixels nearest to the landmark's exact projection (u, v), so
/// the centroid of a marker's pixels is (u, v) rounded to the pixel grid, within 0.5 px on
/// each axis. Markers are depth-tested (a landmark hidden behind a box is not drawn) and have
/// the landmark's colour exactly (no shading). Procedural textures repeat every 2 cell_m; image textures span a quad or box
/// face once (row 0 at the quad's corner, columns along u_edge, rows along v_edge) and tile
/// the ground every cell_m. With shading on, each face is modulated by a fixed Lambertian
/// light (ambient 0.5), so box faces differ in brightness. The output is deterministic.
///
/// \par The libGL trap
/// ViSP's ar and robot modules link the system libGL (glvnd). GL functions called by
/// name could then resolve to libGL, which has no context: nothing is drawn, no error.
/// This class never calls GL by name: every entry point is loaded with
/// OSMesaGetProcAddress(), so the link order does not matter. glRenderer() reports the
/// renderer actually in use (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
///
/// Usage:
/// \code
///   vpCameraParameters cam(800.0, 800.0, 320.0, 240.0);   // alpha_x, alpha_y, u0, v0 [px]
///   episervo::render::OsmesaRenderer renderer(scene, cam, 640, 480);
///   vpImage<vpRGBa> image = renderer.render(episervo::geometry::Pose2{-3.0, -8.0, -0.5});
/// \endcode

#include <array>
#include <memory>
#include <string>

#include <visp3/core/vpCameraParameters.h>

#include "episervo/render/renderer.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace render {

/// Options of OsmesaRenderer. Defaults suit the paper's scenes (targets 2 to 40 m away).
struct OsmesaRendererOptions {
  double near_m = 0.05;              ///< near clipping distance along the optical axis [m], > 0
  double far_m = 200.0;              ///< far clipping distance [m], > near_m
  double marker_size_px = 5.0;       ///< side of a landmark's square marker [px], in [1, 64],
                                     ///< rounded to whole pixels
  double marker_depth_bias = 0.01;   ///< a marker is depth-tested at (1 - bias) of its depth,
                                     ///< so one lying on a wall is not hidden by it; in [0, 0.5)
  bool draw_landmarks = true;        ///< draw the landmark markers
  bool draw_ground = true;           ///< draw the ground (when Scene::ground.enabled)
  bool shading = true;               ///< fixed Lambertian shading of faces; off = flat colours
  bool mipmaps = true;               ///< trilinear texture filtering (less aliasing far away)
  double max_anisotropy = 1.0;       ///< anisotropic filtering (1 = off), clamped to the driver's max.
                                     ///< Off by default: llvmpipe 22.3 blurs magnified textures and
                                     ///< shows seams along triangle diagonals with it on.
  unsigned int pattern_size_px = 64; ///< size of a procedural texture image [px], even, >= 2

  /// \throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The 4x4 OpenGL projection matrix (column-major, as glLoadMatrixd takes it) of the
/// ViSP pinhole \p cam (px = alpha_x, py = alpha_y, u0, v0 [px]) for a \p width x \p height
/// viewport and depth range [near_m, far_m]. With eye coordinates e = diag(1,-1,-1,1) cP:
/// \f[ P = \begin{pmatrix} 2\alpha_x/W & 0 & 1 - 2(u_0+\frac12)/W & 0 \cr
///                         0 & 2\alpha_y/H & 2(v_0+\frac12)/H - 1 & 0 \cr
///                         0 & 0 & -\frac{f+n}{f-n} & -\frac{2fn}{f-n} \cr 0 & 0 & -1 & 0 \end{pmatrix} \f]
/// so that window x = u + 1/2 and window y = H - v - 1/2 (GL window y is bottom-up).
std::array<double, 16> glProjectionMatrix(const vpCameraParameters& cam, unsigned int width,
                                          unsigned int height, double near_m, double far_m);

/// The 4x4 OpenGL modelview matrix (column-major) diag(1, -1, -1, 1) * cMw.
std::array<double, 16> glModelViewMatrix(const vpHomogeneousMatrix& cMw);

/// Off-screen OpenGL renderer (OSMesa, software). Owns its OSMesa context (RAII) and
/// its pixel buffer; no global state. Textures are loaded and the static geometry is
/// compiled once, in the constructor. Each render() makes this object's context current
/// on the calling thread.
class OsmesaRenderer final : public Renderer {
 public:
  /// \param scene   the world to draw; copied.
  /// \param camera  ViSP intrinsics (alpha_x, alpha_y, u0, v0 [px]); distortion is ignored.
  /// \param width, height  image size [px], each in [1, 4096].
  /// \throws std::invalid_argument on bad intrinsics, size or options;
  ///         TextureError if a texture image file is missing or unreadable;
  ///         std::runtime_error if the OSMesa context cannot be created.
  OsmesaRenderer(const vision::Scene& scene, const vpCameraParameters& camera, unsigned int width,
                 unsigned int height, const OsmesaRendererOptions& options = OsmesaRendererOptions());
  ~OsmesaRenderer() override;

  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& glRenderer() const;
  /// GL_VERSION of the context, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
  const std::string& glVersion() const;
  const vpCameraParameters& camera() const;
  const OsmesaRendererOptions& options() const;

 protected:
  void doRender(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) override;
  /// Reads the depth buffer of the last render back (glReadPixels) and inverts the projection's
  /// depth mapping: Z = 2 f n / ((f + n) - (2 d - 1)(f - n)) for a window depth d < 1.
  bool doReadDepth(vpImage<float>& depth_m) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
}  // namespace episervo
