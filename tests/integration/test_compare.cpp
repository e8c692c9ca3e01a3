// `episervo compare` end to end through the executable (issue 18): a tiny comparison (2 controllers,
// 2 short analytic trials) writes compare.md, compare.csv, compare.json, the figures (non-empty
// PNGs) and the runs; every controller gets the same trials and seeds; bad input exits 2 with the
// file, line and key and writes nothing; a folder holding a file episervo did not write is refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "read_file.h"
#include "run_episervo.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

using episervo::test::readFile;
using episervo::test::runEpiservo;

class CompareCommand : public episervo::test::ScratchDirTest {
 protected:
  CompareCommand() : ScratchDirTest("episervo-compare-") {}
};

/// Two starts, 4 simulated seconds at 20 ms, analytic epipoles: the SMC and the PBVS.
const std::string kTiny = "name: tiny\nbase: " + std::string(EPISERVO_SOURCE_DIR) +
                          "/config/scenarios/analytic.yaml\n"
                          "starts: [[-1, -4, -10], [1.5, -5, 5]]\n"
                          "seed: 3\n"
                          "set: {sim.duration_s: 4, sim.dt_s: 0.02}\n"
                          "success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}\n"
                          "controllers:\n"
                          "  - {name: smc, type: epipolar_smc}\n"
                          "  - {name: pbvs_fast, type: pbvs, set: {controller.pbvs_k_rho: 0.4}}\n";

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

bool isPng(const fs::path& p) {
  const std::string bytes = readFile(p);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST_F(CompareCommand, TinyComparisonWritesTheReportTableAndFigures) {
  const std::string file = write("tiny.yaml", kTiny);
  const fs::path out = dir_ / "out";
  const auto r = runEpiservo("compare " + file + " -j 2 --no-progress --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tiny: 2 controllers x 2 trials"), std::string::npos) << r.output;

  // compare.csv: one row per controller x trial, the same seed for both controllers of a trial.
  const auto rows = csvRows(readFile(out / "compare.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string>& h = rows[0];
  const auto col = [&](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return static_cast<std::size_t>(it - h.begin());
  };
  std::map<std::string, std::string> seed_of_trial;
  std::map<std::string, int> per_controller;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row.size(), h.size()) << i;
    ++per_controller[row[col("controller")]];
    const std::string trial = row[col("trial")];
    if (seed_of_trial.count(trial)) EXPECT_EQ(seed_of_trial[trial], row[col("seed")]);
    seed_of_trial[trial] = row[col("seed")];
    EXPECT_EQ(row[col("x0_m")], trial == "0" ? "-1" : "1.5");
    EXPECT_EQ(row[col("error")], "");
    EXPECT_GT(std::stod(row[col("steps")]), 150);  // 4 s at 20 ms
    const double path = std::stod(row[col("path_length_m")]);
    EXPECT_GT(path, 0.0);
    EXPECT_LE(path, 1.2 * 4.0 + 1e-9);  // robot.max_v_mps x the duration
    EXPECT_FALSE(row[col("outcome")].empty());
  }
  EXPECT_EQ(per_controller["smc"], 2);
  EXPECT_EQ(per_controller["pbvs_fast"], 2);
  EXPECT_NE(seed_of_trial["0"], seed_of_trial["1"]);

  // compare.md: the table's rows, the findings, the per-start table, the figures embedded.
  const std::string md = readFile(out / "compare.md");
  EXPECT_NE(md.find("\n| smc | "), std::string::npos) << md;
  EXPECT_NE(md.find("\n| pbvs_fast | "), std::string::npos) << md;
  EXPECT_NE(md.find("## Findings\n\n- "), std::string::npos) << md;
  EXPECT_NE(md.find("the criterion (|x| <= 0.02 m, |phi| <= 1 deg) on "), std::string::npos) << md;
  EXPECT_NE(md.find("| 1: (1.5, -5, 5°) |"), std::string::npos) << md;
  EXPECT_NE(md.find("controller.pbvs_k_rho=0.4"), std::string::npos) << md;
  for (const char* f : {"final_x_cdf.png", "start_0_paths.png", "start_1_paths.png", "start_0_epipoles.png"}) {
    EXPECT_TRUE(isPng(out / "figures" / f)) << f;
    EXPECT_NE(md.find(std::string("(figures/") + f + ")"), std::string::npos) << f;
  }
  // compare.json agrees with the csv.
  const auto j = nlohmann::json::parse(readFile(out / "compare.json"));
  ASSERT_EQ(j["controllers"].size(), 2u);
  EXPECT_EQ(j["controllers"][1]["controller"], "pbvs_fast");
  EXPECT_EQ(j["controllers"][1]["trials"], 2);
  EXPECT_FALSE(j["findings"].empty());
  // The runs behind the paths.
  EXPECT_TRUE(fs::exists(out / "runs" / "pbvs_fast" / "trial-001" / "log.csv"));

  // Again into the same folder: its own output is replaced.
  const auto again = runEpiservo("compare " + file + " -j 1 --no-progress --out " + out.string());
  EXPECT_EQ(again.status, 0) << again.output;
  // A file episervo did not write: refused, exit 2, the file kept.
  std::ofstream(out / "notes.txt") << "mine";
  const auto refused = runEpiservo("compare " + file + " --no-progress --out " + out.string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_EQ(readFile(out / "notes.txt"), "mine");
}

TEST_F(CompareCommand, BadInputExitsTwoNamingTheKeyAndWritesNothing) {
  std::string text = kTiny;
  text.replace(text.find("pbvs_k_rho"), 10, "pbvs_k_rh");
  const std::string file = write("bad.yaml", text);
  const fs::path out = dir_ / "bad_out";
  const auto r = runEpiservo("compare " + file + " --no-progress --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(file + ":9: controllers[1].set.controller.pbvs_k_rh: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A --set for every controller is checked too.
  const auto s =
      runEpiservo("compare " + write("tiny.yaml", kTiny) + " --no-progress --set sim.dt_s=-1 --out " + out.string());
  EXPECT_EQ(s.status, 2) << s.output;
  EXPECT_NE(s.output.find("--set sim.dt_s=-1"), std::string::npos) << s.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
