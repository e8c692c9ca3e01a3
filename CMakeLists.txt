cmake_minimum_required(VERSION 3.16)
project(episervo VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Epipolar visual servoing of differential-drive robots (Becerra & Sagues commuted sliding-mode law)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EPISERVO_BUILD_TESTS "Build the gtest suites" ${PROJECT_IS_TOP_LEVEL})
option(EPISERVO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})

find_package(VISP REQUIRED COMPONENTS visp_core visp_io visp_vs visp_visual_features)
find_package(OpenCV REQUIRED COMPONENTS core calib3d imgproc imgcodecs videoio features2d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Warnings for our own targets only.
add_library(episervo_warnings INTERFACE)
target_compile_options(episervo_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(src)

if(EPISERVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(EPISERVO_BUILD_FUZZERS "Build the libFuzzer targets of the loaders (clang; src/scripts/ci-fuzz.sh)" OFF)
if(EPISERVO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
