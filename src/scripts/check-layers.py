#!/usr/bin/env python3
"""The layering check of the build: fails when an #include runs up (or across) the layers.

    check-layers.py ROOT LAYER:DEP,DEP ...

Each argument names a layer and the layers it builds on directly (src/CMakeLists.txt declares
them, with episervo_layer()). A layer's files are include/episervo/<layer>/** and src/<layer>/**;
each `#include "episervo/<other>/..."` in them must name the layer itself or one below it (the
transitive closure of its dependencies). Also refused: a quoted include reaching into another
folder (`"../x.h"`) unless it stays within the layer's own src/<layer>/ (its private headers, e.g.
src/vision/estimators/), a layer folder no argument declares, and third-party headers outside the
place the README gives them: yaml-cpp only in src/io, OpenCV, OSMesa and GL never in a public
header (include/). Prints one line per violation (FILE:LINE: what) and exits 1; silent otherwise.
"""

import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}
NOT_LAYERS = {"scripts"}  # src/scripts: build and analysis scripts, no C++


def closure(layer, direct):
    seen, stack = set(), [layer]
    while stack:
        current = stack.pop()
        if current in seen:
            continue
        seen.add(current)
        stack.extend(direct.get(current, []))
    return seen


def layer_files(root, layer):
    for base in (root / "include" / "episervo" / layer, root / "src" / layer):
        if base.is_dir():
            yield from (p for p in sorted(base.rglob("*")) if p.suffix in SOURCE_SUFFIXES)


def third_party_problem(path, root, layer, header):
    public = (root / "include") in path.parents
    if header.startswith("yaml-cpp/") and layer != "io":
        return "yaml-cpp outside src/io (YAML lives in the io layer only)"
    if public and header.startswith(("opencv2/", "GL/")):
        return f"<{header}> in a public header (OpenCV and OSMesa stay inside their .cpp files)"
    return None


def private_header(path, root, layer, header):
    """A quoted include that names an existing file of the layer's own src/<layer>/ tree."""
    own = (root / "src" / layer).resolve()
    target = (path.parent / header).resolve()
    return target.is_file() and own in target.parents


def check_file(path, root, layer, allowed):
    problems = []
    for number, line in enumerate(path.read_text(errors="replace").splitlines(), start=1):
        match = INCLUDE.match(line)
        if not match:
            continue
        quote, header = match.groups()
        where = f"{path.relative_to(root)}:{number}"
        if quote == "<":
            problem = third_party_problem(path, root, layer, header)
            if problem:
                problems.append(f"{where}: {problem}")
            continue
        if header.startswith("episervo/"):
            target = header.split("/")[1]
            if target not in allowed:
                below = ", ".join(sorted(allowed - {layer})) or "none"
                problems.append(f"{where}: layer `{layer}` includes `{header}` of layer `{target}` "
                                f"(it may include its own headers and those of: {below})")
        elif "/" in header and not private_header(path, root, layer, header):
            problems.append(f"{where}: `{header}`: include another folder's header as \"episervo/<layer>/...\"")
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1]).resolve()
    direct = {}
    for spec in argv[2:]:
        name, _, deps = spec.partition(":")
        direct[name] = [d for d in deps.split(",") if d]
    problems = []
    for folder in sorted({p.name for p in (root / "include" / "episervo").iterdir() if p.is_dir()} |
                         {p.name for p in (root / "src").iterdir() if p.is_dir()}):
        if folder not in direct and folder not in NOT_LAYERS:
            problems.append(f"{folder}: a folder of src/ or include/episervo/ that is no layer of src/CMakeLists.txt")
    for layer in direct:
        allowed = closure(layer, direct)
        for path in layer_files(root, layer):
            problems += check_file(path, root, layer, allowed)
    for problem in problems:
        print(f"check-layers: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
