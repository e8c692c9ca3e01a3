target_sources(episervo_geometry PRIVATE pose.cpp epipoles.cpp third_view.cpp)
