#!/usr/bin/env python3
"""Issue #16's side-by-side benchmark: episervo's estimated loop against a numpy + cv2 prototype.

    compare_prototype.py EPISERVO [--repetitions 3] [--out FILE.json]

The case: 4200 frames at a 30 Hz control rate (one camera frame per period, 140 s), sigma = 1 px,
fm_8point. episervo: `episervo run config/scenarios/fig2_a.yaml` with the estimated source on the
room scene (scenes/default.yaml: 50-66 correspondences along the path), full logging; its loop
time is summary.json's wall_time_s (the loop alone, start-up excluded). The prototype:
prototype_loop.py (60 points, less work: see its docstring), its loop timed the same way. The two
are run alternately, --repetitions times each; the medians and their ratio are printed (and
written to --out). Target of #16: episervo >= 8x faster.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
FRAMES = 4200
OVERRIDES = [
    "epipoles.source=estimated",
    f"scene={ROOT / 'scenes' / 'default.yaml'}",
    "camera.noise_px=1",
    "camera.rate_hz=30",
    f"sim.dt_s={1.0 / 30.0!r}",
    f"sim.duration_s={(FRAMES - 1) / 30.0!r}",  # rows at t = 0, dt, ..., (FRAMES - 1) dt
]


def episervo_loop_s(binary, out_dir):
    command = [binary, "run", str(ROOT / "config" / "scenarios" / "fig2_a.yaml"), "--out", str(out_dir),
               "--no-progress"]
    for override in OVERRIDES:
        command += ["--set", override]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    summary = json.loads((out_dir / "summary.json").read_text())
    return summary["wall_time_s"], summary["steps"]


def prototype_loop_s():
    done = subprocess.run([sys.executable, str(HERE / "prototype_loop.py"), "--frames", str(FRAMES)], check=True,
                          stdout=subprocess.PIPE, text=True)
    return json.loads(done.stdout)["loop_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("episervo")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--out")
    args = parser.parse_args()
    ours, theirs, steps = [], [], 0
    with tempfile.TemporaryDirectory(prefix="episervo_prototype_") as tmp:
        for k in range(args.repetitions):
            seconds, steps = episervo_loop_s(args.episervo, pathlib.Path(tmp) / f"run{k}")
            ours.append(seconds)
            theirs.append(prototype_loop_s())
    result = {
        "frames": FRAMES,
        "episervo_steps": steps,
        "episervo_loop_s": statistics.median(ours),
        "prototype_loop_s": statistics.median(theirs),
        "episervo_runs_s": ours,
        "prototype_runs_s": theirs,
    }
    result["speedup"] = result["prototype_loop_s"] / result["episervo_loop_s"]
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        pathlib.Path(args.out).write_text(text + "\n")
    print(f"episervo {result['episervo_loop_s']:.3f} s, prototype {result['prototype_loop_s']:.3f} s: "
          f"{result['speedup']:.1f}x (target >= 8x)", file=sys.stderr)


if __name__ == "__main__":
    main()
