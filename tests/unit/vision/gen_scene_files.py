# Generates scenes/default.yaml, scenes/planar.yaml and tests/unit/vision/scene_landmarks.h
# (the same landmarks and surfaces as C++ literals, for test_scene_visibility.cpp, which reads
# nothing from disk). Run: python3 tests/unit/vision/gen_scene_files.py (not part of the build).
import math
import os
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))

def r3(v): return [round(x, 3) + 0.0 for x in v]
def fmt(v): return "[" + ", ".join(("%.3f" % x).rstrip("0").rstrip(".") if "." in ("%.3f" % x) else "%g" % x for x in v) + "]"
def fnum(x):
    s = "%.3f" % x
    s = s.rstrip("0").rstrip(".")
    return s if s not in ("-0", "") else "0"
def fv(v): return "[" + ", ".join(fnum(x) for x in v) + "]"

def tex(pattern, a, b, cell):
    return "{pattern: %s, color_a: %s, color_b: %s, cell_m: %s}" % (pattern, fv(a), fv(b), fnum(cell))

def box_front_corners(center, size, yaw_deg):
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    out = []
    for ly in (-size[1] / 2, size[1] / 2):          # top edge first (y down), then bottom
        for lx in (-size[0] / 2, size[0] / 2):
            lz = -size[2] / 2                        # the face whose normal is -z (towards the robot)
            x = center[0] + c * lx + s * lz
            z = center[2] - s * lx + c * lz
            out.append(r3([x, center[1] + ly, z]))
    return out

def box_side_corners(center, size, yaw_deg):
    """The two far corners of the side face turned towards -z (+x face for yaw > 0, -x for yaw < 0)."""
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    lx = size[0] / 2 if yaw_deg > 0 else -size[0] / 2
    lz = size[2] / 2
    return [r3([center[0] + c * lx + s * lz, center[1] + ly, center[2] - s * lx + c * lz]) for ly in (-size[1] / 2, size[1] / 2)]

def quad_corners(corner, u, v):
    return [r3([corner[i] + a * u[i] + b * v[i] for i in range(3)]) for b in (0, 1) for a in (0, 1)]

def scene_default():
    quads, boxes, landmarks = [], [], []
    # Back wall (z = 20) and two side walls (x = -8, x = 8), 5 m tall from the floor (y = 0.5).
    quads.append(("back wall", [-12, -4.5, 20], [24, 0, 0], [0, 5, 0], tex("checker", [0.75, 0.72, 0.65], [0.65, 0.62, 0.55], 1.0), False))
    quads.append(("left wall", [-8, -4.5, 3], [0, 0, 17], [0, 5, 0], tex("checker", [0.7, 0.75, 0.7], [0.6, 0.65, 0.6], 1.0), False))
    quads.append(("right wall", [8, -4.5, 20], [0, 0, -17], [0, 5, 0], tex("checker", [0.7, 0.7, 0.78], [0.6, 0.6, 0.68], 1.0), False))
    # Posters 5 cm in front of the walls; their corners are landmarks.
    posters = [
        ("poster back left", [-7, -2.5, 19.95], [3, 0, 0], [0, 2, 0], tex("checker", [0.9, 0.9, 0.2], [0.2, 0.2, 0.6], 0.5)),
        ("poster back centre", [-1.5, -3.0, 19.95], [3, 0, 0], [0, 2, 0], tex("stripes", [0.95, 0.95, 0.95], [0.1, 0.5, 0.2], 0.25)),
        ("poster back right", [4, -2.5, 19.95], [3, 0, 0], [0, 2, 0], tex("checker", [0.95, 0.5, 0.1], [0.1, 0.1, 0.1], 0.5)),
        ("poster left wall", [-7.95, -2.5, 15.5], [0, 0, 3], [0, 2, 0], tex("stripes", [0.2, 0.6, 0.9], [0.95, 0.95, 0.95], 0.25)),
        ("poster right wall", [7.95, -2.5, 18.5], [0, 0, -3], [0, 2, 0], tex("checker", [0.8, 0.1, 0.5], [0.95, 0.95, 0.95], 0.5)),
    ]
    for name, c, u, v, t in posters:
        quads.append((name, c, u, v, t, True))
        landmarks += [(name, p) for p in quad_corners(c, u, v)]
    # Boxes standing on the floor (bottom at y = 0.5); the corners of the face towards -z are landmarks.
    box_defs = [
        ("box 1", [-3, -0.25, 9], [1.5, 1.5, 1.5], 20, tex("stripes", [0.6, 0.3, 0.1], [0.9, 0.8, 0.6], 0.25)),
        ("box 2", [2.5, -0.5, 12], [2, 2, 2], -15, tex("checker", [0.2, 0.3, 0.7], [0.85, 0.85, 0.9], 0.5)),
        ("box 3", [0.8, 0.0, 6.5], [1, 1, 1], 35, tex("checker", [0.1, 0.55, 0.3], [0.9, 0.9, 0.8], 0.25)),
        ("box 4", [-5.5, -0.75, 14], [1.5, 2.5, 1.5], 0, tex("stripes", [0.5, 0.5, 0.5], [0.9, 0.6, 0.2], 0.25)),
        ("box 5", [5.5, -0.25, 8], [1.2, 1.5, 1.2], 10, tex("stripes", [0.7, 0.2, 0.2], [0.95, 0.9, 0.85], 0.25)),
        ("box 6", [-1.8, -0.5, 12.5], [1.4, 2, 1.4], 25, tex("checker", [0.6, 0.6, 0.2], [0.3, 0.3, 0.1], 0.35)),
        ("box 7", [3.6, -0.4, 15.5], [1.6, 1.8, 1.6], -20, tex("stripes", [0.3, 0.6, 0.6], [0.9, 0.95, 0.95], 0.25)),
    ]
    side_faces = {"box 1", "box 2", "box 3", "box 6", "box 7"}
    for name, c, s, yaw, t in box_defs:
        boxes.append((name, c, s, yaw, t))
        landmarks += [(name, p) for p in box_front_corners(c, s, yaw)]
        if name in side_faces:
            landmarks += [(name + " side", p) for p in box_side_corners(c, s, yaw)]
    # Points on the floor (y = 0.5), at corners of its 1 m checker.
    for p in ([-2, 0.5, 5], [2, 0.5, 5], [-4, 0.5, 7], [4, 0.5, 10], [0, 0.5, 9], [-1, 0.5, 15], [1, 0.5, 17],
              [-6, 0.5, 11], [-3, 0.5, 6], [3, 0.5, 7], [-5, 0.5, 13], [5, 0.5, 12], [-3, 0.5, 16], [2, 0.5, 9]):
        landmarks.append(("floor", r3(p)))
    return "default", quads, boxes, landmarks

def scene_planar():
    quads, landmarks = [], []
    quads.append(("wall", [-6, -3.75, 10], [12, 0, 0], [0, 4.25, 0], tex("checker", [0.85, 0.85, 0.8], [0.3, 0.3, 0.35], 0.75), False))
    for y in (-3.0, -2.25, -1.5, -0.75, 0.0):
        for x in [-5.25 + 0.75 * k for k in range(15)]:
            landmarks.append(("wall", r3([x, y, 10])))
    return "planar", quads, [], landmarks

def write_yaml(path, name, quads, boxes, landmarks, comment):
    L = []
    L += ["# " + line for line in comment]
    L.append("# Generated by tests/unit/vision/gen_scene_files.py with a C++ copy for the tests: edit both together.")
    L.append("name: %s" % name)
    L.append("background: [0.8, 0.85, 0.9]")
    L.append("ground: {enabled: true, height_m: 0.5, half_extent_m: 40, texture: %s}" % tex("checker", [0.55, 0.55, 0.55], [0.35, 0.35, 0.35], 1.0))
    L.append("landmark_color: [1, 0.1, 0.1]")
    L.append("landmarks:")
    last = None
    for src, p in landmarks:
        if src != last:
            L.append("  # %s" % src)
            last = src
        L.append("  - %s" % fv(p))
    L.append("quads:")
    for qname, c, u, v, t, _ in quads:
        L.append("  # %s" % qname)
        L.append("  - {corner_m: %s, u_edge_m: %s, v_edge_m: %s, texture: %s}" % (fv(c), fv(u), fv(v), t))
    if boxes:
        L.append("boxes:")
        for bname, c, s, yaw, t in boxes:
            L.append("  # %s" % bname)
            L.append("  - {center_m: %s, size_m: %s, yaw_deg: %s, texture: %s}" % (fv(c), fv(s), fnum(yaw), t))
    else:
        L.append("boxes: []")
    open(path, "w").write("\n".join(L) + "\n")

def cpp_array(name, pts):
    return "inline const std::vector<std::array<double, 3>>& %s() {\n  static const std::vector<std::array<double, 3>> v = {\n%s\n  };\n  return v;\n}\n" % (
        name, "\n".join("      {%s, %s, %s}," % tuple(fnum(x) for x in p) for p in pts))

d = scene_default(); p = scene_planar()
common = ["World frame = target camera frame (x right, y down, z forward) [m]; the camera moves in",
          "the plane y = 0; the floor is y = +0.5. Box yaw: world = center + R_y(yaw) * local with",
          "R_y = [cos 0 sin; 0 1 0; -sin 0 cos] (right-handed about +y)."]
write_yaml(ROOT + "/scenes/default.yaml", *d, ["episervo default scene: a room with a back wall (z = 20), two side walls (x = -8, 8),",
           "five posters and seven boxes. Landmarks: poster corners, the corners of each box's face",
           "towards -z (the robot approaches from z < 0), of the side face turned towards -z, and",
           "points on the floor (outside the boxes). Non-planar."] + common)
write_yaml(ROOT + "/scenes/planar.yaml", *p, ["episervo planar scene: every landmark on one wall (z = 10), at corners of its 0.75 m",
           "checker. Epipolar geometry is degenerate here: the estimator must refuse (flag `degenerate`)."] + common)

H = ["#pragma once",
     "// GENERATED by tests/unit/vision/gen_scene_files.py together with scenes/default.yaml and",
     "// scenes/planar.yaml (same numbers): the",
     "// landmark lists and surfaces of the two scene files, so the visibility test reads nothing",
     "// from disk. Regenerate both if you edit either.",
     "#include <array>", "#include <vector>", "",
     "namespace episervo {", "namespace vision {", "namespace testing {", ""]
H.append(cpp_array("defaultSceneLandmarks", [q for _, q in d[3]]))
H.append(cpp_array("planarSceneLandmarks", [q for _, q in p[3]]))
H.append("struct QuadDef {\n  std::array<double, 3> corner, u, v;\n};\nstruct BoxDef {\n  std::array<double, 3> center, size;\n  double yaw_deg;\n};\n")
H.append("inline const std::vector<QuadDef>& defaultSceneQuads() {\n  static const std::vector<QuadDef> v = {\n%s\n  };\n  return v;\n}\n" % "\n".join(
    "      {{%s}, {%s}, {%s}}," % (", ".join(fnum(x) for x in c), ", ".join(fnum(x) for x in u), ", ".join(fnum(x) for x in v)) for _, c, u, v, _, _ in d[1]))
H.append("inline const std::vector<BoxDef>& defaultSceneBoxes() {\n  static const std::vector<BoxDef> v = {\n%s\n  };\n  return v;\n}\n" % "\n".join(
    "      {{%s}, {%s}, %s}," % (", ".join(fnum(x) for x in c), ", ".join(fnum(x) for x in s), fnum(yaw)) for _, c, s, yaw, _ in d[2]))
H.append("inline const std::vector<QuadDef>& planarSceneQuads() {\n  static const std::vector<QuadDef> v = {\n%s\n  };\n  return v;\n}\n" % "\n".join(
    "      {{%s}, {%s}, {%s}}," % (", ".join(fnum(x) for x in c), ", ".join(fnum(x) for x in u), ", ".join(fnum(x) for x in v)) for _, c, u, v, _, _ in p[1]))
H += ["}  // namespace testing", "}  // namespace vision", "}  // namespace episervo", ""]
open(ROOT + "/tests/unit/vision/scene_landmarks.h", "w").write("\n".join(H))
print(len(d[3]), "default landmarks,", len(p[3]), "planar landmarks")
