target_sources(episervo_core PRIVATE pose.cpp epipoles.cpp third_view.cpp)
