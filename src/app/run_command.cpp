#include "episervo/app/run_command.h"

#include <filesystem>

#include "episervo/app/run_folder.h"
#include "episervo/common/units.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"

namespace episervo {
namespace app {

int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err, sim::RunSummary* summary_out,
                sim::Scenario* scenario_out) {
  return withExitStatus(err, [&]() -> int {
    io::KeyOrigins origins;
    const sim::Scenario scenario = io::loadScenario(options.scenario_path, options.overrides, origins);
    const vision::Scene scene = io::loadScenarioScene(scenario, origins, options.scenario_path);
    const std::string out_dir =
        options.out_dir.empty() ? (std::filesystem::path("out") / scenario.name).string() : options.out_dir;
    RunResult run;
    try {
      run = runToFolder(scenario, scene, out_dir, RunProducts{options.progress, true, true}, err);
    } catch (const ConfigError& e) {
      throw io::locateConfigError(e, options.scenario_path, origins);
    }
    const sim::RunSummary& s = run.summary;
    out << scenario.name << ": " << (s.converged ? "converged" : "did not converge") << ", final (x, z, phi) = ("
        << s.final_pose.x << " m, " << s.final_pose.z << " m, " << s.final_pose.phi * common::kRadToDeg << " deg), "
        << s.steps << " steps in " << run.wall_time_s << " s -> " << run.folder << "\n";
    if (summary_out) *summary_out = s;
    if (scenario_out) *scenario_out = scenario;
    return kExitOk;
  });
}

}  // namespace app
}  // namespace episervo
