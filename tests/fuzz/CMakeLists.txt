# libFuzzer targets for the strict loaders (EPISERVO_BUILD_FUZZERS=ON; clang only).
#
#   fuzz_scenario   a scenario file's text   -> io::loadScenario (+ resolved-YAML round trip)
#   fuzz_scene      a scene file's text      -> io::loadScene, io::validateSceneForEstimation
#   fuzz_set        `--set` lines            -> io::loadScenario with overrides (+ round trip)
#
# The loaders are compiled here again, from their sources, with clang and
# -fsanitize=fuzzer-no-link,address,undefined; the rest of the project (normally built
# with gcc) is not needed. yaml-cpp is the system library (built with gcc, same libstdc++).
# The checks themselves are in fuzz_harness.cpp, which the normal gcc build also compiles
# into episervo_bad_inputs_tests to replay corpus/ and regressions/ (test_fuzz_regressions.cpp).
#
# Build and run: src/scripts/ci-fuzz.sh (configures build-fuzz with clang++).

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EPISERVO_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(apt-get install clang libclang-rt-14-dev); see src/scripts/ci-fuzz.sh")
endif()

set(EPISERVO_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

# The loaders and what they need from the core (sim::Scenario::validate() and the validate() of the
# components it holds), instrumented.
add_library(episervo_fuzz_loaders STATIC
  ${PROJECT_SOURCE_DIR}/src/io/yaml_strict.cpp
  ${PROJECT_SOURCE_DIR}/src/io/scenario_yaml.cpp
  ${PROJECT_SOURCE_DIR}/src/io/scene_yaml.cpp
  ${PROJECT_SOURCE_DIR}/src/io/files.cpp
  ${PROJECT_SOURCE_DIR}/src/sim/scenario_validate.cpp
  ${PROJECT_SOURCE_DIR}/src/common/config_error.cpp
  ${PROJECT_SOURCE_DIR}/src/robot/actuator_limits.cpp
  ${PROJECT_SOURCE_DIR}/src/vision/estimator_options.cpp
  ${PROJECT_SOURCE_DIR}/src/control/epipolar_smc_params.cpp
  fuzz_harness.cpp)
target_include_directories(episervo_fuzz_loaders PUBLIC
  ${PROJECT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}
  # header-only use of ViSP (geometry/pose.h includes vpHomogeneousMatrix.h); nothing of it is linked
  $<TARGET_PROPERTY:visp_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(episervo_fuzz_loaders PUBLIC ${EPISERVO_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(episervo_fuzz_loaders PUBLIC yaml-cpp Eigen3::Eigen)
target_link_options(episervo_fuzz_loaders PUBLIC -fsanitize=address,undefined)

foreach(target scenario scene set)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE episervo_fuzz_loaders)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
add_custom_target(episervo_fuzzers DEPENDS fuzz_scenario fuzz_scene fuzz_set)
