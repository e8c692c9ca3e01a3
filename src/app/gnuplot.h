#pragma once
/// \file gnuplot.h
/// \brief Running gnuplot on a script with settings, and gnuplot's literals (app/plots.h).

#include <string>
#include <vector>

#include "episervo/app/plots.h"

namespace episervo {
namespace app {

/// \p v as a gnuplot float literal (NaN; infinities as +-1e308; never an integer literal).
std::string gpNumber(double v);

/// A gnuplot single-quoted string literal ('' stands for ').
std::string gpString(const std::string& s);

/// Runs `gnuplot -e "SETTINGS" SCRIPT` (settings: `name=value`), its output to \p log_path.
/// \throws std::runtime_error naming gnuplot when it cannot start or fails, or when one of the
///         \p expected files is missing or empty afterwards; the log is removed when all went well.
void runGnuplot(const PlotOptions& o, const std::string& script, const std::vector<std::string>& settings,
                const std::string& log_path, const std::vector<std::string>& expected);

}  // namespace app
}  // namespace episervo
