# episervo_render: Renderer interface, NullRenderer, OSMesa implementation, 2-D composites.
# OSMesa is used only inside osmesa_renderer.cpp and comes first on the link line. The
# renderer does not depend on that order, though: ViSP's ar/robot modules pull in the system
# libGL/libOpenGL (glvnd), so osmesa_renderer.cpp loads every GL entry point through
# OSMesaGetProcAddress() instead of calling GL functions by name (README, "Rendering").
add_library(episervo_render
  renderer.cpp
  osmesa_renderer.cpp
  texture.cpp
  composite.cpp)
add_library(episervo::render ALIAS episervo_render)
target_link_libraries(episervo_render
  PRIVATE PkgConfig::OSMESA
  PUBLIC episervo_core
  PRIVATE visp_io episervo_warnings)
