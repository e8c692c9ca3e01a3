// Procedural texture images and image files.
#include "episervo/render/texture.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "episervo/render/renderer.h"
#include "render_fixtures.h"

namespace episervo {
namespace render {
namespace {

const std::string kTextureDir = std::string(EPISERVO_SOURCE_DIR) + "/scenes/textures";

TEST(Texture, CheckerHoldsTwoByTwoCells) {
  vision::Texture t{vision::Texture::Kind::Checker, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.5, {}};
  const vpImage<vpRGBa> I = makePatternImage(t, 8);
  ASSERT_EQ(I.getWidth(), 8u);
  const vpRGBa a = toRGBa(t.color_a), b = toRGBa(t.color_b);
  EXPECT_TRUE(testing::sameColor(I[0][0], a));
  EXPECT_TRUE(testing::sameColor(I[7][7], a));
  EXPECT_TRUE(testing::sameColor(I[0][7], b));
  EXPECT_TRUE(testing::sameColor(I[7][0], b));
  EXPECT_DOUBLE_EQ(texturePeriod(t), 1.0);
}

TEST(Texture, StripesAreVerticalBands) {
  vision::Texture t{vision::Texture::Kind::Stripes, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, 0.25, {}};
  const vpImage<vpRGBa> I = makePatternImage(t, 4);
  for (unsigned int i = 0; i < 4; ++i) {
    EXPECT_TRUE(testing::sameColor(I[i][1], vpRGBa(255, 255, 255)));
    EXPECT_TRUE(testing::sameColor(I[i][2], vpRGBa(0, 0, 0)));
  }
}

TEST(Texture, RejectsBadParameters) {
  vision::Texture t;
  EXPECT_THROW(makePatternImage(t, 3), std::invalid_argument);
  t.cell_m = 0.0;
  EXPECT_THROW(texturePeriod(t), std::invalid_argument);
  t.kind = vision::Texture::Kind::Image;
  EXPECT_THROW(makePatternImage(t), std::invalid_argument);
}

TEST(Texture, MissingOrBrokenFilesNameTheFile) {
  const std::string missing = "/nonexistent/texture_42.png";
  try {
    loadTextureImage(missing);
    FAIL() << "no exception";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string broken = ::testing::TempDir() + "episervo_broken.jpg";
  std::ofstream(broken) << "garbage";
  try {
    loadTextureImage(broken);
    FAIL() << "no exception";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find(broken), std::string::npos);
  }
  std::remove(broken.c_str());
}

TEST(Texture, SceneTexturesAreSmallImages) {
  for (const char* name : {"bricks.png", "poster.png", "concrete.png"}) {
    const std::string path = kTextureDir + "/" + name;
    const vpImage<vpRGBa> I = loadTextureImage(path);
    EXPECT_GE(I.getWidth(), 32u) << path;
    EXPECT_LE(I.getWidth(), 256u) << path;
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    EXPECT_LT(file.tellg(), 16 * 1024) << path;
  }
}

}  // namespace
}  // namespace render
}  // namespace episervo
