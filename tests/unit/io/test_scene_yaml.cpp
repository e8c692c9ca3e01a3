// Scene loader: bad fixtures (key and line), the full example, the estimation pre-check.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>

#include "episervo/io/scene_yaml.h"

namespace {

namespace fs = std::filesystem;
namespace io = episervo::io;
namespace vision = episervo::vision;
using io::InputError;

std::string dataPath(const std::string& relative) {
  return std::string(EPISERVO_SOURCE_DIR) + "/tests/data/" + relative;
}

/// The InputError thrown by \p function; fails the test if none is thrown.
template <class Function>
InputError errorOf(Function function) {
  try {
    function();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return InputError("", -1, "", "");
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", -1, "", "");
}

struct BadCase {
  const char* fixture;   ///< file in tests/data/bad/
  const char* key;       ///< expected InputError::key()
  int line;              ///< expected InputError::line()
  const char* contains;  ///< a fragment of the message
};

std::ostream& operator<<(std::ostream& out, const BadCase& c) { return out << c.fixture; }

class BadScene : public testing::TestWithParam<BadCase> {};

TEST_P(BadScene, IsRefusedWithKeyAndLine) {
  const BadCase& c = GetParam();
  const std::string path = dataPath(std::string("bad/") + c.fixture);
  const InputError e = errorOf([&] { io::loadScene(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_NE(e.message().find(c.contains), std::string::npos) << e.what();
}

// clang-format off
const BadCase kBadScenes[] = {
  {"scene_unknown_key.yaml",            "landmark",                2, "unknown key; did you mean `landmarks`?"},
  {"scene_unknown_nested_key.yaml",     "quads[0].texture.imag",   6, "did you mean `quads[0].texture.image`?"},
  {"scene_missing_texture.yaml",        "quads[1].texture.image",  8, "texture image not found"},
  {"scene_negative_box.yaml",           "boxes[0].size_m[1]",      4, "expected a size > 0, got -1"},
  {"scene_bad_color.yaml",              "landmarks[1].color[0]",   4, "expected a colour component in [0, 1], got 1.5"},
  {"scene_bad_background.yaml",         "background[1]",           2, "expected a colour component in [0, 1], got -0.1"},
  {"scene_parallel_edges.yaml",         "quads[0].v_edge_m",       3, "not parallel"},
  {"scene_zero_edge.yaml",              "quads[0].u_edge_m",       3, "expected a non-zero edge"},
  {"scene_missing_required.yaml",       "quads[0]",                3, "missing required key `v_edge_m`"},
  {"scene_duplicate_key.yaml",          "background",              4, "duplicate key (first given on line 2)"},
  {"scene_nan.yaml",                    "landmarks[1][0]",         4, "NaN is not allowed"},
  {"scene_bad_pattern.yaml",            "ground.texture.pattern",  3, "did you mean `checker`?"},
  {"scene_cell_zero.yaml",              "ground.texture.cell_m",   3, "expected a number > 0, got 0"},
  {"scene_image_and_pattern.yaml",      "boxes[0].texture.cell_m", 5, "not allowed with `image`"},
  {"scene_landmark_wrong_length.yaml",  "landmarks[0]",            3, "expected a list of 3 numbers"},
  {"scene_syntax_error.yaml",           "",                        4, "invalid YAML"},
};
// clang-format on

std::string caseName(const testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.fixture;
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadScene, testing::ValuesIn(kBadScenes), caseName);

TEST(LoadScene, MissingFileIsAnInputError) {
  const std::string path = dataPath("bad/no_such_scene.yaml");
  const InputError e = errorOf([&] { io::loadScene(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 0);
}

TEST(LoadScene, FullExample) {
  const vision::Scene scene = io::loadScene(dataPath("good/scene_full.yaml"));
  EXPECT_EQ(scene.name, "full scene");
  EXPECT_EQ(scene.background, (vision::Color{0.8, 0.85, 0.9}));
  EXPECT_TRUE(scene.ground.enabled);
  EXPECT_EQ(scene.ground.height, 0.5);
  EXPECT_EQ(scene.ground.half_extent, 40.0);
  EXPECT_EQ(scene.ground.texture.kind, vision::Texture::Kind::Checker);
  EXPECT_EQ(scene.ground.texture.cell_m, 1.0);

  ASSERT_EQ(scene.landmarks.size(), 8u);
  EXPECT_EQ(scene.landmarks[0].position, (std::array<double, 3>{1.0, -0.5, 6.0}));
  EXPECT_EQ(scene.landmarks[0].color, (vision::Color{1, 0.1, 0.1}));
  EXPECT_EQ(scene.landmarks[1].position, (std::array<double, 3>{2.0, 0.0, 8.0}));
  EXPECT_EQ(scene.landmarks[1].color, (vision::Color{0, 1, 0}));

  ASSERT_EQ(scene.quads.size(), 1u);
  EXPECT_EQ(scene.quads[0].corner, (std::array<double, 3>{-4, -2, 12}));
  EXPECT_EQ(scene.quads[0].texture.kind, vision::Texture::Kind::Image);
  EXPECT_TRUE(fs::path(scene.quads[0].texture.image_path).is_absolute());
  EXPECT_EQ(fs::path(scene.quads[0].texture.image_path),
            fs::path(dataPath("good/textures/poster.png")).lexically_normal());

  ASSERT_EQ(scene.boxes.size(), 2u);
  EXPECT_NEAR(scene.boxes[0].yaw, 20.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(scene.boxes[0].texture.kind, vision::Texture::Kind::Stripes);
  EXPECT_EQ(scene.boxes[0].texture.cell_m, 0.25);
  EXPECT_EQ(scene.boxes[1].size, (std::array<double, 3>{0.5, 1, 0.5}));
  EXPECT_EQ(scene.boxes[1].yaw, 0.0);
  EXPECT_EQ(scene.boxes[1].texture.kind, vision::Texture::Kind::Solid);

  EXPECT_NO_THROW(io::validateSceneForEstimation(scene, dataPath("good/scene_full.yaml")));
}

TEST(LoadScene, NameDefaultsToTheStem) {
  EXPECT_EQ(io::loadScene(dataPath("good/scene_minimal.yaml")).name, "scene_minimal");
}

TEST(ValidateSceneForEstimation, TooFewLandmarks) {
  const std::string path = dataPath("good/scene_minimal.yaml");
  const InputError e = errorOf([&] { io::validateSceneForEstimation(io::loadScene(path), path); });
  EXPECT_EQ(e.key(), "landmarks");
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("at least 8 landmarks"), std::string::npos) << e.what();
}

TEST(ValidateSceneForEstimation, CoplanarLandmarks) {
  const std::string path = dataPath("good/scene_planar.yaml");
  const vision::Scene scene = io::loadScene(path);  // legal as a scene
  const InputError e = errorOf([&] { io::validateSceneForEstimation(scene, path); });
  EXPECT_EQ(e.key(), "landmarks");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.message().find("coplanar"), std::string::npos) << e.what();
}

TEST(ValidateSceneForEstimation, WorksWithoutAFile) {
  vision::Scene scene;
  for (int i = 0; i < 8; ++i) scene.landmarks.push_back({{double(i % 3), double(i % 2), 5.0 + i * i}, {1, 0, 0}});
  EXPECT_NO_THROW(io::validateSceneForEstimation(scene, "generated"));
  scene.landmarks.resize(7);
  const InputError e = errorOf([&] { io::validateSceneForEstimation(scene, "generated"); });
  EXPECT_EQ(e.file(), "generated");
  EXPECT_EQ(e.line(), 0);
}

}  // namespace
