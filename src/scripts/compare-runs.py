#!/usr/bin/env python3
"""Runs every shipped scenario with an episervo binary, and compares two sets of runs.

    compare-runs.py run EPISERVO OUT_DIR [--scenarios DIR] [-j N]
        runs `EPISERVO run S.yaml --out OUT_DIR/<stem> --no-progress` for every
        config/scenarios/*.yaml (or DIR/*.yaml)
    compare-runs.py compare REFERENCE_DIR OTHER_DIR
        compares the run folders of the two directories, one line per scenario:
        log.csv byte for byte, summary.json key by key except wall_time_s and
        real_time_factor (the only two that depend on the machine)
    compare-runs.py check EPISERVO REFERENCE_DIR OUT_DIR [--scenarios DIR] [-j N]
        run, then compare against REFERENCE_DIR

Exit status: 0 when every scenario ran and is identical, 1 otherwise (2 for bad arguments).
Only the standard library is used.
"""

import argparse
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

IGNORED_SUMMARY_KEYS = {"wall_time_s", "real_time_factor"}
ROOT = pathlib.Path(__file__).resolve().parents[2]


def scenario_files(directory):
    files = sorted(pathlib.Path(directory).glob("*.yaml"))
    if not files:
        sys.exit(f"compare-runs: no *.yaml in {directory}")
    return files


def run_one(binary, scenario, out_dir):
    target = out_dir / scenario.stem
    command = [binary, "run", str(scenario), "--out", str(target), "--no-progress"]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return scenario.stem, done.returncode, done.stderr.strip()


def run_all(binary, out_dir, scenarios_dir, jobs):
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    failures = 0
    files = scenario_files(scenarios_dir)
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for stem, status, stderr in pool.map(lambda s: run_one(binary, s, out_dir), files):
            if status != 0:
                failures += 1
                print(f"{stem}: FAILED (exit {status}): {stderr}")
    return failures == 0


def summary_differences(a, b, prefix=""):
    """The dotted keys whose values differ (a key missing on one side counts)."""
    differences = []
    for key in sorted(set(a) | set(b)):
        if not prefix and key in IGNORED_SUMMARY_KEYS:
            continue
        name = prefix + key
        if key not in a or key not in b:
            differences.append(name + " (missing on one side)")
        elif isinstance(a[key], dict) and isinstance(b[key], dict):
            differences += summary_differences(a[key], b[key], name + ".")
        elif a[key] != b[key] or type(a[key]) is not type(b[key]):
            differences.append(f"{name} ({a[key]!r} != {b[key]!r})")
    return differences


def compare_one(reference, other):
    """One line describing the comparison of two run folders, and whether they are identical."""
    problems = []
    for name in ("log.csv", "summary.json"):
        if not (reference / name).is_file() or not (other / name).is_file():
            problems.append(f"{name} missing")
    if problems:
        return ", ".join(problems), False
    log_a, log_b = (reference / "log.csv").read_bytes(), (other / "log.csv").read_bytes()
    if log_a != log_b:
        lines_a, lines_b = log_a.split(b"\n"), log_b.split(b"\n")
        first = next((i for i, (x, y) in enumerate(zip(lines_a, lines_b)) if x != y), min(len(lines_a), len(lines_b)))
        problems.append(f"log.csv differs from line {first + 1} ({len(lines_a)} vs {len(lines_b)} lines)")
    with open(reference / "summary.json") as fa, open(other / "summary.json") as fb:
        differences = summary_differences(json.load(fa), json.load(fb))
    if differences:
        problems.append("summary.json differs: " + "; ".join(differences))
    if problems:
        return ", ".join(problems), False
    rows = log_a.count(b"\n") - 1
    return f"identical (log.csv {rows} rows, summary.json)", True


def compare_all(reference_dir, other_dir):
    reference_dir, other_dir = pathlib.Path(reference_dir), pathlib.Path(other_dir)
    names = sorted({p.name for p in reference_dir.iterdir() if p.is_dir()} |
                   {p.name for p in other_dir.iterdir() if p.is_dir()})
    if not names:
        print(f"compare-runs: no run folders in {reference_dir} or {other_dir}")
        return False
    all_same = True
    for name in names:
        line, same = compare_one(reference_dir / name, other_dir / name)
        all_same = all_same and same
        print(f"{name}: {line}")
    print("all identical" if all_same else "DIFFERENCES FOUND")
    return all_same


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("run", "check"):
        p = sub.add_parser(name)
        p.add_argument("episervo", help="the episervo binary")
        if name == "check":
            p.add_argument("reference", help="directory of reference run folders")
        p.add_argument("out", help="directory to write the run folders into")
        p.add_argument("--scenarios", default=str(ROOT / "config" / "scenarios"), help="directory of scenarios")
        p.add_argument("-j", "--jobs", type=int, default=min(2, os.cpu_count() or 1), help="runs in parallel")
    p = sub.add_parser("compare")
    p.add_argument("reference")
    p.add_argument("other")
    args = parser.parse_args()

    if args.command == "compare":
        return 0 if compare_all(args.reference, args.other) else 1
    ran = run_all(args.episervo, args.out, args.scenarios, max(1, args.jobs))
    if args.command == "run":
        return 0 if ran else 1
    return 0 if compare_all(args.reference, args.out) and ran else 1


if __name__ == "__main__":
    sys.exit(main())
