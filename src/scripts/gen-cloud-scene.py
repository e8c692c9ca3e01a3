#!/usr/bin/env python3
"""Writes scenes/cloud.yaml: 160 feature points spread uniformly in the volume
x in [-6, 6] m, y in [-2.5, 0.45] m, z in [2.5, 14] m in front of the target camera, over a floor.

A volume of points, the classic visual-servoing test scene, keeps 100+ correspondences with
depths spread at every image position all along the paper's paths: the parallax that the
epipoles' accuracy under image noise depends on (Fig. 6). Deterministic (fixed seed).
usage: gen-cloud-scene.py > scenes/cloud.yaml
"""
import random

random.seed(3)
print("\n".join("# " + line if line else "#" for line in __doc__.strip().splitlines()))
print("name: cloud")
print("background: [0.8, 0.85, 0.9]")
print("ground: {enabled: true, height_m: 0.5, half_extent_m: 40, texture: {pattern: checker, "
      "color_a: [0.55, 0.55, 0.55], color_b: [0.35, 0.35, 0.35], cell_m: 1}}")
print("landmark_color: [1, 0.1, 0.1]")
print("landmarks:")
for _ in range(160):
    x, y, z = random.uniform(-6, 6), random.uniform(-2.5, 0.45), random.uniform(2.5, 14)
    print(f"  - [{x:.3f}, {y:.3f}, {z:.3f}]")
