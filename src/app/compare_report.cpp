/// \file compare_report.cpp
/// \brief `episervo compare`'s statistics, findings and texts (pure functions of the rows).

#include "episervo/app/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "episervo/io/csv.h"
#include "episervo/io/yaml_strict.h"
#include "episervo/sim/run_summary.h"
#include "sweep_results.h"

namespace episervo {
namespace app {

namespace {

/// `%.3g`-like text people read: 3 significant digits, no exponent for ordinary magnitudes.
std::string num(double v) {
  char buf[64];
  const double a = std::fabs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e5))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, a >= 100 ? "%.0f" : "%.3g", v);
  return buf;
}

std::string ratio(double a, double b) { return num(a / b); }

std::string quantText(const Quantiles& q) { return q.n ? num(q.p50) + " / " + num(q.p90) : "–"; }

std::string fraction(std::size_t a, std::size_t n) { return std::to_string(a) + "/" + std::to_string(n); }

/// Compares \p value with the reference's \p ref: a factor >= \p factor either way gives a sentence.
void compareRatio(std::vector<std::string>& out, const std::string& c, const std::string& ref, double value, double r,
                  double factor, const std::string& what, const std::string& unit, double floor = 0.0) {
  const double a = std::max(value, floor), b = std::max(r, floor);
  if (!(a > 0.0) || !(b > 0.0)) return;
  const std::string floored =
      floor > 0.0 ? " (values below " + num(floor) + unit + " count as " + num(floor) + ")" : "";
  if (a >= factor * b)
    out.push_back(c + " has " + ratio(a, b) + "x the " + what + " of " + ref + " (" + num(value) + unit + " vs " +
                  num(r) + unit + ")" + (b > r ? floored : ""));
  else if (b >= factor * a)
    out.push_back(ref + " has " + ratio(b, a) + "x the " + what + " of " + c + " (" + num(r) + unit + " vs " +
                  num(value) + unit + ")" + (a > value ? floored : ""));
}

}  // namespace

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  q.n = v.size();
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  q.p50 = nearestRank(v, 50);
  q.p90 = nearestRank(v, 90);
  q.min = v.front();
  q.max = v.back();
  return q;
}

std::vector<ControllerStats> controllerStats(const std::vector<CompareRow>& rows,
                                             const std::vector<std::string>& order) {
  std::vector<ControllerStats> out;
  for (const std::string& name : order) {
    ControllerStats s;
    s.controller = name;
    std::map<std::string, std::size_t> counts;
    std::vector<double> ax, az, aphi, failed_x, path, reach, rv, rw;
    double wall = 0;
    long steps = 0;
    for (const CompareRow& r : rows) {
      if (r.controller != name) continue;
      ++s.trials;
      ++counts[r.ran ? r.outcome : "error"];
      wall += r.wall_time_s;
      if (!r.ran) continue;
      ++s.ran;
      steps += r.steps;
      if (r.success) ++s.successes;
      ax.push_back(std::fabs(r.final_x_m));
      az.push_back(std::fabs(r.final_z_m));
      aphi.push_back(std::fabs(r.final_phi_deg));
      if (!r.success) failed_x.push_back(std::fabs(r.final_x_m));
      path.push_back(r.path_length_m);
      if (r.settle_time_s >= 0) reach.push_back(r.settle_time_s);
      rv.push_back(static_cast<double>(r.reversals_v));
      rw.push_back(static_cast<double>(r.reversals_w));
      s.max_abs_v_mps = std::max(s.max_abs_v_mps, r.max_abs_v_mps);
      s.max_abs_w_radps = std::max(s.max_abs_w_radps, r.max_abs_w_radps);
      if (r.min_visible >= 0)
        s.min_visible = s.min_visible < 0 ? r.min_visible : std::min(s.min_visible, r.min_visible);
    }
    for (const char* o : sim::kOutcomes) s.outcomes.emplace_back(o, counts[o]);
    s.outcomes.emplace_back("error", counts["error"]);
    s.abs_x_m = quantiles(ax);
    s.abs_z_m = quantiles(az);
    s.abs_phi_deg = quantiles(aphi);
    s.failed_abs_x_m = quantiles(failed_x);
    s.path_length_m = quantiles(path);
    s.time_to_reach_s = quantiles(reach);
    s.reversals_v = quantiles(rv);
    s.reversals_w = quantiles(rw);
    s.us_per_step = steps > 0 ? 1e6 * wall / static_cast<double>(steps) : 0.0;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> findings(const std::vector<ControllerStats>& stats, const FindingContext& context) {
  std::vector<std::string> out;
  if (stats.empty()) return out;
  // Success.
  const auto best =
      std::max_element(stats.begin(), stats.end(),
                       [](const ControllerStats& a, const ControllerStats& b) { return a.successes < b.successes; });
  const std::string crit = context.criterion.empty() ? "" : " (" + context.criterion + ")";
  std::vector<std::string> leaders;
  std::string worse;
  for (const ControllerStats& s : stats) {
    if (s.successes == best->successes) {
      leaders.push_back(s.controller);
      continue;
    }
    worse += "; " + s.controller + " on " + fraction(s.successes, s.trials);
    if (s.failed_abs_x_m.n) {
      worse +=
          s.failed_abs_x_m.min == s.failed_abs_x_m.max
              ? " (its misses end |x| = " + num(s.failed_abs_x_m.min) + " m off)"
              : " (its misses end |x| = " + num(s.failed_abs_x_m.min) + "–" + num(s.failed_abs_x_m.max) + " m off)";
    }
    if (s.ran < s.trials) worse += " (" + std::to_string(s.trials - s.ran) + " could not run)";
  }
  std::string who;
  for (std::size_t i = 0; i < leaders.size(); ++i)
    who += (i == 0 ? "" : (i + 1 == leaders.size() ? " and " : ", ")) + leaders[i];
  if (leaders.size() == stats.size()) who = stats.size() == 1 ? leaders.front() : "every controller";
  const bool plural = leaders.size() > 1 && leaders.size() < stats.size();
  out.push_back(who + (plural ? " meet" : " meets") + " the criterion" + crit + " on " +
                fraction(best->successes, best->trials) + worse);
  // Against the reference.
  const ControllerStats& ref = stats.front();
  for (std::size_t i = 1; i < stats.size(); ++i) {
    const ControllerStats& s = stats[i];
    if (s.abs_x_m.n && ref.abs_x_m.n)
      compareRatio(out, s.controller, ref.controller, s.abs_x_m.p50, ref.abs_x_m.p50, 3.0, "p50 final |x|", " m", 1e-4);
    for (const auto& [q, r, what] : {std::make_tuple(s.reversals_w, ref.reversals_w, "p50 ω reversals"),
                                     std::make_tuple(s.reversals_v, ref.reversals_v, "p50 v reversals")}) {
      if (!q.n || !r.n || std::fabs(q.p50 - r.p50) < 5.0) continue;
      if (r.p50 == 0.0 || q.p50 == 0.0)
        out.push_back((q.p50 > r.p50 ? s.controller : ref.controller) + " has " + num(std::max(q.p50, r.p50)) + " " +
                      what + ", " + (q.p50 > r.p50 ? ref.controller : s.controller) + " none");
      else
        compareRatio(out, s.controller, ref.controller, q.p50, r.p50, 2.0, what, "");
    }
    if (s.path_length_m.n && ref.path_length_m.n)
      compareRatio(out, s.controller, ref.controller, s.path_length_m.p50, ref.path_length_m.p50, 1.25,
                   "p50 path length", " m");
    if (s.time_to_reach_s.n && ref.time_to_reach_s.n)
      compareRatio(out, s.controller, ref.controller, s.time_to_reach_s.p50, ref.time_to_reach_s.p50, 1.5,
                   "p50 time to reach", " s");
    if (s.us_per_step > 0 && ref.us_per_step > 0)
      compareRatio(out, s.controller, ref.controller, s.us_per_step, ref.us_per_step, 2.0, "time per step", " us");
  }
  for (const ControllerStats& s : stats) {
    if (s.min_visible >= 0 && s.min_visible < context.min_points)
      out.push_back(s.controller + " loses the scene: as few as " + std::to_string(s.min_visible) +
                    " landmarks in view (< epipoles.min_points = " + std::to_string(context.min_points) + ")");
  }
  return out;
}

std::vector<std::string> compareCsvColumns() {
  return {"controller",
          "trial",
          "seed",
          "x0_m",
          "z0_m",
          "phi0_deg",
          "success",
          "outcome",
          "final_x_m",
          "final_z_m",
          "final_phi_deg",
          "path_length_m",
          "time_to_reach_s",
          "max_abs_v_mps",
          "max_abs_w_radps",
          "reversals_v",
          "reversals_w",
          "min_visible",
          "steps",
          "wall_time_s",
          "error"};
}

std::string compareCsv(const std::vector<CompareRow>& rows) {
  std::string text = io::csvLine(compareCsvColumns());
  for (const CompareRow& r : rows) {
    std::vector<std::string> c = {r.controller,
                                  std::to_string(r.trial),
                                  std::to_string(r.seed),
                                  io::formatNumber(r.x0_m),
                                  io::formatNumber(r.z0_m),
                                  io::formatNumber(r.phi0_deg),
                                  r.success ? "true" : "false",
                                  r.ran ? r.outcome : ""};
    if (r.ran) {
      for (const double v : {r.final_x_m, r.final_z_m, r.final_phi_deg, r.path_length_m})
        c.push_back(io::formatNumber(v));
      c.push_back(r.settle_time_s >= 0 ? io::formatNumber(r.settle_time_s) : "");
      c.push_back(io::formatNumber(r.max_abs_v_mps));
      c.push_back(io::formatNumber(r.max_abs_w_radps));
      c.push_back(std::to_string(r.reversals_v));
      c.push_back(std::to_string(r.reversals_w));
      c.push_back(r.min_visible >= 0 ? std::to_string(r.min_visible) : "");
      c.push_back(std::to_string(r.steps));
    } else {
      c.resize(c.size() + 11);
    }
    c.push_back(io::formatNumber(r.wall_time_s));
    std::string error = r.error;
    std::replace(error.begin(), error.end(), '\n', ' ');
    c.push_back(error);
    text += io::csvLine(c);
  }
  return text;
}

std::string statsTable(const std::vector<ControllerStats>& stats) {
  std::string t =
      "| controller | success | outcomes | final \\|x\\| p50 / p90 [m] | final \\|z\\| p50 / p90 [m] | "
      "final \\|φ\\| p50 / p90 [°] | path p50 [m] | time to reach p50 [s] (reached) | max \\|v\\| [m/s] | "
      "max \\|ω\\| [rad/s] | reversals v / ω p50 | fewest landmarks in view | time per step [µs] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ControllerStats& s : stats) {
    std::string outcomes;
    for (const auto& [o, n] : s.outcomes)
      if (n) outcomes += (outcomes.empty() ? "" : ", ") + std::to_string(n) + " " + o;
    t += "| " + s.controller + " | " + fraction(s.successes, s.trials) + " | " + outcomes + " | " +
         quantText(s.abs_x_m) + " | " + quantText(s.abs_z_m) + " | " + quantText(s.abs_phi_deg) + " | " +
         (s.path_length_m.n ? num(s.path_length_m.p50) : "–") + " | " +
         (s.time_to_reach_s.n ? num(s.time_to_reach_s.p50) + " (" + fraction(s.time_to_reach_s.n, s.trials) + ")"
                              : "– (0/" + std::to_string(s.trials) + ")") +
         " | " + num(s.max_abs_v_mps) + " | " + num(s.max_abs_w_radps) + " | " +
         (s.reversals_v.n ? num(s.reversals_v.p50) + " / " + num(s.reversals_w.p50) : "–") + " | " +
         (s.min_visible >= 0 ? std::to_string(s.min_visible) : "–") + " | " + num(s.us_per_step) + " |\n";
  }
  return t;
}

std::string compareJson(const std::string& name, const std::vector<ControllerStats>& stats,
                        const std::vector<std::string>& found) {
  using Json = nlohmann::ordered_json;
  const auto q = [](const Quantiles& v) -> Json {
    if (!v.n) return nullptr;
    return Json{{"n", v.n}, {"p50", v.p50}, {"p90", v.p90}, {"min", v.min}, {"max", v.max}};
  };
  Json j;
  j["comparison"] = name;
  j["percentiles"] = "nearest rank";
  j["controllers"] = Json::array();
  for (const ControllerStats& s : stats) {
    Json c;
    c["controller"] = s.controller;
    c["trials"] = s.trials;
    c["ran"] = s.ran;
    c["successes"] = s.successes;
    Json outcomes = Json::object();
    for (const auto& [o, n] : s.outcomes) outcomes[o] = n;
    c["outcomes"] = outcomes;
    c["abs_final_x_m"] = q(s.abs_x_m);
    c["abs_final_z_m"] = q(s.abs_z_m);
    c["abs_final_phi_deg"] = q(s.abs_phi_deg);
    c["path_length_m"] = q(s.path_length_m);
    c["time_to_reach_s"] = q(s.time_to_reach_s);
    c["reversals_v"] = q(s.reversals_v);
    c["reversals_w"] = q(s.reversals_w);
    c["max_abs_v_mps"] = s.max_abs_v_mps;
    c["max_abs_w_radps"] = s.max_abs_w_radps;
    c["min_visible"] = s.min_visible >= 0 ? Json(s.min_visible) : Json(nullptr);
    c["us_per_step"] = s.us_per_step;
    j["controllers"].push_back(c);
  }
  j["findings"] = found;
  return j.dump(2) + "\n";
}

}  // namespace app
}  // namespace episervo
