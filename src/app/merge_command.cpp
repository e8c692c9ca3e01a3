/// \file merge_command.cpp
/// \brief `episervo merge`: the shards of one sweep combined into what one unsharded run writes.

#include "episervo/app/merge_command.h"

#include <filesystem>
#include <map>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/io/files.h"
#include "sweep_results.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

/// The definition and the rows of every input; they must be of one sweep and agree.
void collectRows(const std::vector<std::string>& inputs, io::SweepDefinition& sweep, Rows& rows) {
  SweepDirInfo first;
  std::string first_dir;
  std::map<std::uint64_t, std::string> origin;
  for (const auto& input : inputs) {
    SweepDirInfo info;
    if (!readSweepFile(input, info)) {
      throw io::InputError(input, 0, "", "not a sweep output directory (no " + std::string(kSweepJson) + ")");
    }
    if (first_dir.empty()) {
      first = info;
      first_dir = input;
      sweep = definitionFromJson(info.definition, (fs::path(input) / kSweepJson).string());
    } else if (info.definition.dump() != first.definition.dump()) {
      throw io::InputError(input, 0, "", "holds another sweep than '" + first_dir + "' (sweep.json differs)");
    }
    Rows these;
    readRows(input, sweepColumns(sweep), these);
    for (auto& [id, row] : these) {
      if (id >= sweep.trials)
        throw io::InputError(input, 0, "", "trial " + std::to_string(id) + " is not in the sweep");
      const auto it = rows.find(id);
      if (it == rows.end()) {
        rows[id] = std::move(row);
        origin[id] = input;
      } else if (it->second.cells != row.cells) {
        throw io::InputError(input, 0, "",
                             "trial " + std::to_string(id) + " differs from its row in '" + origin[id] + "'");
      }
    }
  }
}

void requireAllTrials(const io::SweepDefinition& sweep, const Rows& rows) {
  if (rows.size() != sweep.trials) {
    std::string missing;
    std::uint64_t count = 0;
    for (std::uint64_t k = 0; k < sweep.trials; ++k) {
      if (rows.count(k)) continue;
      if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    }
    if (count > 10) missing += ", ...";
    throw io::InputError("merge", 0, "",
                         std::to_string(count) + " of " + std::to_string(sweep.trials) + " trials are missing (" +
                             missing + "); merge every shard, finished");
  }
}

}  // namespace

int mergeSweeps(const MergeOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    if (options.inputs.empty()) throw io::InputError("merge", 0, "", "expected at least one sweep output directory");
    if (options.out_dir.empty()) throw io::InputError("--out", 0, "", "expected --out DIR");
    io::SweepDefinition sweep;
    Rows rows;
    collectRows(options.inputs, sweep, rows);
    requireAllTrials(sweep, rows);
    AtomicOutputDir dir(options.out_dir, "merge");
    const SweepShard whole;
    io::writeTextFile(dir.file(kSweepJson), sweepFileText(sweep, whole));
    writeResults(dir.tempPath(), sweep, whole, rows);
    dir.commit();
    const std::uint64_t successes = countSuccesses(sweep, rows);
    out << sweep.name << ": merged " << options.inputs.size() << " directories, " << rows.size() << " trials, "
        << successes << " succeeded (" << percentText(successes, rows.size()) << "; " << outcomesText(sweep, rows)
        << ") -> " << dir.finalPath() << "\n";
    return kExitOk;
  });
}

}  // namespace app
}  // namespace episervo
