/// \file plot_command.cpp
/// \brief `episervo plot RUN_DIR`.

#include "episervo/app/plot_command.h"

#include <filesystem>
#include <system_error>

#include "episervo/app/plots.h"
#include "episervo/io/yaml_strict.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

int plotRun(const PlotCommandOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    std::error_code ec;
    if (!fs::is_directory(options.run_dir, ec))
      throw io::InputError(options.run_dir, 0, "", "no such folder (expected a run folder, as `episervo run` writes)");
    if (!fs::is_regular_file(fs::path(options.run_dir) / "log.csv", ec))
      throw io::InputError(options.run_dir, 0, "",
                           "no log.csv (expected a run folder, as `episervo "
                           "run` writes: config.resolved.yaml, "
                           "log.csv, summary.json)");
    writeRunPlots(options.run_dir);
    out << (fs::path(options.run_dir) / "plots").string()
        << ": path, epipoles, states, inputs (.png, .svg), law_intervals.dat, "
           "heading_marks.dat\n";
    return kExitOk;
  });
}

}  // namespace app
}  // namespace episervo
