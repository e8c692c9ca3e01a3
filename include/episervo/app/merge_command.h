#pragma once
/// \file merge_command.h
/// \brief `episervo merge`: the shards of one sweep (app/sweep_command.h) combined.

#include <ostream>
#include <string>
#include <vector>

#include "episervo/app/exit_status.h"

namespace episervo {
namespace app {

struct MergeOptions {
  std::vector<std::string> inputs;  ///< shard output directories
  std::string out_dir;              ///< `--out`
};

/// Combines shard directories of one sweep into the trials.csv, summary.json (and timing.csv,
/// sweep.json) that one unsharded run writes. Rows present in several inputs must be equal.
/// Exit 2 if the inputs are of different sweeps or a trial is missing.
int mergeSweeps(const MergeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
}  // namespace episervo
