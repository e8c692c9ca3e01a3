# episervo_core: geometry, robot, vision, control, sim. No file I/O, no printing.
add_library(episervo_core)
add_library(episervo::core ALIAS episervo_core)
target_include_directories(episervo_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(episervo_core
  PUBLIC visp_core Eigen3::Eigen
  PRIVATE ${OpenCV_LIBS} episervo_warnings)
add_subdirectory(geometry)
add_subdirectory(robot)
add_subdirectory(vision)
add_subdirectory(control)
add_subdirectory(sim)

# episervo_io: YAML, CSV, JSON. The only place that touches files.
add_library(episervo_io)
add_library(episervo::io ALIAS episervo_io)
target_link_libraries(episervo_io
  PUBLIC episervo_core
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json episervo_warnings)
add_subdirectory(io)

# episervo_render: the Renderer interface and its OSMesa implementation.
add_subdirectory(render)

# The one executable with subcommands.
add_subdirectory(apps)
