#!/usr/bin/env python3
"""Regenerates the generated sections of README.md from the project's own commands.

usage: update-readme.py BUILD_DIR
Sections between <!-- NAME:begin --> and <!-- NAME:end --> are replaced:
  keys     the output of `episervo keys`
  results  the results table of the Fig. 2, Fig. 4 and Table I scenarios (results-table.py)
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def replace(text, name, body):
    pattern = re.compile(r"(<!-- %s:begin -->\n).*?(<!-- %s:end -->)" % (name, name), re.S)
    if not pattern.search(text):
        raise SystemExit("README.md has no section " + name)
    return pattern.sub(lambda m: m.group(1) + body.rstrip("\n") + "\n" + m.group(2), text)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = os.path.join(argv[1], "episervo")
    readme = os.path.join(ROOT, "README.md")
    text = open(readme).read()
    keys = subprocess.run([binary, "keys"], check=True, capture_output=True, text=True).stdout
    text = replace(text, "keys", keys)
    scen = os.path.join(ROOT, "config", "scenarios")
    cases = sorted(f for f in os.listdir(scen) if re.match(r"(fig2_|fig4_|table1_).*\.yaml$", f))
    with tempfile.TemporaryDirectory() as tmp:
        table = subprocess.run([sys.executable, os.path.join(ROOT, "src", "scripts", "results-table.py"), binary, tmp]
                               + [os.path.join(scen, c) for c in cases], check=True, capture_output=True,
                               text=True).stdout
    text = replace(text, "results", table)
    open(readme, "w").write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
