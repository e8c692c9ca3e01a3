#include "episervo/app/run_command.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/run_folder.h"
#include "episervo/common/units.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"

namespace episervo {
namespace app {

std::string outcomeText(const sim::RunSummary& s) {
  const std::string outcome = s.outcome;
  if (outcome == "lateral_only") return "lateral_only (the paper's |x|, |phi| criterion met; depth left)";
  if (outcome == "stopped") {
    char text[96];
    std::snprintf(text, sizeof text, "stopped (%s at t = %.2f s)", s.stop_reason, s.stop_t_s);
    return text;
  }
  return outcome;
}

std::string defaultRunFolder(const std::string& name) {
  const std::string folder = folderNameFrom(name);
  if (folder.empty())
    throw ConfigError("name", "`" + name +
                                  "` makes no folder name (the default output folder "
                                  "is out/<name>, made of its "
                                  "letters, digits, '-', '_', '.', '+'); give a name "
                                  "with a letter or a digit, or --out DIR");
  return (std::filesystem::path("out") / folder).string();
}
void printWhereToLook(std::ostream& out, const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path dir(folder);
  const auto line = [&](const char* what, const std::string& name, const char* about) {
    if (fs::exists(dir / name)) out << "  " << what << (dir / name).string() << about << "\n";
  };
  line("run page: ", "index.html", "  (open it in a browser: video, time slider, plots, summary)");
  line("video:    ", "video.mp4", "");
  line("figures:  ", "plots/", "");
  line("images:   ", "images/", "");
  out << "  data:     " << (dir / "log.csv").string() << ", summary.json, config.resolved.yaml\n";
}

int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err, sim::RunSummary* summary_out,
                sim::Scenario* scenario_out) {
  return withExitStatus(err, [&]() -> int {
    io::KeyOrigins origins;
    std::vector<std::string> notes;
    const sim::Scenario scenario = io::loadScenario(options.scenario_path, options.overrides, origins, notes);
    for (const auto& note : notes) err << "episervo: warning: " << note << "\n";
    const vision::Scene scene = io::loadScenarioScene(scenario, origins, options.scenario_path);
    RunResult run;
    try {
      const std::string out_dir = options.out_dir.empty() ? defaultRunFolder(scenario.name) : options.out_dir;
      run = runToFolder(scenario, scene, out_dir, RunProducts{options.progress, true, true}, err);
    } catch (const ConfigError& e) {
      throw io::locateConfigError(e, options.scenario_path, origins);
    }
    const sim::RunSummary& s = run.summary;
    out << scenario.name << ": " << outcomeText(s) << ", final (x, z, phi) = (" << s.final_pose.x << " m, "
        << s.final_pose.z << " m, " << s.final_pose.phi * common::kRadToDeg << " deg), " << s.final_distance_m
        << " m from the target, " << s.steps << " steps in " << run.wall_time_s << " s -> " << run.folder << "\n";
    if (options.where_to_look) printWhereToLook(out, run.folder);
    if (summary_out) *summary_out = s;
    if (scenario_out) *scenario_out = scenario;
    return kExitOk;
  });
}

}  // namespace app
}  // namespace episervo
