#include "episervo/app/atomic_output_dir.h"

#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>

#include "episervo/io/yaml_strict.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {
std::string randomSuffix() {
  std::random_device rd;
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 8; ++i) s += digits[rd() % 36];
  return s;
}
}  // namespace

AtomicOutputDir::AtomicOutputDir(std::string final_dir) : final_(std::move(final_dir)) {
  using io::InputError;
  std::error_code ec;
  fs::path final_path = fs::absolute(fs::path(final_)).lexically_normal();
  if (final_path.filename().empty()) final_path = final_path.parent_path();
  final_ = final_path.string();
  if (fs::exists(final_path, ec) && !fs::is_directory(final_path, ec))
    throw InputError("--out", 0, "--out", "'" + final_ + "' exists and is not a directory");
  fs::create_directories(final_path.parent_path(), ec);
  if (ec)
    throw InputError("--out", 0, "--out", "cannot create '" + final_path.parent_path().string() + "': " + ec.message());
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path candidate = final_path.string() + ".tmp-" + randomSuffix();
    if (fs::create_directory(candidate, ec)) {
      temp_ = candidate.string();
      return;
    }
    if (ec)
      throw InputError("--out", 0, "--out",
                       "cannot write in '" + final_path.parent_path().string() + "': " + ec.message());
  }
  throw InputError("--out", 0, "--out", "cannot create a temporary directory beside '" + final_ + "'");
}

AtomicOutputDir::~AtomicOutputDir() {
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

std::string AtomicOutputDir::file(const std::string& name) const { return (fs::path(temp_) / name).string(); }

void AtomicOutputDir::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_, ec)) {
    old = final_ + ".old-" + randomSuffix();
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error("cannot replace '" + final_ + "': " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error("cannot move '" + temp_ + "' to '" + final_ + "': " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace app
}  // namespace episervo
