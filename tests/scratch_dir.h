#pragma once
// A test fixture with a fresh, empty folder of its own, for the tests that write files or run episervo.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace episervo::test {

/// Each test gets dir_ = <the system's temporary directory>/<prefix><pid>_<test name>, emptied before the test and
/// removed after it (kept for inspection when \p keep_on_failure and the test failed).
class ScratchDirTest : public ::testing::Test {
 protected:
  explicit ScratchDirTest(std::string prefix, bool keep_on_failure = false)
      : prefix_(std::move(prefix)), keep_on_failure_(keep_on_failure) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!(keep_on_failure_ && HasFailure())) std::filesystem::remove_all(dir_);
  }
  /// Writes \p text to dir_ / \p name; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;

 private:
  std::string prefix_;
  bool keep_on_failure_;
};

}  // namespace episervo::test
