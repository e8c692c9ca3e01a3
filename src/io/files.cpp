#include "episervo/io/files.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace episervo {
namespace io {

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  std::error_code ec;
  try {
    writeTextFile(temporary, text);
  } catch (const std::runtime_error&) {
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot write '" + path + "'");
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot write '" + path + "' (" + why + ")");
  }
}

std::string resolvePath(const std::string& raw, const std::string& base) {
  fs::path path(raw);
  if (path.is_relative()) path = fs::path(base) / path;
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return (ec ? path : absolute).lexically_normal().string();
}

}  // namespace io
}  // namespace episervo
