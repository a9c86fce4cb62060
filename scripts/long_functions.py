#!/usr/bin/env python3
"""Lists Rust functions longer than a limit (default 150 lines), longest first.

    scripts/long_functions.py [--limit N] DIR...

A function runs from its `fn` line to the line of its closing brace at the same
indentation (rustfmt layout), doc comments excluded.
"""
import argparse
import re
from pathlib import Path

FN = re.compile(r"^(\s*)(pub(\([^)]*\))?\s+)?(const\s+)?(async\s+)?(unsafe\s+)?(extern\s+\"C\"\s+)?fn\s+(\w+)")


def functions(path):
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        m = FN.match(line)
        if not m or line.rstrip().endswith(";"):
            continue
        indent = m.group(1)
        for j in range(i + 1, len(lines)):
            if lines[j].startswith(indent + "}") and not lines[j].startswith(indent + "} else"):
                yield m.group(8), i + 1, j - i + 1
                break


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--limit", type=int, default=150)
    p.add_argument("dirs", nargs="+", type=Path)
    a = p.parse_args()
    found = []
    for d in a.dirs:
        for f in sorted(d.rglob("*.rs")):
            found += [(n, f, line, name) for name, line, n in functions(f) if n > a.limit]
    for n, f, line, name in sorted(found, reverse=True):
        print(f"{n:5}  {f}:{line}  {name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
