#pragma once
/// \file csv.h
/// \brief CSV cells and lines (RFC 4180 quoting), and reading the complete lines of a file.

#include <string>
#include <vector>

namespace episervo {
namespace io {

/// \p text as one CSV cell: quoted (with `"` doubled) when it holds a comma, a quote or a line break.
std::string csvCell(const std::string& text);

/// The cells as one CSV line, with its newline.
std::string csvLine(const std::vector<std::string>& cells);

/// Splits one CSV line (without its newline; a trailing `\r` is dropped) into \p cells.
/// Returns false if a quote is not closed.
bool parseCsvLine(const std::string& line, std::vector<std::string>& cells);

/// The complete lines of the file \p path, without their newlines: a last line without its
/// newline (cut by an interruption) is dropped. Returns false if the file cannot be read.
bool readCompleteLines(const std::string& path, std::vector<std::string>& lines);

}  // namespace io
}  // namespace episervo
