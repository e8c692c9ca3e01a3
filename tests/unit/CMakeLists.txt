# ctest label of every test in this directory and below (ctest -L unit; src/scripts/ci-sanitize.sh).
# tests/unit: the library's unit tests, one folder per layer of src/ (common, geometry, robot, control,
# vision, sim, io) plus alloc (the allocation counts of whole runs, across layers).
set_property(DIRECTORY PROPERTY LABELS unit)

episervo_add_gtest(episervo_core_tests
  SOURCES common/test_random.cpp geometry/test_geometry.cpp robot/test_unicycle.cpp robot/test_actuator.cpp
          control/test_control.cpp control/test_smooth.cpp control/test_depth_correction.cpp control/test_pbvs.cpp control/test_ibvs.cpp control/test_two_step.cpp
          control/test_fov.cpp sim/test_faults.cpp sim/test_resection_handover.cpp
  LIBS episervo_core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vision/CMakeLists.txt)
  add_subdirectory(vision)
endif()
add_subdirectory(io)
add_subdirectory(alloc)
# The seams of the simulation: the controller registry and interface, the measurement sources.
episervo_add_gtest(episervo_sim_tests
  SOURCES sim/test_seams.cpp sim/test_outcome.cpp sim/test_images_source.cpp sim/test_epipole_filter.cpp
  LIBS episervo_io)
# The application's pure parts: `episervo compare`'s statistics and findings.
episervo_add_gtest(episervo_app_unit_tests
  SOURCES app/test_compare_report.cpp
  LIBS episervo_app)
