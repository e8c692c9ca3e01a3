# ctest label of every test in this directory and below (ctest -L render; src/scripts/ci-sanitize.sh).
# tests/render: OSMesa rendering, images and video
set_property(DIRECTORY PROPERTY LABELS render)

# Render tests: the OSMesa renderer, textures, 2-D composites.
episervo_add_gtest(episervo_render_tests
  SOURCES test_renderer.cpp test_texture.cpp test_osmesa_renderer.cpp test_composite.cpp
  LIBS episervo::render visp_io)

# The libGL trap, reproduced: ViSP's robot and ar modules (and the system libGL/libOpenGL
# they bring) come BEFORE the renderer on this binary's link line, and the test calls
# glGetString by name, as a naive renderer would. OsmesaRenderer must still draw with Mesa.
episervo_add_gtest(episervo_render_gl_trap_test
  SOURCES test_gl_trap.cpp
  LIBS visp_robot visp_ar episervo::render)

# Regenerates scenes/textures/*.png (not a test, not built by default):
#   episervo_make_textures <source>/scenes/textures
add_executable(episervo_make_textures EXCLUDE_FROM_ALL make_textures.cpp)
target_link_libraries(episervo_make_textures PRIVATE visp_core visp_io episervo_warnings)

# Images, composites and video of a run (app::RunImageWriter through `episervo run`); one test
# runs the episervo binary with OpenCV's video back-ends off (no encoder).
episervo_add_gtest(episervo_run_images_tests
  SOURCES test_run_images.cpp
  LIBS episervo_app visp_io opencv_core opencv_videoio)
add_dependencies(episervo_run_images_tests episervo)

# The run page (index.html): its content, and the page in headless Chromium when installed.
episervo_add_gtest(episervo_run_page_tests
  SOURCES test_run_page.cpp
  LIBS episervo_app nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
add_dependencies(episervo_run_page_tests episervo)

# epipoles.source: images: rendered pairs matched (app/feature_camera.h, vision/features.h).
episervo_add_gtest(episervo_pixels_tests
  SOURCES test_pixels.cpp
  LIBS episervo_app)
add_dependencies(episervo_pixels_tests episervo_media)  # the camera is the media module's (dlopen)
