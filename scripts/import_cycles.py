#!/usr/bin/env python3
"""Finds import cycles between sibling modules of Rust crates.

    scripts/import_cycles.py CRATE_SRC_DIR...      (e.g. core/src master/src)

Every `crate::a::b…` and `super::…` path in a file is an edge from the file's module
to the deepest module the path names. An edge between two modules counts between
their ancestors that are siblings (children of the modules' lowest common ancestor),
so `casting::porosity -> casting::config::X` is the edge porosity -> config inside
`casting`, and `casting::simulation::melt -> bifilm::efg` is casting -> bifilm at the
crate root. A parent using its own child (or a child its parent) is not a cycle.
Prints each strongly connected set of two or more siblings, with one file:line per
edge, and exits 1 when there is any.
"""
import re
import sys
from pathlib import Path

PATH = re.compile(r"\b(crate|super(?:::super)*)((?:::[a-z_][a-z0-9_]*)+)")


def module_of(src, f):
    parts = list(f.relative_to(src).with_suffix("").parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)


def strip_comments(line):
    return line.split("//", 1)[0]


def edges(src):
    files = sorted(src.rglob("*.rs"))
    modules = {module_of(src, f) for f in files}
    out = []
    for f in files:
        me = module_of(src, f)
        for n, line in enumerate(f.read_text().splitlines(), 1):
            code = strip_comments(line)
            # `use crate::a::{b, c::d}` names several paths: expand one level of braces.
            for m in PATH.finditer(code):
                head, tail = m.group(1), m.group(2)
                names = [p for p in tail.split("::") if p]
                if head == "crate":
                    base = ()
                else:
                    ups = head.count("super")
                    # `super` inside a file module refers to the parent of that module
                    base = me[: len(me) - ups] if len(me) >= ups else ()
                target = base
                for name in names:
                    if base + tuple(names[: names.index(name) + 1]) in modules:
                        target = base + tuple(names[: names.index(name) + 1])
                brace = code[m.end():]
                if brace.startswith("::{"):
                    for sub in re.findall(r"([a-z_][a-z0-9_]*)::", brace.split("}", 1)[0]):
                        if target + (sub,) in modules:
                            out.append((me, target + (sub,), f, n))
                out.append((me, target, f, n))
    return out


def sibling_edge(a, b):
    k = 0
    while k < min(len(a), len(b)) and a[k] == b[k]:
        k += 1
    if k == len(a) or k == len(b):
        return None  # one contains the other
    return a[:k], a[k], b[k]


def cycles(src):
    graph = {}
    where = {}
    for a, b, f, n in edges(src):
        e = sibling_edge(a, b)
        if e is None:
            continue
        parent, x, y = e
        graph.setdefault(parent, {}).setdefault(x, set()).add(y)
        where.setdefault((parent, x, y), f"{f}:{n}")
    found = []
    for parent, g in graph.items():
        for comp in tarjan(g):
            if len(comp) > 1:
                found.append((parent, sorted(comp), g))
    return found, where


def tarjan(g):
    index, low, stack, on, comps = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in g.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            comps.append(comp)

    for v in list(g):
        if v not in index:
            visit(v)
    return comps


def main(dirs):
    bad = 0
    for d in dirs:
        src = Path(d)
        found, where = cycles(src)
        for parent, comp, g in found:
            bad += 1
            name = "::".join(parent) or "crate root"
            print(f"{src}: cycle among {{{', '.join(comp)}}} in {name}")
            for x in comp:
                for y in sorted(g.get(x, ())):
                    if y in comp:
                        print(f"  {x} -> {y}  ({where[(parent, x, y)]})")
        if not found:
            print(f"{src}: no import cycle")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or ["src"]))
