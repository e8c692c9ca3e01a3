#include "episervo/render/texture.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <visp3/core/vpException.h>
#include <visp3/io/vpImageIo.h>

#include "episervo/render/renderer.h"

namespace episervo {
namespace render {

TextureError::TextureError(const std::string& path, const std::string& reason)
    : std::runtime_error("cannot read texture image '" + path + "': " + reason), path_(path) {}

vpImage<vpRGBa> makePatternImage(const vision::Texture& texture, unsigned int size_px) {
  if (texture.kind == vision::Texture::Kind::Image) {
    throw std::invalid_argument("makePatternImage: an Image texture is not a pattern");
  }
  if (size_px < 2 || size_px % 2 != 0 || size_px > 4096) {
    throw std::invalid_argument("makePatternImage: size_px must be even, in [2, 4096], got " +
                                std::to_string(size_px));
  }
  const vpRGBa a = toRGBa(texture.color_a), b = toRGBa(texture.color_b);
  vpImage<vpRGBa> image(size_px, size_px, a);
  const unsigned int half = size_px / 2;
  for (unsigned int i = 0; i < size_px; ++i) {
    for (unsigned int j = 0; j < size_px; ++j) {
      switch (texture.kind) {
        case vision::Texture::Kind::Checker:
          image[i][j] = ((i < half) == (j < half)) ? a : b;
          break;
        case vision::Texture::Kind::Stripes:
          image[i][j] = (j < half) ? a : b;
          break;
        default:
          break;
      }
    }
  }
  return image;
}

vpImage<vpRGBa> loadTextureImage(const std::string& path) {
  if (path.empty()) throw TextureError(path, "empty path");
  if (!std::ifstream(path, std::ios::binary).good()) throw TextureError(path, "no such readable file");
  vpImage<vpRGBa> image;
  try {
    vpImageIo::read(image, path);
  } catch (const vpException& e) {
    throw TextureError(path, e.getStringMessage());
  } catch (const std::exception& e) {
    throw TextureError(path, e.what());
  }
  if (image.getSize() == 0) throw TextureError(path, "empty image");
  for (unsigned int k = 0; k < image.getSize(); ++k) image.bitmap[k].A = vpRGBa::alpha_default;
  return image;
}

vpImage<vpRGBa> textureImage(const vision::Texture& texture, unsigned int pattern_size_px) {
  if (texture.kind == vision::Texture::Kind::Image) return loadTextureImage(texture.image_path);
  return makePatternImage(texture, pattern_size_px);
}

double texturePeriod(const vision::Texture& texture) {
  if (!std::isfinite(texture.cell_m) || !(texture.cell_m > 0.0)) {
    std::ostringstream msg;
    msg << "texture cell_m must be finite and > 0, got " << texture.cell_m;
    throw std::invalid_argument(msg.str());
  }
  return texture.kind == vision::Texture::Kind::Image ? texture.cell_m : 2.0 * texture.cell_m;
}

}  // namespace render
}  // namespace episervo
