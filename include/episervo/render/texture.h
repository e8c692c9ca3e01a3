#pragma once
/// \file texture.h
/// \brief CPU-side texture images: procedural patterns and image files.
///
/// A procedural texture image holds exactly one period of its pattern, so that a
/// surface repeats it every `2 * Texture::cell_m` metres:
/// - Checker: 2 x 2 cells, color_a at the top-left and bottom-right cells;
/// - Stripes: two vertical bands, color_a on the left, color_b on the right
///   (stripes run along a surface's v direction and alternate along u);
/// - Solid: a uniform image of color_a.
/// Image rows are top-down; the renderer maps row 0 to texture coordinate t = 0.

#include <stdexcept>
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "episervo/vision/scene.h"

namespace episervo {
namespace render {

/// A texture image file is missing or unreadable. what() names the file.
class TextureError : public std::runtime_error {
 public:
  TextureError(const std::string& path, const std::string& reason);
  /// The file that could not be read.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// One period of a procedural pattern (Solid, Checker, Stripes) as a
/// \p size_px x \p size_px image (\p size_px even, >= 2).
/// \throws std::invalid_argument for Kind::Image or a bad size.
vpImage<vpRGBa> makePatternImage(const vision::Texture& texture, unsigned int size_px = 64);

/// Reads a PNG/JPEG/PPM file into RGBA (alpha forced opaque).
/// \throws TextureError naming \p path if it is missing, unreadable or empty.
vpImage<vpRGBa> loadTextureImage(const std::string& path);

/// The image of any texture: loadTextureImage(image_path) for Kind::Image, else makePatternImage().
vpImage<vpRGBa> textureImage(const vision::Texture& texture, unsigned int pattern_size_px = 64);

/// Period of the texture image on a surface [m]: 2 * cell_m for patterns (one image = two
/// cells), cell_m for an image file tiled on the ground. \throws std::invalid_argument if
/// cell_m is not finite and > 0.
double texturePeriod(const vision::Texture& texture);

}  // namespace render
}  // namespace episervo
