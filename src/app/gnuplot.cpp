/// \file gnuplot.cpp
/// \brief Spawning gnuplot (posix_spawnp), its literals, checking what it wrote.

#include "gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

std::string gnuplotExecutable(const PlotOptions& o) {
  if (!o.gnuplot.empty()) return o.gnuplot;
  if (const char* env = std::getenv("EPISERVO_GNUPLOT"); env && *env) return env;
  return "gnuplot";
}

std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().string();
}

std::string tail(const std::string& path, std::size_t max_lines) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  std::string out;
  const std::size_t start = lines.size() > max_lines ? lines.size() - max_lines : 0;
  for (std::size_t i = start; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

/// Spawns gnuplot with `-e settings script`, its output to `log_path`; returns its exit status,
/// or throws when it cannot be started at all.
int spawnGnuplot(const PlotOptions& o, const std::vector<std::string>& args, const std::string& log_path) {
  const std::string exe = gnuplotExecutable(o);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> argv_s;
  argv_s.push_back(exe);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    if (rc == ENOENT)
      throw std::runtime_error("plots: gnuplot not found ('" + exe +
                               "' is not on PATH); install gnuplot (Debian: apt-get install gnuplot-nox) "
                               "or set EPISERVO_GNUPLOT");
    throw std::runtime_error("plots: cannot start gnuplot ('" + exe + "'): " + std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("plots: waiting for gnuplot: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string gpNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "1e308" : "-1e308";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  // gnuplot does integer division on integer literals: keep every number a float.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string gpString(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

void runGnuplot(const PlotOptions& o, const std::string& script, const std::vector<std::string>& settings,
                const std::string& log_path, const std::vector<std::string>& expected) {
  std::string e;
  for (const std::string& s : settings) e += s + "; ";
  const int status = spawnGnuplot(o, {"-e", e, script}, log_path);
  std::error_code ec;
  if (status != 0) {
    std::string msg = "plots: gnuplot failed (exit status " + std::to_string(status) + ") on '" + script + "'";
    const std::string t = tail(log_path, 4);
    if (!t.empty()) msg += ": " + t;
    throw std::runtime_error(msg);
  }
  for (const std::string& f : expected) {
    if (!fs::exists(f, ec) || fs::file_size(f, ec) == 0) {
      std::string msg = "plots: gnuplot did not write '" + f + "'";
      const std::string t = tail(log_path, 4);
      if (!t.empty()) msg += ": " + t;
      throw std::runtime_error(msg);
    }
  }
  fs::remove(log_path, ec);
}

std::string findPlotScript(const std::string& name, const PlotOptions& options) {
  std::vector<fs::path> candidates;
  if (!options.script_dir.empty()) {
    candidates.push_back(fs::path(options.script_dir) / name);
  } else {
    if (const char* env = std::getenv("EPISERVO_SCRIPT_DIR"); env && *env) candidates.push_back(fs::path(env) / name);
    const std::string exe_dir = executableDir();
    if (!exe_dir.empty()) {
      candidates.push_back(fs::path(exe_dir) / name);
      candidates.push_back(fs::path(exe_dir) / "scripts" / name);
      candidates.push_back(fs::path(exe_dir) / ".." / "share" / "episervo" / "scripts" / name);
    }
#ifdef EPISERVO_PLOT_SCRIPT_DIR
    candidates.push_back(fs::path(EPISERVO_PLOT_SCRIPT_DIR) / name);
#endif
  }
  std::error_code ec;
  std::string looked;
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw std::runtime_error("plots: cannot find the gnuplot script '" + name + "' (looked at: " + looked +
                           "); set EPISERVO_SCRIPT_DIR to the directory holding it (src/scripts/ of the sources)");
}

bool gnuplotAvailable(const PlotOptions& options) {
  const std::string exe = gnuplotExecutable(options);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::string a0 = exe, a1 = "--version";
  char* argv[] = {a0.data(), a1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace app
}  // namespace episervo
