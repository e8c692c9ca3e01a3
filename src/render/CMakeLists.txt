# Renderer interface, NullRenderer, OSMesa implementation, 2-D composites.
# OSMesa is used only inside osmesa_renderer.cpp. The renderer does not depend on the link order:
# ViSP's ar/robot modules pull in the system libGL/libOpenGL (glvnd), so osmesa_renderer.cpp loads
# every GL entry point through OSMesaGetProcAddress() instead of calling GL functions by name
# (README, "Rendering").
target_sources(episervo_render PRIVATE renderer.cpp osmesa_renderer.cpp texture.cpp composite.cpp)
