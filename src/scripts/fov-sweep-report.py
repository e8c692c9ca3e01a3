#!/usr/bin/env python3
"""The issue-14 bounds of a field-of-view sweep (config/sweeps/fov_room.yaml, README "Keeping the
scene in view") from its output directory, run with --keep-runs.

usage: fov-sweep-report.py SWEEP_OUT_DIR [MIN_VISIBLE_AT_START [MIN_VISIBLE]]

Reads trials.csv (or trials.partial.csv while the sweep runs) and, per trial, runs/trial-NNNNNN/
summary.json and the first row of its log.csv. A trial is eligible when it sees at least
MIN_VISIBLE_AT_START (20) landmarks at t = 0 (log.csv's `visible`). Prints the eligible count, the
successes (the sweep's own criterion, trials.csv's `converged`), the trials that went below
MIN_VISIBLE (12) landmarks, the same-sign starts (e_cx(0) e_tx(0) > 0 at the true pose, log.csv's
first row) and their successes, and one line per failed eligible trial with what its summary says.
Exit status 0 (a report, not a test), 2 for an unreadable directory.
"""
import csv
import json
import os
import sys


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    at_start = int(argv[2]) if len(argv) > 2 else 20
    floor = int(argv[3]) if len(argv) > 3 else 12
    trials = os.path.join(out, "trials.csv")
    if not os.path.exists(trials):
        trials = os.path.join(out, "trials.partial.csv")
    try:
        rows = list(csv.DictReader(open(trials)))
    except OSError as e:
        print("fov-sweep-report.py: %s" % e, file=sys.stderr)
        return 2
    rows.sort(key=lambda r: int(r["id"]))
    eligible, ok, below, failed, not_started = 0, 0, [], [], []
    same, same_ok = 0, 0  # same-sign starts (e_cx(0) e_tx(0) > 0): the paper's law swings through the singularity
    for r in rows:
        if r["error"]:  # could not start: too few landmarks at t = 0, outside the bound's starts
            not_started.append("trial %s: %s" % (r["id"], r["error"]))
            continue
        run = os.path.join(out, "runs", "trial-%06d" % int(r["id"]))
        try:
            summary = json.load(open(os.path.join(run, "summary.json")))
            with open(os.path.join(run, "log.csv")) as f:
                reader = csv.DictReader(f)
                first = next(reader)
                visible0 = int(first["visible"])
                same_sign = float(first["ecx_true_px"]) * float(first["etx_true_px"]) > 0.0
        except (OSError, StopIteration, KeyError, ValueError):
            print("trial %s: no run folder (run the sweep with --keep-runs)" % r["id"])
            continue
        if visible0 < at_start:
            continue
        eligible += 1
        success = r["converged"] == "true"
        ok += success
        same += same_sign
        same_ok += same_sign and success
        min_visible = summary.get("min_visible")
        if min_visible is not None and min_visible < floor:
            below.append(r["id"])
        if not success:
            f = summary["final"]
            failed.append("trial %s start (%.3f, %.3f, %.2f deg) visible(0) %d: final x %.4f m z %.3f m phi %.3f deg, "
                          "min_visible %s, view_lost_s %s, hold_steps %s, passed_target %s, law_switches %s" %
                          (r["id"], float(r["robot.initial_pose.x_m"]), float(r["robot.initial_pose.z_m"]),
                           float(r["robot.initial_pose.phi_deg"]), visible0, f["x_m"], f["z_m"], f["phi_deg"],
                           min_visible, summary.get("view_lost_s"), summary.get("hold_steps"),
                           summary.get("passed_target"), summary.get("law_switches")))
    print("%d trials read, %d see >= %d landmarks at t = 0; %d of them succeed (%.1f %%); %d go below %d landmarks"
          % (len(rows), eligible, at_start, ok, 100.0 * ok / max(eligible, 1), len(below), floor))
    print("same-sign starts (e_cx(0) e_tx(0) > 0) among them: %d, %d succeed" % (same, same_ok))
    if below:
        print("below %d landmarks: trials %s" % (floor, ", ".join(below)))
    for line in not_started:
        print("not started (outside the bound's starts): " + line)
    for line in failed:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
