#!/usr/bin/python3
"""Where the chapter 6 step's time goes, from `perf script` output of a call-graph profile.

Usage: perf script -i perf.data | reproductions/chapter6/perf_breakdown.py

Counts only samples under CtcSystem::step (not the set-up). Each sample goes to the part of
the step named by the innermost frame of its stack that matches a part (walking from the
leaf out), so the geometry a wall reflection calls counts as the wall and the same geometry
under the body-force field counts as the body force.
"""
import re
import sys

PARTS = [  # (part, pattern of the frames that belong to it), innermost match wins
    ("membrane bounce-back", r"MembraneSweep|earliest_contact|TriangleGrid|bounce_off_membrane|apply_bounces"),
    ("pair forces", r"pair_force_loop|force_on<|keep_near|add_near_forces|dpd::.*loop<|Simulation::pair_forces"),
    ("neighbour lists", r"NeighbourList::build|CellList|rebuild_neighbour_list|permute|list_is_stale"),
    ("walls (reflection)", r"Simulation::reflect|signed_distance|outward_normal|size_wall_clearance"),
    ("body force (centreline field)", r"add_body_forces|flow_direction"),
    ("adhesion", r"adhesion::|AdhesionModel"),
    ("membrane forces (sub-cycled)", r"cell_forces|cell_force_frequency|integrate_fast|compute_fast_forces|"
                                     r"advance_fast_particles|membrane::"),
    ("integration (positions, velocities)", r"advance_positions|finish_velocities"),
]
compiled = [(name, re.compile(p)) for name, p in PARTS]


def samples(lines):
    stack = []
    for line in lines:
        if not line.strip():
            if stack:
                yield stack
            stack = []
        elif line.startswith((" ", "\t")):
            parts = line.split(None, 1)
            stack.append(parts[1] if len(parts) > 1 else "")
    if stack:
        yield stack


def main():
    counts = {name: 0 for name, _ in PARTS}
    other = 0
    total = 0
    for stack in samples(sys.stdin):
        if not any("CtcSystem::step" in f for f in stack):
            continue
        total += 1
        for frame in stack:  # leaf first
            hit = next((name for name, p in compiled if p.search(frame)), None)
            if hit:
                counts[hit] += 1
                break
        else:
            other += 1
    print(f"samples under CtcSystem::step: {total}")
    print("| part of the step | share |")
    print("|---|---|")
    for name, _ in PARTS:
        print(f"| {name} | {100.0 * counts[name] / max(total, 1):.1f} % |")
    print(f"| other | {100.0 * other / max(total, 1):.1f} % |")


if __name__ == "__main__":
    main()
