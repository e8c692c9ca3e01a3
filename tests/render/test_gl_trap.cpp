// The libGL trap: this binary links ViSP's robot and ar modules, which bring the system
// libGL/libOpenGL (glvnd) into the process. The renderer must still render with Mesa.
#include <dlfcn.h>
#include <link.h>

#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cstring>
#include <string>

#include <visp3/ar/vpSimulatorException.h>
#include <visp3/robot/vpSimulatorCamera.h>

#include "episervo/render/osmesa_renderer.h"
#include "render_fixtures.h"

namespace episervo {
namespace render {
namespace {

bool loaded(const char* soname_part) {
  struct Search {
    const char* part;
    bool found;
  } search{soname_part, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, s->part) != nullptr) s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

TEST(GlTrap, RendererUsesLlvmpipeEvenWithVispRobotAndArLinked) {
  // Use the ViSP robot and ar modules, so that the linker keeps them (and their libGL).
  vpSimulatorCamera robot;
  EXPECT_EQ(robot.getRobotState(), vpRobot::STATE_STOP);
  const vpSimulatorException ar_symbol(vpSimulatorException::notInitializedError, "keeps libvisp_ar linked");
  EXPECT_EQ(ar_symbol.getCode(), vpSimulatorException::notInitializedError);
  EXPECT_TRUE(loaded("libvisp_robot") && loaded("libvisp_ar"));
  EXPECT_TRUE(loaded("libGL.so") || loaded("libOpenGL.so")) << "the trap is not reproduced: no system libGL";

  vision::Scene scene;
  scene.ground.enabled = false;
  scene.background = {0.0, 0.0, 0.0};
  scene.landmarks.push_back({{0.0, 0.0, 4.0}, {1.0, 1.0, 1.0}});
  OsmesaRenderer renderer(scene, vpCameraParameters(80.0, 80.0, 32.0, 24.0), 64, 48);
  EXPECT_NE(renderer.glRenderer().find("llvmpipe"), std::string::npos) << renderer.glRenderer();
  const vpImage<vpRGBa> image = renderer.render(geometry::Pose2{});
  const testing::Blob blob = testing::findColor(image, vpRGBa(255, 255, 255));
  EXPECT_EQ(blob.count, 25u);  // something was actually drawn
  EXPECT_NEAR(blob.u, 32.0, 0.5);
  EXPECT_NEAR(blob.v, 24.0, 0.5);

  // What a naive renderer would call: glGetString by name. Report where it resolves and
  // what it returns with the OSMesa context current (from glvnd: NULL).
  Dl_info info{};
  const void* by_name = reinterpret_cast<const void*>(&::glGetString);
  const bool found = dladdr(by_name, &info) != 0 && info.dli_fname != nullptr;
  const std::string provider = found ? info.dli_fname : "?";
  const GLubyte* naive = ::glGetString(GL_RENDERER);
  ::testing::Test::RecordProperty("glGetString_by_name_from", provider);
  std::printf("[ info     ] glGetString by name resolves to %s and returns %s\n", provider.c_str(),
              naive != nullptr ? reinterpret_cast<const char*>(naive) : "NULL");
  if (provider.find("OSMesa") == std::string::npos) {
    EXPECT_EQ(naive, nullptr) << "glvnd without a GLX context should have returned NULL";
  }
}

}  // namespace
}  // namespace render
}  // namespace episervo
