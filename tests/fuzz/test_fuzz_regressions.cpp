// Replays the fuzz inputs in the normal (gcc) build, with the same checks as the fuzzers
// (fuzz_harness.h): no exception but InputError, one-line located messages, round trips.
// - tests/fuzz/regressions/<target>/: inputs that once crashed, hung or broke the contract;
//   each must now be refused with an InputError (unless its name starts with `ok-`: then it
//   must load). A sidecar `<name>.expect` holds a fragment the message must contain.
//   One test per file.
// - tests/fuzz/corpus/<target>/: the seed corpora, accepted or refused; one test per target.
// Compiled into episervo_bad_inputs_tests (tests/integration/CMakeLists.txt).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_harness.h"

namespace {

namespace fs = std::filesystem;
namespace fuzz = episervo::fuzz;

const fs::path kFuzzDir = fs::path(EPISERVO_SOURCE_DIR) / "tests" / "fuzz";

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fuzz::Result check(const std::string& target, const std::string& bytes) {
  if (target == "scenario") return fuzz::checkScenario(bytes);
  if (target == "scene") return fuzz::checkScene(bytes);
  return fuzz::checkOverrides(bytes);
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Regression {
  std::string target;
  fs::path path;
};

std::ostream& operator<<(std::ostream& out, const Regression& r) { return out << r.target << "/" << r.path.filename().string(); }

std::vector<Regression> regressions() {
  std::vector<Regression> all;
  for (const char* target : {"scenario", "scene", "set"}) {
    for (const auto& path : filesIn(kFuzzDir / "regressions" / target)) {
      if (path.extension() != ".expect") all.push_back({target, path});
    }
  }
  return all;
}

class FuzzRegression : public testing::TestWithParam<Regression> {};

TEST_P(FuzzRegression, IsRefusedCleanly) {
  const Regression& r = GetParam();
  const fuzz::Result result = check(r.target, readBytes(r.path));
  EXPECT_EQ(result.violation, "");
  if (r.path.filename().string().rfind("ok-", 0) == 0) {
    EXPECT_TRUE(result.loaded) << result.message;
  } else {
    EXPECT_FALSE(result.loaded) << "a regression input is bad input: it must be refused";
    EXPECT_NE(result.message, "");
  }
  fs::path expect = r.path;
  expect += ".expect";
  if (fs::exists(expect)) {
    std::string fragment = readBytes(expect);
    while (!fragment.empty() && (fragment.back() == '\n' || fragment.back() == '\r')) fragment.pop_back();
    EXPECT_NE(result.message.find(fragment), std::string::npos) << result.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, testing::ValuesIn(regressions()),
                         [](const testing::TestParamInfo<Regression>& info) {
                           std::string name = info.param.target + "_" + info.param.path.filename().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

class FuzzCorpus : public testing::TestWithParam<std::string> {};

TEST_P(FuzzCorpus, EverySeedKeepsTheContract) {
  const std::string target = GetParam();
  const auto files = filesIn(kFuzzDir / "corpus" / target);
  EXPECT_GE(files.size(), 20u) << "seed corpus missing: run tests/fuzz/make-corpus.sh";
  int loaded = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const fuzz::Result result = check(target, readBytes(path));
    EXPECT_EQ(result.violation, "");
    loaded += result.loaded ? 1 : 0;
  }
  // Both sides of the loader are seeded: some seeds load, some are refused.
  EXPECT_GT(loaded, 0);
  EXPECT_LT(loaded, static_cast<int>(files.size()));
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, testing::Values("scenario", "scene", "set"));

}  // namespace
