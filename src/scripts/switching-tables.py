#!/usr/bin/env python3
"""The tables of README "Smooth switching, measured" (issue 13), measured with the episervo binary.

usage: switching-tables.py EPISERVO [--jobs J] [--save RESULTS.json] [--write README.md]
       switching-tables.py --from RESULTS.json [--write README.md]

Runs, under `nice -n 10`, J cases at a time (default 2) in a temporary folder it creates and removes:
  1. the ten starts (Fig. 2 a-c, Fig. 4 a-b and five over the sweep's range) on
     config/scenarios/analytic.yaml (the defaults: FOV-aware references, layer margin 3) with
     `robot.initial_pose`, `sim.dt_s` 0.01 and 1/30, `controller.switching` sign, saturation,
     super_twisting (60 `episervo run`);
  2. config/sweeps/poses_analytic.yaml (10 ms) and poses_analytic_30hz.yaml (1/30 s), each with
     `controller.switching` added to its `set:` (6 `episervo sweep`, 200 poses each);
  3. config/scenarios/fig2_{a,b,c}.yaml with estimated epipoles, no noise, `camera.rate_hz` 30,
     `sim.dt_s` 0.01, on the room (scenes/default.yaml) and the cloud (scenes/cloud.yaml), the three
     switchings (18 runs);
  4. config/scenarios/fig6_noise_cloud.yaml (sigma = 1 px), `sim.seed` 1..10, on the cloud (its scene) and
     the room, sign and saturation (40 runs);
  5. config/scenarios/small_robot.yaml at the ten starts, both periods (20 runs), and the file itself
     with `controller.switching=sign` (1 run).
Prints the Markdown tables (the columns below) and the numbers of the section's prose they do not
show; --save keeps the numbers read from the runs (a small JSON; --from prints from it, no run);
--write FILE replaces, between `<!-- switching:begin -->` and `<!-- switching:end -->` in FILE, the
k-th table (lines starting with "|") with the k-th generated one; the prose around them stays.

How each column is computed (summary.json, log.csv and trials.csv as the README defines them):
- final x, z, phi: summary.json `final`; MSE xi_c, xi_t: `mse_xi_c_px2`, `mse_xi_t_px2` (t <= T);
  reversals and total variation: `reversals_v`, `reversals_w`, `total_variation_*` (what the robot
  did, dead zone 1e-3); max z: `max_z_m` (> 0: the target's plane was passed).
- converged: |final x| <= 1 cm and |final phi| <= 0.5 deg (the sweeps' `success`, trials.csv
  `converged`); "converged from t": summary.json `settle_time_s`, the first time from which
  |x| <= sim.converged_x_m (1 cm) and |phi| <= sim.converged_phi_deg (0.5 deg) hold to the end
  (the defaults; "-" when they do not hold at the last row); its median is over the runs that settle.
- last 20 s: the log.csv rows with t_s >= duration - 20 s: reversals of `w_radps` (the README's rule),
  max |phi_rad|; the lag-1 autocorrelation of phi about its mean over the rows with `frame` = 1
  (the camera frames; nan when phi does not vary there, e.g. after the servo stopped).
- sweeps: success = trials.csv `converged`; |x| p50 / p90 / max: the sweep's summary.json
  percentiles (nearest rank); "starts above 20 reversals": trials with reversals_v or reversals_w > 20.
- runs ending in `stop`: summary.json `stop` not null.
Exit status 0, 1 if a run failed, 2 for bad arguments.
"""
import concurrent.futures
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCENARIOS = os.path.join(ROOT, "config", "scenarios")
BEGIN, END = "<!-- switching:begin -->", "<!-- switching:end -->"
STARTS = [("fig2_a", -3, -8, -30), ("fig2_b", -4, -14, 0), ("fig2_c", 7, -18, 9),
          ("fig4_a", -5, -12, -22.619864948040426), ("fig4_b", 4, -16, 14.036243467926479),
          ("far_turned", 4.7, -24.4, -29.8), ("fig6_start", -7, -20, -12), ("near_axis", -2, -25, -5),
          ("near_wide", 6, -7, 25), ("wide_away", -8, -12, 30)]
PERIODS = [("10 ms", "0.01"), ("1/30 s", "0.0333333333333333")]
SWITCHINGS = ["sign", "saturation", "super_twisting"]
SCENES = [("room", os.path.join(ROOT, "scenes", "default.yaml")), ("cloud", os.path.join(ROOT, "scenes", "cloud.yaml"))]
SEEDS = range(1, 11)
BOUND_X, BOUND_PHI = 0.01, 0.5


def reversals(values, dead=1e-3):
    """Sign reversals of a sequence outside the dead zone |u| <= dead (README, summary.json)."""
    count, last = 0, 0
    for u in values:
        if abs(u) <= dead:
            continue
        s = 1 if u > 0 else -1
        count += last != 0 and s != last
        last = s
    return count


def lag1(x):
    """Lag-1 autocorrelation of the fluctuation of x about its mean (nan if it does not vary)."""
    if len(x) < 3:
        return float("nan")
    mean = sum(x) / len(x)
    den = sum((v - mean) ** 2 for v in x)
    num = sum((x[i] - mean) * (x[i + 1] - mean) for i in range(len(x) - 1))
    return num / den if den > 1e-18 else float("nan")


def run(binary, tmp, key, scenario, sets):
    """One `episervo run`; returns its summary.json and the last-20-s statistics of its log.csv."""
    out = os.path.join(tmp, key)
    cmd = ["nice", "-n", "10", binary, "run", scenario, "--out", out, "--no-progress"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    late = s["simulated_time_s"] - 20.0 - 1e-9
    w, phi, frame_phi, arrival = [], [], [], None
    with open(os.path.join(out, "log.csv")) as f:
        for r in csv.DictReader(f):
            t = float(r["t_s"])
            if arrival is None and r["law"] == "terminal":
                arrival = t
            if t >= late:
                w.append(float(r["w_radps"]))
                phi.append(math.degrees(float(r["phi_rad"])))
                if r["frame"] == "1":
                    frame_phi.append(phi[-1])
    shutil.rmtree(out)  # 5-10 MB of log each: keep only what the tables need
    s["late"] = {"reversals_w": reversals(w), "max_abs_phi_deg": max(abs(p) for p in phi), "lag1": lag1(frame_phi)}
    s["arrival_s"] = arrival
    return s


def sweep(binary, tmp, jobs, name, switching):
    """One 200-pose sweep file with controller.switching added to its set:; trials.csv and summary.json."""
    with open(os.path.join(ROOT, "config", "sweeps", name + ".yaml")) as f:
        text = f.read()
    text = text.replace("base: ../scenarios/", "base: " + SCENARIOS + "/")
    text = text.replace("\nset:\n", "\nset:\n  controller.switching: %s\n" % switching)
    path = os.path.join(tmp, "%s_%s.yaml" % (name, switching))
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(tmp, "%s_%s" % (name, switching))
    subprocess.run(["nice", "-n", "10", binary, "sweep", path, "--out", out, "--jobs", str(jobs), "--no-progress"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    shutil.rmtree(out)
    return rows, summary


def cases():
    """(key, scenario file, --set list) of every single run."""
    c = []
    default = os.path.join(SCENARIOS, "analytic.yaml")
    small = os.path.join(SCENARIOS, "small_robot.yaml")
    for name, x, z, phi in STARTS:
        pose = "robot.initial_pose=[%r,%r,%r]" % (x, z, phi)
        for period, dt in PERIODS:
            for sw in SWITCHINGS:
                c.append((("ten", name, period, sw), default,
                          [pose, "sim.dt_s=" + dt, "controller.switching=" + sw]))
            c.append((("small", name, period), small, [pose, "sim.dt_s=" + dt]))
    c.append((("small_sign",), small, ["controller.switching=sign"]))
    for scene, path in SCENES:
        for name in ("fig2_a", "fig2_b", "fig2_c"):
            for sw in SWITCHINGS:
                c.append((("est", name, scene, sw), os.path.join(SCENARIOS, name + ".yaml"),
                          ["controller.switching=" + sw, "epipoles.source=estimated", "camera.rate_hz=30",
                           "sim.dt_s=0.01", "scene=" + path]))
        for sw in ("sign", "saturation"):
            for seed in SEEDS:
                sets = ["controller.switching=" + sw, "sim.seed=%d" % seed]
                if scene == "room":
                    sets.append("scene=" + path)
                c.append((("noise", scene, sw, seed), os.path.join(SCENARIOS, "fig6_noise_cloud.yaml"), sets))
    return c


def g3(v):
    return "%.3g" % v


def settle(s):
    t = s["settle_time_s"]
    return "%.1f" % t if t is not None and t >= 0 else "-"


def median_or_nan(values):
    finite = [v for v in values if not math.isnan(v)]
    return statistics.median(finite) if finite else float("nan")


def converged(s):
    return abs(s["final"]["x_m"]) <= BOUND_X and abs(s["final"]["phi_deg"]) <= BOUND_PHI


def tables(r, sweeps):
    """The Markdown of the section's tables, from the run results r and the sweeps."""
    out = [[]]

    def p(line):
        if line.startswith("|"):
            out[-1].append(line)
        elif out[-1]:
            out.append([])

    p("| switching | period | worst \\|x\\| [mm] | worst \\|φ\\| [deg] | converged (of 10) | max z [m] | "
      "MSE ξ_c median [px²] | reversals v max / median | reversals ω max / median | TV v median [m/s] | "
      "converged from t, median [s] |")
    p("|---|---|---|---|---|---|---|---|---|---|---|")
    for sw in SWITCHINGS:
        for period, _ in PERIODS:
            ss = [r[("ten", n[0], period, sw)] for n in STARTS]
            rv, rw = [s["reversals_v"] for s in ss], [s["reversals_w"] for s in ss]
            settled = [s["settle_time_s"] for s in ss if s["settle_time_s"] is not None and s["settle_time_s"] >= 0]
            p("| %s | %s | %.2f | %.3f | %d | %+.4f | %s | %d / %g | %d / %g | %.1f | %s |" %
              (sw, period, max(abs(s["final"]["x_m"]) for s in ss) * 1e3, max(abs(s["final"]["phi_deg"]) for s in ss),
               sum(converged(s) for s in ss), max(s["max_z_m"] for s in ss),
               g3(statistics.median(s["mse_xi_c_px2"] for s in ss)), max(rv), statistics.median(rv), max(rw),
               statistics.median(rw), statistics.median(s["total_variation_v_mps"] for s in ss),
               "%.1f" % statistics.median(settled) if settled else "-"))
    p("")
    p("| start | period | switching | final x [mm] | final z [m] | final φ [deg] | MSE ξ_c, ξ_t [px²] | "
      "reversals v / ω | total variation v [m/s] / ω [rad/s] | converged from t [s] |")
    p("|---|---|---|---|---|---|---|---|---|---|")
    for n in STARTS:
        for period, _ in PERIODS:
            for sw in SWITCHINGS:
                s = r[("ten", n[0], period, sw)]
                f = s["final"]
                p("| %s | %s | %s | %+.2f | %+.3f | %+.3f | %s, %s | %d / %d | %.1f / %.1f | %s |" %
                  (n[0], period, sw, f["x_m"] * 1e3, f["z_m"], f["phi_deg"], g3(s["mse_xi_c_px2"]),
                   g3(s["mse_xi_t_px2"]), s["reversals_v"], s["reversals_w"], s["total_variation_v_mps"],
                   s["total_variation_w_radps"], settle(s)))
    p("")
    p("| switching | period | success (of 200) | \\|x\\| p50 / p90 / max [mm] | max \\|φ\\| [deg] | "
      "reversals v median / max | reversals ω median / max | starts above 20 reversals | "
      "total variation v median [m/s] |")
    p("|---|---|---|---|---|---|---|---|---|")
    for sw in SWITCHINGS:
        for period, _ in PERIODS:
            rows, summary = sweeps[(sw, period)]
            ok = [t for t in rows if not t["error"]]
            rv, rw = [int(t["reversals_v"]) for t in ok], [int(t["reversals_w"]) for t in ok]
            px = summary["percentiles"]["abs_final_x_m"]
            p("| %s | %s | %d | %.1f / %.1f / %.1f | %.3f | %g / %d | %g / %d | %d | %.1f |" %
              (sw, period, summary["successes"], px["p50"] * 1e3, px["p90"] * 1e3, px["max"] * 1e3,
               summary["percentiles"]["abs_final_phi_deg"]["max"], statistics.median(rv), max(rv),
               statistics.median(rw), max(rw), sum(a > 20 or b > 20 for a, b in zip(rv, rw)),
               statistics.median(float(t["total_variation_v_mps"]) for t in ok)))
    p("")
    p("| case | scene | switching | final x [mm] | final z [m] | final φ [deg] | reversals v / ω (run) | "
      "reversals ω, last 20 s | max \\|φ\\|, last 20 s [deg] |")
    p("|---|---|---|---|---|---|---|---|---|")
    for scene, _ in SCENES:
        for name in ("fig2_a", "fig2_b", "fig2_c"):
            for sw in SWITCHINGS:
                s = r[("est", name, scene, sw)]
                f = s["final"]
                p("| %s | %s | %s | %+.2f | %+.3f | %+.3f | %d / %d | %d | %.3f |" %
                  (name, scene, sw, f["x_m"] * 1e3, f["z_m"], f["phi_deg"], s["reversals_v"], s["reversals_w"],
                   s["late"]["reversals_w"], s["late"]["max_abs_phi_deg"]))
    p("")
    p("| scene | switching | \\|x\\| median / worst [mm] | \\|z\\| median [m] | worst final \\|φ\\| [deg] | "
      "worst max \\|φ\\|, last 20 s [deg] | lag-1 autocorrelation of φ, last 20 s (min / median) | "
      "reversals v median | runs ending in `stop` |")
    p("|---|---|---|---|---|---|---|---|---|")
    for scene in ("cloud", "room"):
        for sw in ("sign", "saturation"):
            ss = [r[("noise", scene, sw, seed)] for seed in SEEDS]
            ax = [abs(s["final"]["x_m"]) * 1e3 for s in ss]
            ac = [s["late"]["lag1"] for s in ss]
            finite = [a for a in ac if not math.isnan(a)]
            p("| %s | %s | %.1f / %.1f | %.3f | %.3f | %.3f | %.2f / %.2f | %g | %d |" %
              (scene, sw, statistics.median(ax), max(ax), statistics.median(abs(s["final"]["z_m"]) for s in ss),
               max(abs(s["final"]["phi_deg"]) for s in ss), max(s["late"]["max_abs_phi_deg"] for s in ss),
               min(finite) if finite else float("nan"), median_or_nan(ac),
               statistics.median(s["reversals_v"] for s in ss), sum(s["stop"] is not None for s in ss)))
    p("")
    p("| start | period | final x [mm] | final z [m] | final φ [deg] | reversals v / ω | converged from t [s] |")
    p("|---|---|---|---|---|---|---|")
    for n in STARTS:
        for period, _ in PERIODS:
            s = r[("small", n[0], period)]
            f = s["final"]
            p("| %s | %s | %+.2f | %+.3f | %+.3f | %d / %d | %s |" %
              (n[0], period, f["x_m"] * 1e3, f["z_m"], f["phi_deg"], s["reversals_v"], s["reversals_w"], settle(s)))
    return [t for t in out if t]


def notes(r):
    """Numbers of the section's prose that the tables do not show."""
    n = []
    s = r[("small_sign",)]
    n.append("small_robot.yaml with switching sign: x %.1f mm, phi %.3f deg, reversals v %d w %d" %
             (s["final"]["x_m"] * 1e3, s["final"]["phi_deg"], s["reversals_v"], s["reversals_w"]))
    for sw in ("saturation", "super_twisting"):
        t = [r[("ten", n_[0], p, sw)]["arrival_s"] for n_ in STARTS for p, _ in PERIODS]
        t = [v for v in t if v is not None]
        n.append("%s, ten starts: first row of the terminal law at t = %.1f-%.1f s" % (sw, min(t), max(t)))
    for scene in ("cloud", "room"):
        for sw in ("sign", "saturation"):
            for seed in SEEDS:
                s = r[("noise", scene, sw, seed)]
                n.append("fig6_noise %s %s seed %d: x %.1f mm, z %.3f m, phi %.3f deg, last 20 s max |phi| %.3f deg, "
                         "lag-1 %.2f, outcome %s" %
                         (scene, sw, seed, s["final"]["x_m"] * 1e3, s["final"]["z_m"], s["final"]["phi_deg"],
                          s["late"]["max_abs_phi_deg"], s["late"]["lag1"], s["outcome"]))
    return n


def write(path, generated):
    """Replaces the k-th table (a run of lines starting with "|") between the markers of path with the
    k-th generated table; the prose around and between them stays."""
    with open(path) as f:
        text = f.read()
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        print("switching-tables.py: %s: needs one %s ... %s pair" % (path, BEGIN, END), file=sys.stderr)
        return 2
    head, rest = text.split(BEGIN)
    body, tail = rest.split(END)
    lines, k, new = body.split("\n"), 0, []
    for i, line in enumerate(lines):
        if not line.startswith("|"):
            new.append(line)
        elif i == 0 or not lines[i - 1].startswith("|"):  # a table starts
            if k >= len(generated):
                k += 1
                break
            new += generated[k]
            k += 1
    if k != len(generated):
        print("switching-tables.py: %s: %d tables between the markers, %d generated" % (path, k, len(generated)),
              file=sys.stderr)
        return 2
    with open(path + ".tmp", "w") as f:
        f.write(head + BEGIN + "\n".join(new) + END + tail)
    os.replace(path + ".tmp", path)
    return 0


def measure(binary, jobs):
    """Every run and sweep, in a temporary folder removed at the end: (runs, sweeps)."""
    tmp = tempfile.mkdtemp(prefix="switching-tables-")
    try:
        r = {}
        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            futures = {pool.submit(run, binary, tmp, "-".join(map(str, key)).replace("/", "_").replace(" ", ""),
                                   scenario, sets): key for key, scenario, sets in cases()}
            for fut in concurrent.futures.as_completed(futures):
                r[futures[fut]] = fut.result()
        sweeps = {}
        for sw in SWITCHINGS:
            for (period, _), name in zip(PERIODS, ("poses_analytic", "poses_analytic_30hz")):
                sweeps[(sw, period)] = sweep(binary, tmp, jobs, name, sw)
        return r, sweeps
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main(argv):
    args = argv[1:]
    jobs, target, save, load = 2, None, None, None
    positional = []
    while args:
        a = args.pop(0)
        if a == "--jobs" and args:
            jobs = int(args.pop(0))
        elif a == "--write" and args:
            target = args.pop(0)
        elif a == "--save" and args:
            save = args.pop(0)
        elif a == "--from" and args:
            load = args.pop(0)
        else:
            positional.append(a)
    if len(positional) != (0 if load else 1):
        print(__doc__, file=sys.stderr)
        return 2
    if load:
        with open(load) as f:
            data = json.load(f)
        r = {tuple(k): v for k, v in data["runs"]}
        sweeps = {tuple(k): v for k, v in data["sweeps"]}
    else:
        try:
            r, sweeps = measure(os.path.abspath(positional[0]), jobs)
        except subprocess.CalledProcessError as e:
            print("switching-tables.py: %s" % e, file=sys.stderr)
            return 1
    if save:
        with open(save, "w") as f:
            json.dump({"runs": [[list(k), v] for k, v in r.items()],
                       "sweeps": [[list(k), v] for k, v in sweeps.items()]}, f)
    generated = tables(r, sweeps)
    print("\n\n".join("\n".join(t) for t in generated))
    print()
    for line in notes(r):
        print(line)
    return write(target, generated) if target else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
