/// \file fuzz_scenario.cpp
/// \brief libFuzzer target: a scenario file's text (io::loadScenario).
/// Built by tests/fuzz/CMakeLists.txt (EPISERVO_BUILD_FUZZERS=ON, clang); run by src/scripts/ci-fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const episervo::fuzz::Result result =
      episervo::fuzz::checkScenario(std::string(reinterpret_cast<const char*>(data), size));
  if (!result.violation.empty()) {
    std::fprintf(stderr, "fuzz_scenario: contract violation: %s\n", result.violation.c_str());
    std::abort();
  }
  return 0;
}
