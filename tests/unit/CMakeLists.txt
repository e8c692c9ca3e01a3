# ctest label of every test in this directory and below (ctest -L unit; src/scripts/ci-sanitize.sh).
# tests/unit: the library's unit tests (core, vision, io, alloc)
set_property(DIRECTORY PROPERTY LABELS unit)

episervo_add_gtest(episervo_core_tests
  SOURCES test_geometry.cpp test_unicycle.cpp test_control.cpp test_smooth.cpp test_actuator.cpp test_depth_correction.cpp
          test_pbvs.cpp sim/test_faults.cpp sim/test_resection_handover.cpp
          test_fov.cpp
  LIBS episervo_core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vision/CMakeLists.txt)
  add_subdirectory(vision)
endif()
add_subdirectory(io)
add_subdirectory(alloc)
# The seams of the simulation: the controller registry and interface, the measurement sources.
episervo_add_gtest(episervo_sim_tests
  SOURCES sim/test_seams.cpp sim/test_outcome.cpp
  LIBS episervo_io)
