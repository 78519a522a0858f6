#!/usr/bin/env python3
"""The library's declared dependencies are its includes: for every area of solver/, the
biofsi_<area> targets named in solver/CMakeLists.txt (DEPENDS of biofsi_area, the program's
target_link_libraries for app/) must be exactly the other areas its files include, and the
graph must have no cycle. So a new include shows up as a missing dependency here, and a
dependency nothing uses as an extra one, instead of both going unnoticed behind transitive
linking. Usage: check_dependencies.py [SOLVER_DIR]"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#include "([a-z_]+)/', re.M)


def declared(cmake_text):
    deps = {}
    for name, args in re.findall(r"biofsi_area\((\w+)([^)]*)\)", cmake_text):
        deps[name] = set(re.findall(r"biofsi_(\w+)", args))
    link = re.search(r"target_link_libraries\(biofsi PRIVATE([^)]*)\)", cmake_text)
    if link:
        deps["app"] = set(re.findall(r"biofsi_(\w+)", link.group(1)))
    return deps


def included(solver, area):
    used = set()
    for f in (solver / area).rglob("*"):
        if f.suffix in (".hpp", ".cpp"):
            used |= set(INCLUDE.findall(f.read_text()))
    used.discard(area)
    return used


def cycle(deps):
    state = {}

    def visit(node, path):
        if state.get(node) == "open":
            return path[path.index(node):] + [node]
        if state.get(node) == "done":
            return None
        state[node] = "open"
        for d in sorted(deps.get(node, ())):
            found = visit(d, path + [node])
            if found:
                return found
        state[node] = "done"
        return None

    for n in sorted(deps):
        found = visit(n, [])
        if found:
            return found
    return None


def main():
    solver = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "solver"
    deps = declared((solver / "CMakeLists.txt").read_text())
    problems = []
    for area in sorted(deps):
        uses = included(solver, area)
        if uses - deps[area]:
            problems.append(f"{area}: includes {sorted(uses - deps[area])} but CMake does not declare them")
        if deps[area] - uses:
            problems.append(f"{area}: CMake declares {sorted(deps[area] - uses)} but no file includes them")
    areas = {p.name for p in solver.iterdir() if p.is_dir() and (any(p.rglob("*.cpp")) or any(p.rglob("*.hpp")))}
    for area in sorted(areas - set(deps) - {"cmake"}):
        problems.append(f"{area}: a folder of solver/ with no CMake target")
    loop = cycle(deps)
    if loop:
        problems.append("dependency cycle: " + " -> ".join(loop))
    for p in problems:
        print("check_dependencies:", p)
    print(f"check_dependencies: {len(deps)} areas, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
