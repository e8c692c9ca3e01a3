// The episervo executable under test (EPISERVO_BINARY, tests/CMakeLists.txt), run through the
// shell for the integration tests: test_cli.cpp, test_plots.cpp, test_sweep.cpp, test_reproduce.cpp.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace episervo::test {

struct Result {
  int status = -1;     ///< exit status; -1: not started, or ended by a signal
  std::string output;  ///< stdout + stderr
};

/// Runs `[ENV] episervo ARGS 2>&1` through the shell (popen): \p args and \p env are shell text
/// (ENV as `NAME=VALUE ...` assignments for the one command).
inline Result runEpiservo(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(EPISERVO_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.output.append(buf, n);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace episervo::test
