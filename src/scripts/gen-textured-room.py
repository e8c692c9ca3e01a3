#!/usr/bin/env python3
"""Writes scenes/room_textured.yaml: the room of scenes/default.yaml with textures a feature detector can use.

The geometry and the landmarks are default.yaml's (the landmarks only serve the `visible` column and the
other sources; `epipoles.source: images` never reads them). Every surface gets its own "dead leaves" image
(scenes/textures/leaves_*.png, tests/render/make_textures.cpp): discs and rectangles at every scale, no two
places alike. The default room's checkers and stripes repeat every cell: a descriptor matches any of their
cells equally well, so that room is the repetitive-texture case (README, Pixels in the loop).
Each box becomes its four vertical faces as quads (the renderer puts one image on every face of a box, and two
faces seen at once would then look alike): faces towards -z and +z take leaves_box<N>a.png, the two others
leaves_box<N>b.png (opposite faces are never seen together). The ground would tile one image every cell_m
(a repetitive floor): it is off, and six quads of 8 m x 15 m with their own images cover x in [-8, 8],
z in [-25, 20].
usage: gen-textured-room.py scenes/default.yaml > scenes/room_textured.yaml
"""
import math
import sys

import yaml


def rotate_y(p, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]]


def box_side_faces(box):
    """The four vertical faces of a box as (corner, u, v), as the renderer builds them (src/render/scene_geometry.h)."""
    hx, hy, hz = (0.5 * s for s in box["size_m"])
    local = [([-hx, -hy, -hz], [2 * hx, 0, 0], "a"),    # -z face
             ([hx, -hy, hz], [-2 * hx, 0, 0], "a"),     # +z face
             ([-hx, -hy, hz], [0, 0, -2 * hz], "b"),    # -x face
             ([hx, -hy, -hz], [0, 0, 2 * hz], "b")]     # +x face
    yaw = math.radians(box.get("yaw_deg", 0.0))
    for corner, u, face in local:
        c = [a + b for a, b in zip(box["center_m"], rotate_y(corner, yaw))]
        yield c, rotate_y(u, yaw), rotate_y([0, 2 * hy, 0], yaw), face


def vec(v):
    return "[" + ", ".join(f"{x:.6g}" if abs(x) > 1e-12 else "0" for x in v) + "]"


def quad(corner, u, v, image):
    return f"  - {{corner_m: {vec(corner)}, u_edge_m: {vec(u)}, v_edge_m: {vec(v)}, texture: {{image: textures/{image}}}}}"


def main():
    with open(sys.argv[1]) as f:
        room = yaml.safe_load(f)
    print("\n".join("# " + line if line else "#" for line in __doc__.strip().splitlines()[:-1]))
    print("name: room_textured")
    print(f"background: {vec(room['background'])}")
    print("ground: {enabled: false}")
    print(f"landmark_color: {vec(room['landmark_color'])}")
    print("landmarks:")
    for p in room["landmarks"]:
        print(f"  - {vec(p)}")
    print("quads:")
    names = ["wall_back", "wall_left", "wall_right"] + [f"poster{i}" for i in range(1, 6)]
    for q, name in zip(room["quads"], names):
        print(quad(q["corner_m"], q["u_edge_m"], q["v_edge_m"], f"leaves_{name}.png"))
    for n, box in enumerate(room["boxes"], start=1):
        for corner, u, v, face in box_side_faces(box):
            print(quad(corner, u, v, f"leaves_box{n}{face}.png"))
    floor_y = room["ground"]["height_m"]
    k = 1
    for z0 in (-25, -10, 5):
        for x0 in (-8, 0):
            print(quad([x0, floor_y, z0], [8, 0, 0], [0, 0, 15], f"leaves_floor{k}.png"))
            k += 1


if __name__ == "__main__":
    main()
