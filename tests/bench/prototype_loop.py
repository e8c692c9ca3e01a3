#!/usr/bin/env python3
"""The benchmark baseline of issue #16: the estimated loop as a researcher's numpy + cv2 prototype.

    prototype_loop.py [--frames 4200] [--points 60] [--sigma-px 1] [--seed 1]

Prints one JSON line: {"frames": ..., "loop_s": ..., "loop_cpu_s": ...} (the wall and the CPU time
of this process, every thread, during the loop alone: the set-up and the imports excluded). Per frame, at a 30 Hz control rate (one camera frame per control period):
the 60 landmarks projected with R p + t (numpy), Gaussian pixel noise, cv2.findFundamentalMat
(FM_8POINT), the two epipoles as F's null vectors (numpy SVD), a proportional steering law on
the epipoles (a stand-in for the sliding-mode law: a few flops either way) and one Euler step of
the unicycle. It does less than episervo's loop: no visibility test or matching, no degeneracy
test, no branch (cheirality), no residual gate, no log. compare_prototype.py runs it side by side
with `episervo run` on the same case.
"""

import argparse
import json
import time

import cv2
import numpy as np

ALPHA = 600.0  # focal length [px] (6 mm / 0.01 mm), principal point (320, 240)
U0, V0 = 320.0, 240.0


def camera_in_world(x, z, phi):
    """cMw of the robot's camera (the README's conventions: y down, z forward, phi about y)."""
    c, s = np.cos(phi), np.sin(phi)
    w_r_c = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    c_r_w = w_r_c.T
    return c_r_w, -c_r_w @ np.array([x, 0.0, z])


def project(points, c_r_w, t):
    p = points @ c_r_w.T + t
    return np.column_stack((ALPHA * p[:, 0] / p[:, 2] + U0, ALPHA * p[:, 1] / p[:, 2] + V0))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=4200)
    parser.add_argument("--points", type=int, default=60)
    parser.add_argument("--sigma-px", type=float, default=1.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    rng = np.random.default_rng(args.seed)
    # Landmarks in front of the target camera (at the origin, looking along +z).
    points = np.column_stack((rng.uniform(-5, 5, args.points), rng.uniform(-2, 0.5, args.points),
                              rng.uniform(2, 14, args.points)))
    target = project(points, *camera_in_world(0.0, 0.0, 0.0)) + rng.normal(0, args.sigma_px, (args.points, 2))
    x, z, phi = -3.0, -8.0, np.radians(-30.0)
    dt, v_max, w_max = 1.0 / 30.0, 0.5, 0.4

    start, start_cpu = time.perf_counter(), time.process_time()
    for _ in range(args.frames):
        current = project(points, *camera_in_world(x, z, phi)) + rng.normal(0, args.sigma_px, (args.points, 2))
        F, _mask = cv2.findFundamentalMat(current, target, cv2.FM_8POINT)
        if F is not None and F.shape == (3, 3):
            _, _, vt = np.linalg.svd(F)
            ec = vt[-1]  # F ec = 0: the epipole in the current image
            _, _, vt = np.linalg.svd(F.T)
            et = vt[-1]  # F^T et = 0: in the target image
            ecx = ec[0] / ec[2] - U0 if abs(ec[2]) > 1e-12 else 0.0
            etx = et[0] / et[2] - U0 if abs(et[2]) > 1e-12 else 0.0
            w = float(np.clip(-0.004 * ecx + 0.002 * etx, -w_max, w_max))
            v = v_max * max(0.0, float(np.tanh(-z / 2.0)))  # slows down to the target's depth
        else:
            v = w = 0.0
        x += -v * np.sin(phi) * dt
        z += v * np.cos(phi) * dt
        phi += w * dt
    loop_s, loop_cpu_s = time.perf_counter() - start, time.process_time() - start_cpu
    print(json.dumps({"frames": args.frames, "points": args.points, "loop_s": loop_s, "loop_cpu_s": loop_cpu_s}))


if __name__ == "__main__":
    main()
