#pragma once
/// \file files.h
/// \brief Text files written whole, or atomically (a temporary file renamed into place), and
///        paths given relative to a file.

#include <string>

namespace episervo {
namespace io {

/// Writes \p text to \p path (created or truncated). \throws std::runtime_error if it cannot.
void writeTextFile(const std::string& path, const std::string& text);

/// Writes \p text to `path.tmp`, then renames it to \p path: a reader sees the old file or the
/// new one, never a part. \throws std::runtime_error (naming \p path) if it cannot; the
/// temporary file is then removed.
void writeTextFileAtomically(const std::string& path, const std::string& text);

/// \p raw made absolute against the directory \p base when relative, lexically normal.
std::string resolvePath(const std::string& raw, const std::string& base);

}  // namespace io
}  // namespace episervo
