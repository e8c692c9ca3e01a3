#pragma once
/// \file renderer.h
/// \brief The Renderer interface: draws what the robot's camera sees.
///
/// Shape taken from Drake's RenderEngine: a public non-virtual entry, render(), validates
/// its input and then calls the protected virtual hook doRender(). Implementations:
/// - NullRenderer: fills the background colour only; no graphics context at all
///   (for runs without images, and for tests of code that only needs "an image");
/// - OsmesaRenderer (osmesa_renderer.h): off-screen OpenGL through OSMesa (llvmpipe).
///
/// Conventions: the pose is the robot's planar pose (geometry::Pose2) or the camera
/// pose \f${}^{c}\mathbf{M}_{w}\f$ (world points into the camera frame), ViSP camera
/// frame (x right, y down, z forward). Images are top-down (row 0 is the top row),
/// pixel (i, j) is row i, column j, i.e. ViSP's (v, u).
///
/// Usage:
/// \code
///   episervo::render::OsmesaRenderer renderer(scene, cam, 640, 480);
///   vpImage<vpRGBa> image;                       // empty: resized by render()
///   renderer.render(episervo::geometry::Pose2{-3.0, -8.0, -0.5}, image);
///   vpImageIo::write(image, "/tmp/view.png");
/// \endcode

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "episervo/geometry/pose.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace render {

/// Abstract renderer of the camera view at a given pose. Not copyable, not movable
/// (hold it through std::unique_ptr<Renderer>). An instance is not thread-safe.
class Renderer {
 public:
  virtual ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) = delete;
  Renderer& operator=(Renderer&&) = delete;

  /// Width of the images produced [px].
  unsigned int width() const { return width_; }
  /// Height of the images produced [px].
  unsigned int height() const { return height_; }

  /// Renders the view of the camera carried by a robot at \p pose (see
  /// geometry::worldPoseInCamera()) into \p image.
  /// \throws std::invalid_argument if a pose component is not finite, or if \p image is
  ///         non-empty and its size differs from width() x height(). An empty (0 x 0)
  ///         image is resized.
  void render(const geometry::Pose2& pose, vpImage<vpRGBa>& image);

  /// Renders the view of a camera at \p cMw (maps world points into the camera frame).
  /// \throws std::invalid_argument if \p cMw has a non-finite element or is not a rigid
  ///         transformation (rotation orthonormal within 1e-6, last row [0 0 0 1]), or on an
  ///         image size mismatch as above.
  void render(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image);

  /// Convenience: returns a new width() x height() image of the view at \p pose.
  vpImage<vpRGBa> render(const geometry::Pose2& pose);

  /// The depth of the last render() (for evaluation: which image points are geometrically true):
  /// \p depth_m (resized to width() x height(), same pixel layout as the image) receives, per pixel,
  /// the depth Z [m] along the optical axis of the surface drawn there, +infinity where only the
  /// background is. Returns false (and leaves \p depth_m alone) when the renderer has no depth
  /// (NullRenderer) or nothing was rendered yet.
  bool readDepth(vpImage<float>& depth_m);

 protected:
  /// \throws std::invalid_argument if \p width or \p height is 0.
  Renderer(unsigned int width, unsigned int height);

  /// The hook: draw the view of a camera at \p cMw into \p image. Called by render() with
  /// a validated, finite, rigid \p cMw and an image already of size width() x height().
  virtual void doRender(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) = 0;

  /// The hook of readDepth(): \p depth_m is already width() x height(). Default: no depth (false).
  virtual bool doReadDepth(vpImage<float>& depth_m);

 private:
  unsigned int width_;
  unsigned int height_;
};

/// Draws nothing but the background colour. Cheap, needs no graphics context.
class NullRenderer final : public Renderer {
 public:
  /// \param background RGB in [0, 1] (values outside are clamped); e.g. Scene::background.
  NullRenderer(unsigned int width, unsigned int height,
               const vision::Color& background = vision::Color{0.8, 0.85, 0.9});

 protected:
  void doRender(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) override;

 private:
  vpRGBa background_;
};

/// Converts an RGB colour in [0, 1] (clamped; NaN becomes 0) to an opaque vpRGBa.
vpRGBa toRGBa(const vision::Color& color);

}  // namespace render
}  // namespace episervo
