#pragma once
/// \file fuzz_harness.h
/// \brief The bodies of the fuzz targets, shared by the libFuzzer programs (clang,
/// tests/fuzz/fuzz_*.cpp) and the regression gtest of the normal build
/// (tests/fuzz/test_fuzz_regressions.cpp, run by ctest).
///
/// Each check feeds one input to a loader through its public, file-based entry
/// (loadScenario(), loadScene(); the bytes are written to a file in a private
/// temporary directory first) and checks the loader's contract:
/// - the input is either accepted or refused with io::InputError; any other
///   exception is a violation;
/// - an InputError's what() is one line (no control characters), `FILE:LINE: ...`
///   with the file the loader was given;
/// - an accepted scenario is valid and reproduces itself: resolvedScenarioYaml()
///   loads again, to the same resolved text (the README's "reproduces the run bit
///   for bit");
/// - an accepted scene holds finite coordinates, colours in [0, 1], positive
///   sizes, non-degenerate quads and existing texture files; validateSceneForEstimation()
///   accepts it or throws InputError.
/// Memory errors and undefined behaviour are the sanitizers' job.

#include <string>

namespace episervo {
namespace fuzz {

/// What one input did.
struct Result {
  bool loaded = false;    ///< accepted by the loader (a scene: also by validateSceneForEstimation())
  std::string message;    ///< the InputError's what() if refused
  std::string violation;  ///< empty unless the contract was broken (then the fuzzer aborts)
};

/// A scenario file's text.
Result checkScenario(const std::string& text);

/// A scene file's text.
Result checkScene(const std::string& text);

/// `--set` overrides separated by NUL bytes (a command-line argument cannot hold one, but
/// it can hold a newline), applied in order to a small fixed scenario.
Result checkOverrides(const std::string& text);

/// The private directory the inputs are written to (created on first use, removed at exit).
/// It holds `scene.yaml` (a valid scene, so `scene: scene.yaml` resolves) and
/// `textures/poster.png`, `textures/bricks.png` (so `image: textures/...` resolves).
const std::string& workDirectory();

}  // namespace fuzz
}  // namespace episervo
