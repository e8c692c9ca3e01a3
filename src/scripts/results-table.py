#!/usr/bin/env python3
"""Runs scenarios with the episervo binary and prints a Markdown table of their summaries.

usage: results-table.py EPISERVO OUTDIR SCENARIO.yaml [SCENARIO.yaml ...] [-- --set K=V ...]
"""
import json
import os
import subprocess
import sys


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    binary, outdir = argv[1], argv[2]
    rest = argv[3:]
    extra = []
    if "--" in rest:
        i = rest.index("--")
        rest, extra = rest[:i], rest[i + 1:]
    rows = []
    for scenario in rest:
        name = os.path.splitext(os.path.basename(scenario))[0]
        out = os.path.join(outdir, name)
        subprocess.run([binary, "run", scenario, "--out", out, "--no-progress"] + extra,
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        with open(os.path.join(out, "config.resolved.yaml")) as f:
            pose = next(l.split(":", 1)[1].split("#")[0].strip() for l in f if "initial_pose" in l)
        rows.append((s["scenario"], pose, s))
    print("| case | initial pose [m, m, deg] | final x [m] | final z [m] | final phi [deg] | max abs v [m/s] | "
          "max abs w [rad/s] | MSE xi_c [px^2] | MSE xi_t [px^2] | switches | crossed e_cx = 0 | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, pose, s in rows:
        f = s["final"]
        print(f"| {name} | {pose} | {f['x_m']:+.4f} | {f['z_m']:+.4f} | {f['phi_deg']:+.3f} | "
              f"{s['max_abs_v_mps']:.2f} | {s['max_abs_w_radps']:.2f} | {s['mse_xi_c_px2']:.3f} | "
              f"{s['mse_xi_t_px2']:.3f} | {s['law_switches']} | {'yes' if s['crossed_singularity'] else 'no'} | "
              f"{s['wall_time_s']:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
