#!/usr/bin/env python3
"""The include graph flows one way: a file of include/mpsk/<folder> or src/<folder> includes
only headers of its own folder or of folders below it in LAYERS (docs/architecture.md).
Exits 1 naming every include that runs back up, or a folder missing from the list."""
import pathlib
import re
import sys

# Lowest first. A folder may include itself and anything earlier in the list.
LAYERS = [
    "config",  # the deck as plain data, DeckError
    "core",  # particles, neighbours, lattice, operators, the neighbour loop
    "io",  # deck parsing, frames, checkpoints, CSV
    "parallel",  # runtime, ghost exchange, slabs and halos
    "scene",  # the deck's shapes made particles
    "boundary",  # tanks' faces, wall guard
    "physics",  # force effects and their models
    "pressure/solvers",  # CG, preconditioners, HYPRE
    "pressure",  # pressure sources, PPE assembly
    "stepping",  # the step
    "probes",  # measurements of the flow (energies, crater depth) and their registry
    "run",  # run loop, output cadence, start-up and restart
    "app",  # command line, check, cost model
]
RANK = {name: i for i, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"mpsk/([^"]+)"', re.M)


def folder_of(relative: pathlib.PurePath) -> str:
    """The deepest listed folder holding a path relative to include/mpsk or src."""
    parts = relative.parts[:-1]
    for n in range(len(parts), 0, -1):
        name = "/".join(parts[:n])
        if name in RANK:
            return name
    return "/".join(parts) or "."


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    for base in (root / "include" / "mpsk", root / "src"):
        for path in sorted(base.rglob("*.[ch]pp")):
            own = folder_of(path.relative_to(base))
            where = path.relative_to(root)
            if own not in RANK:
                problems.append(f"{where}: folder '{own}' is not in LAYERS")
                continue
            for target in INCLUDE.findall(path.read_text()):
                other = folder_of(pathlib.PurePath(target))
                if other not in RANK:
                    problems.append(f"{where}: includes mpsk/{target}, outside every layer")
                elif RANK[other] > RANK[own]:
                    problems.append(f"{where} ({own}) includes mpsk/{target} ({other}), a layer above it")
    for p in problems:
        print(p)
    print(f"check_layers: {len(problems)} include(s) against the layering")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
