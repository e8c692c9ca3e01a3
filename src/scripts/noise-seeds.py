#!/usr/bin/env python3
"""The noise experiment of issue 15 on the room: N seeds at the Fig. 2 poses and (-7, -20, -12 deg), with and
without depth correction, through the episervo binary (`episervo run`), and a table of the worst final errors.

usage: noise-seeds.py EPISERVO OUTDIR [--seeds N] [--jobs J] [-- --set K=V ...]

Runs config/scenarios/{fig2_a,fig2_b,fig2_c,fig6_noise}.yaml with `epipoles.source=estimated`, the room scene,
the planar-motion estimator, the near-goal hand-over and sigma = 1 px (overridable after `--`: e.g.
`-- --set camera.noise_px=2`, `-- --set epipoles.estimator=planar_ransac --set camera.outlier_ratio=0.2`),
`controller.depth_correction` false and true, `sim.seed` 1..N. Writes OUTDIR/finals.csv (one row per run:
pose, depth_correction, seed, final x [m], z [m], phi [deg], max z [m], hold rows, hand-over, step 2) and prints
a Markdown table of the worst |x|, |phi|, |z| per pose and setting, and how many runs meet the issue's bounds
(|x| <= 3 cm, |phi| <= 0.5 deg, and |z| <= 15 cm with depth correction). Runs already in OUTDIR are reused.
Plot: gnuplot -e "dir='OUTDIR'" src/scripts/plot-seeds.gp
"""
import concurrent.futures
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
POSES = [("fig2_a", "(-3, -8, -30)"), ("fig2_b", "(-4, -14, 0)"), ("fig2_c", "(7, -18, 9)"),
         ("fig6_noise", "(-7, -20, -12)")]
BOUND_X, BOUND_PHI, BOUND_Z = 0.03, 0.5, 0.15


def run(binary, outdir, pose, depth, seed, extra):
    out = os.path.join(outdir, "runs", "%s_dc%d_s%02d" % (pose, depth, seed))
    summary = os.path.join(out, "summary.json")
    if not os.path.exists(summary):
        cmd = [binary, "run", os.path.join(ROOT, "config", "scenarios", pose + ".yaml"), "--out", out,
               "--no-progress", "--set", "epipoles.source=estimated",
               "--set", "scene=" + os.path.join(ROOT, "scenes", "default.yaml"),
               "--set", "epipoles.estimator=planar", "--set", "epipoles.handover=resection", "--set", "camera.noise_px=1",
               "--set", "controller.depth_correction=" + ("true" if depth else "false"),
               "--set", "sim.seed=%d" % seed] + extra
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(summary) as f:
        s = json.load(f)
    return (pose, depth, seed, s["final"]["x_m"], s["final"]["z_m"], s["final"]["phi_deg"], s["max_z_m"],
            s["hold_steps"], s.get("handover", ""), s["depth_correction"])


def main(argv):
    args = argv[1:]
    extra = []
    if "--" in args:
        i = args.index("--")
        args, extra = args[:i], args[i + 1:]
    seeds, jobs = 10, os.cpu_count() or 1
    positional = []
    while args:
        a = args.pop(0)
        if a == "--seeds":
            seeds = int(args.pop(0))
        elif a == "--jobs":
            jobs = int(args.pop(0))
        else:
            positional.append(a)
    if len(positional) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary, outdir = positional
    os.makedirs(outdir, exist_ok=True)
    tasks = [(p, d, s) for p, _ in POSES for d in (0, 1) for s in range(1, seeds + 1)]
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        rows = list(pool.map(lambda t: run(binary, outdir, t[0], t[1], t[2], extra), tasks))
    with open(os.path.join(outdir, "finals.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["pose", "depth_correction", "seed", "x_m", "z_m", "phi_deg", "max_z_m", "hold_steps",
                    "handover", "step2"])
        w.writerows(rows)
    print("| start [m, m, deg] | depth correction | runs | worst \\|x\\| [cm] | worst \\|phi\\| [deg] | "
          "worst \\|z\\| [cm] | max z [cm] | within the bounds |")
    print("|---|---|---|---|---|---|---|---|")
    for pose, label in POSES:
        for depth in (0, 1):
            r = [row for row in rows if row[0] == pose and row[1] == depth]
            ok = sum(1 for row in r if abs(row[3]) <= BOUND_X and abs(row[5]) <= BOUND_PHI and
                     (not depth or abs(row[4]) <= BOUND_Z))
            print("| %s | %s | %d | %.2f | %.3f | %.1f | %+.1f | %d/%d |" %
                  (label, "on" if depth else "off", len(r), 100 * max(abs(row[3]) for row in r),
                   max(abs(row[5]) for row in r), 100 * max(abs(row[4]) for row in r),
                   100 * max(row[6] for row in r), ok, len(r)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
