#pragma once
/// \file summary_json.h
/// \brief summary.json: a run's statistics (README, "summary.json keys").

#include <string>

#include "episervo/sim/run_summary.h"

namespace episervo {
namespace io {

/// summary.json: the RunSummary plus the wall time of the run [s] (and the real-time factor).
std::string summaryJson(const sim::RunSummary& s, double wall_time_s);

}  // namespace io
}  // namespace episervo
