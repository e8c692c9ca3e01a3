find_package(GTest REQUIRED)
include(GoogleTest)

# episervo_add_gtest(NAME SOURCES... [LIBS ...]): one gtest binary, its tests registered with ctest.
function(episervo_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main episervo_warnings)
  # The fixtures every suite shares (scratch_dir.h), by their bare names.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    EPISERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EPISERVO_BINARY="$<TARGET_FILE:episervo>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # The binaries of each ctest label (the LABELS of the calling directory): target episervo_<label>_suite.
  get_property(labels DIRECTORY PROPERTY LABELS)
  foreach(label IN LISTS labels)
    set_property(GLOBAL APPEND PROPERTY EPISERVO_GTESTS_${label} ${name})
  endforeach()
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
# episervo_unit_suite, episervo_integration_suite, episervo_render_suite: one label's test
# binaries and what they need (src/scripts/ci-sanitize.sh builds one suite alone this way).
foreach(label unit integration render)
  get_property(binaries GLOBAL PROPERTY EPISERVO_GTESTS_${label})
  if(binaries)
    add_custom_target(episervo_${label}_suite DEPENDS ${binaries})
  endif()
endforeach()
if(EPISERVO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
