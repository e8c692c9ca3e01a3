# Rendering benchmark: OSMesa frame at 640 x 480, PNG write, composite frame.
episervo_add_benchmark(episervo_bench_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_render.cpp
  LIBS episervo::render visp_io)
target_include_directories(episervo_bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
# A whole run with images on (render + composite + PNG + video per frame), as real-time factor.
episervo_add_benchmark(episervo_bench_run_images
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_run_images.cpp
  LIBS episervo_app)
# epipoles.source: images: one camera frame (render, detect, match, estimate) at 640 x 480, and a short run.
episervo_add_benchmark(episervo_bench_pixels
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_pixels.cpp
  LIBS episervo_app episervo_io)
add_dependencies(episervo_bench_pixels episervo_media)
