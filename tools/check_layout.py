#!/usr/bin/python3
"""Checks the two rules of docs/ARCHITECTURE.md that the compiler does not.

1. No include cycle between the folders of core/: a file of core/A including "B/..." makes A
   depend on B ("swarmsim/..." is the public API, core/include/), and the graph of those
   dependencies has no cycle.
2. The SIMD wall: intrinsics, their headers and types, inline asm, target attributes and GCC
   vector types appear only under core/simd/, core/sense/ and core/spatial/ (anywhere else in
   core/, plugins/, prj/, tools/bench/ and tests/, the code says it with core/simd's wrappers).

usage: tools/check_layout.py [--graph]   exit 0 both hold, 1 one does not
"""

from pathlib import Path
import re
import sys

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "core"
SOURCES = (".h", ".cpp")
# where vector code may be written raw
WALLED = ("core/simd/", "core/sense/", "core/spatial/")
SCANNED = ("core", "plugins", "prj", "tools/bench", "tests")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"/]+)/[^"]+"', re.M)
RAW = [
    (re.compile(r"#\s*include\s*<\w*intrin\.h>"), "an intrinsics header"),
    (re.compile(r"\b_mm\d*_\w+\s*\("), "an intrinsic"),
    (re.compile(r"\b__m(64|128|256|512)[id]?\b"), "a vector register type"),
    (re.compile(r"\b(asm|__asm__)\s*(volatile\s*)?\("), "inline asm"),
    (re.compile(r"\btarget(_clones)?\s*\(\s*\""), "a target attribute"),
    (re.compile(r"\bvector_size\s*\("), "a GCC vector type"),
    (re.compile(r"__builtin_(shufflevector|ia32_\w+|cpu_supports)\b"), "a vector builtin"),
]


def sources(folder):
    return sorted(p for p in folder.rglob("*") if p.suffix in SOURCES and p.is_file())


def folder_graph():
    """folder -> {folder it includes from: an example file}"""
    graph = {}
    for path in sources(CORE):
        relative = path.relative_to(CORE)
        if len(relative.parts) < 2:
            continue
        here = relative.parts[0]
        graph.setdefault(here, {})
        for target in INCLUDE.findall(path.read_text(errors="replace")):
            there = "include" if target == "swarmsim" else target
            if there != here and (CORE / there).is_dir():
                graph[here].setdefault(there, str(path.relative_to(ROOT)))
    return graph


def cycles(graph):
    """the strongly connected components of more than one folder (Tarjan)"""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def raw_vector_code():
    """(file, line, what) for every piece of raw vector code outside the walled folders"""
    hits = []
    for top in SCANNED:
        for path in sources(ROOT / top):
            relative = str(path.relative_to(ROOT))
            if relative.startswith(WALLED):
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                code = line.split("//", 1)[0]
                for pattern, what in RAW:
                    if pattern.search(code):
                        hits.append((relative, number, what))
    return hits


def main(argv):
    graph = folder_graph()
    if "--graph" in argv:
        for folder in sorted(graph):
            print(f"{folder} -> {', '.join(sorted(graph[folder])) or '(nothing)'}")
    ok = True
    for component in cycles(graph):
        ok = False
        print(f"check_layout: the folders {', '.join(component)} include each other:",
              file=sys.stderr)
        for a in component:
            for b in component:
                if b in graph.get(a, {}):
                    print(f"  {a} -> {b} (e.g. {graph[a][b]})", file=sys.stderr)
    for relative, number, what in raw_vector_code():
        ok = False
        print(f"check_layout: {relative}:{number}: {what} outside {', '.join(WALLED)} "
              "(use core/simd's wrappers)", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
