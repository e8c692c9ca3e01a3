#include "episervo/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace episervo {
namespace render {

vpRGBa toRGBa(const vision::Color& color) {
  auto channel = [](double c) {
    if (!(c > 0.0)) return static_cast<unsigned char>(0);  // also NaN
    return static_cast<unsigned char>(std::lround(std::min(c, 1.0) * 255.0));
  };
  return vpRGBa(channel(color[0]), channel(color[1]), channel(color[2]), vpRGBa::alpha_default);
}

Renderer::Renderer(unsigned int width, unsigned int height) : width_(width), height_(height) {
  if (width == 0 || height == 0) {
    std::ostringstream msg;
    msg << "Renderer: image size must be positive, got " << width << " x " << height;
    throw std::invalid_argument(msg.str());
  }
}

Renderer::~Renderer() = default;

void Renderer::render(const geometry::Pose2& pose, vpImage<vpRGBa>& image) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.z) || !std::isfinite(pose.phi)) {
    std::ostringstream msg;
    msg << "Renderer::render: pose (x, z, phi) = (" << pose.x << ", " << pose.z << ", " << pose.phi
        << ") is not finite";
    throw std::invalid_argument(msg.str());
  }
  render(geometry::worldPoseInCamera(pose), image);
}

void Renderer::render(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) {
  for (unsigned int i = 0; i < 4; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      if (!std::isfinite(cMw[i][j])) {
        throw std::invalid_argument("Renderer::render: cMw has a non-finite element");
      }
    }
  }
  if (!cMw.isAnHomogeneousMatrix(1e-6)) {
    throw std::invalid_argument("Renderer::render: cMw is not a rigid transformation");
  }
  if (image.getWidth() == 0 && image.getHeight() == 0) {
    image.resize(height_, width_);
  } else if (image.getWidth() != width_ || image.getHeight() != height_) {
    std::ostringstream msg;
    msg << "Renderer::render: image is " << image.getWidth() << " x " << image.getHeight()
        << " px, the renderer draws " << width_ << " x " << height_ << " px";
    throw std::invalid_argument(msg.str());
  }
  doRender(cMw, image);
}

vpImage<vpRGBa> Renderer::render(const geometry::Pose2& pose) {
  vpImage<vpRGBa> image(height_, width_);
  render(pose, image);
  return image;
}

bool Renderer::readDepth(vpImage<float>& depth_m) {
  vpImage<float> out(height_, width_);
  if (!doReadDepth(out)) return false;
  depth_m = std::move(out);
  return true;
}

bool Renderer::doReadDepth(vpImage<float>& /*depth_m*/) { return false; }

NullRenderer::NullRenderer(unsigned int width, unsigned int height, const vision::Color& background)
    : Renderer(width, height), background_(toRGBa(background)) {}

void NullRenderer::doRender(const vpHomogeneousMatrix& /*cMw*/, vpImage<vpRGBa>& image) {
  // vpRGBa's assignment is an out-of-line call: fill one row, then copy rows.
  const unsigned int W = image.getWidth();
  for (unsigned int j = 0; j < W; ++j) image.bitmap[j] = background_;
  for (unsigned int i = 1; i < image.getHeight(); ++i) {
    std::memcpy(static_cast<void*>(image[i]), static_cast<const void*>(image[0]), W * sizeof(vpRGBa));
  }
}

}  // namespace render
}  // namespace episervo
