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

On a loaded machine wall times measure the share of a core a process got; the CPU times are printed
too: the prototype's loop by time.process_time(), episervo's as the CPU time of the run (its
process, from the operating system) minus that of the same run stopped after its first frame (the
start-up, the scene, the files).
"""

import argparse
import json
import pathlib
import resource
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


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def episervo_run(binary, out_dir, overrides):
    """Runs the case; returns (loop wall time, steps, CPU time of the process)."""
    command = [binary, "run", str(ROOT / "config" / "scenarios" / "fig2_a.yaml"), "--out", str(out_dir),
               "--no-progress"]
    for override in overrides:
        command += ["--set", override]
    before = children_cpu_s()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    cpu_s = children_cpu_s() - before
    summary = json.loads((out_dir / "summary.json").read_text())
    return summary["wall_time_s"], summary["steps"], cpu_s


def episervo_loop_s(binary, out_dir):
    """(loop wall time, steps, loop CPU time: the run's minus a one-frame run's)."""
    seconds, steps, cpu_s = episervo_run(binary, out_dir, OVERRIDES)
    _, _, startup_cpu_s = episervo_run(binary, out_dir.with_name(out_dir.name + "_first"),
                                       OVERRIDES[:-1] + [f"sim.duration_s={1.0 / 30.0!r}"])
    return seconds, steps, cpu_s - startup_cpu_s


def prototype_loop_s():
    done = subprocess.run([sys.executable, str(HERE / "prototype_loop.py"), "--frames", str(FRAMES)], check=True,
                          stdout=subprocess.PIPE, text=True)
    result = json.loads(done.stdout)
    return result["loop_s"], result["loop_cpu_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("episervo")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--out")
    args = parser.parse_args()
    ours, theirs, ours_cpu, theirs_cpu, steps = [], [], [], [], 0
    with tempfile.TemporaryDirectory(prefix="episervo_prototype_") as tmp:
        for k in range(args.repetitions):
            seconds, steps, cpu_s = episervo_loop_s(args.episervo, pathlib.Path(tmp) / f"run{k}")
            ours.append(seconds)
            ours_cpu.append(cpu_s)
            seconds, cpu_s = prototype_loop_s()
            theirs.append(seconds)
            theirs_cpu.append(cpu_s)
    result = {
        "frames": FRAMES,
        "episervo_steps": steps,
        "episervo_loop_s": statistics.median(ours),
        "prototype_loop_s": statistics.median(theirs),
        "episervo_runs_s": ours,
        "prototype_runs_s": theirs,
        "episervo_loop_cpu_s": statistics.median(ours_cpu),
        "prototype_loop_cpu_s": statistics.median(theirs_cpu),
        "episervo_runs_cpu_s": ours_cpu,
        "prototype_runs_cpu_s": theirs_cpu,
    }
    result["speedup"] = result["prototype_loop_s"] / result["episervo_loop_s"]
    result["speedup_cpu"] = result["prototype_loop_cpu_s"] / max(result["episervo_loop_cpu_s"], 1e-9)
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        pathlib.Path(args.out).write_text(text + "\n")
    print(f"episervo {result['episervo_loop_s']:.3f} s, prototype {result['prototype_loop_s']:.3f} s: "
          f"{result['speedup']:.1f}x (wall; target >= 8x); by CPU time {result['episervo_loop_cpu_s']:.3f} s "
          f"and {result['prototype_loop_cpu_s']:.3f} s: {result['speedup_cpu']:.1f}x", file=sys.stderr)


if __name__ == "__main__":
    main()
