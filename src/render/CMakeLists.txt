# episervo_render: Renderer interface, NullRenderer, OSMesa implementation.
# OSMesa is used only inside osmesa_renderer.cpp and must come first on the link line
# (README, "Rendering"): ViSP's ar/robot modules pull in the system libGL otherwise.
