# The layers, bottom to top. Each layer is one library, episervo_<layer> (alias episervo::<layer>),
# built from src/<layer>/ with the headers of include/episervo/<layer>/, and it builds on the
# layers after DEPENDS only (and, through them, on theirs). Every header shares include/, so the
# build checks the #includes against this list (src/scripts/check-layers.py): an include that
# runs up the layers fails the build.
#
#   common    random numbers, units                      (no dependency)
#   geometry  poses, epipoles (5), the third view         common
#   robot     the unicycle (4), actuator limits           geometry
#   vision    camera, projection, epipole estimation      geometry          (OpenCV in its .cpp only)
#   control   references (18), laws (14)/(15), the task   robot, vision
#   sim       scenario, measurement, the closed loop      control
#   io        file formats: YAML, log.csv, summary.json   sim               (yaml-cpp only here)
#   render    the renderer and 2-D composites             vision            (OSMesa in its .cpp only)
#   app       subcommands, run folders, plots, images     io, render
#   episervo  the executable: parses the command line     app

set(EPISERVO_LAYER_SPECS "")

#
# LOADS: layers whose headers the layer may include but which it does not link: the code that uses
# them is built into a module loaded on demand (app: the render layer, in libepiservo_media.so).
#
# Every layer is position-independent: the media module (a shared object) links copies of the layers
# it uses. -fno-semantic-interposition keeps the code as fast as the executable's default (PIE):
# calls within the project are not routed through the PLT and stay inlinable.
function(episervo_layer name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LOADS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(episervo_${name})
  add_library(episervo::${name} ALIAS episervo_${name})
  set_target_properties(episervo_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(episervo_${name} PRIVATE -fno-semantic-interposition)
  target_include_directories(episervo_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(episervo_${name} PUBLIC episervo_${dep})
  endforeach()
  target_link_libraries(episervo_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS} episervo_warnings)
  add_dependencies(episervo_${name} episervo_layering)
  string(REPLACE ";" "," deps "${ARG_DEPENDS};${ARG_LOADS}")
  string(REGEX REPLACE ",$" "" deps "${deps}")
  set(EPISERVO_LAYER_SPECS ${EPISERVO_LAYER_SPECS} "${name}:${deps}" PARENT_SCOPE)
  add_subdirectory(${name})
endfunction()

episervo_layer(common)
episervo_layer(geometry DEPENDS common PUBLIC_LIBS visp_core Eigen3::Eigen)
episervo_layer(robot DEPENDS geometry)
# OpenCV's modules by name: the vision layer needs core, imgproc and calib3d only (imgcodecs and
# videoio are the media module's). The control layer's IBVS baseline uses ViSP's vpServo.
episervo_layer(vision DEPENDS geometry PRIVATE_LIBS opencv_core opencv_imgproc opencv_calib3d)
episervo_layer(control DEPENDS robot vision PRIVATE_LIBS visp_vs visp_visual_features)
episervo_layer(sim DEPENDS control)
episervo_layer(io DEPENDS sim PRIVATE_LIBS yaml-cpp nlohmann_json::nlohmann_json)
episervo_layer(render DEPENDS vision PRIVATE_LIBS PkgConfig::OSMESA visp_io)
episervo_layer(app DEPENDS io LOADS render PRIVATE_LIBS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# The layering check: part of every build of a layer.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(episervo_layering
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/src/scripts/check-layers.py ${PROJECT_SOURCE_DIR}
          ${EPISERVO_LAYER_SPECS}
  COMMENT "Checking that no #include runs up the layers (src/CMakeLists.txt)"
  VERBATIM)

# The core, for programs that use the library without files (tests, benchmarks, users' programs).
add_library(episervo_core INTERFACE)
add_library(episervo::core ALIAS episervo_core)
target_link_libraries(episervo_core INTERFACE episervo_sim)

# The one executable with subcommands, at the top of the build tree: build/episervo.
add_executable(episervo app/main.cpp)
target_link_libraries(episervo PRIVATE episervo_app CLI11::CLI11 episervo_warnings)
set_target_properties(episervo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Runs with images load build/libepiservo_media.so (src/app/CMakeLists.txt): built with the executable.
add_dependencies(episervo episervo_media)
