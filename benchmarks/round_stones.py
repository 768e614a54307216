"""What round stepping stones the robot crosses: a single file of discs, by size and gap.

``python benchmarks/round_stones.py [--radii 0.24 0.27 0.30 0.33] [--gaps 0 0.02 0.04 0.06]
[--robot hrp4] [--expansions 200000] [--json OUT]``

Each world is a start pad, four discs of radius r in a straight file along x at heights
0, 0.05, 0.10 and 0.05 m with gaps g between them (and between the pads and the first and
last disc), and a goal pad, over a pit (``base: hole``; 0.02 m cells). Each is planned by
the optimal planner on the dense lattice (``--planner optimal``, ``optimal_lattice:
dense``), capped at ``--expansions`` expansions (deterministic: no wall-time budget). A
cell reads the fewest steps, ``proof`` where the dense field joins no chain of lattice
steps from the start to the goal (a proof for the lattice, not for footsteps off its
2 cm / 0.1 rad grid), or ``cap`` where the cap stopped the search, with its bound.
For comparison it also plans a file of 0.45 m square stones with 0.05 m gaps (the stones
of ``worlds/hard/stepping_stones.yaml``, one row of them). Writes the table as JSON under
``benchmarks/results/`` (``round_stones.json`` by default).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stairkit.maps.prepared import prepare_world  # noqa: E402
from stairkit.planner.api import PlanOptions, plan_world  # noqa: E402

HEIGHTS = (0.0, 0.05, 0.10, 0.05)


def world_text(shape: str, size: float, gap: float, robot: str) -> str:
    """A single file of four stones (``disc`` of radius ``size`` or ``square`` of side)."""
    half = size if shape == "disc" else size / 2.0
    lines = ["stairkit: 1", f"name: {shape}_{round(size * 100)}_{round(gap * 100)}",
             f"robot: {robot}", "map: {resolution: 0.02, extent: [0.0, 0.0, 6.0, 2.6], "
             "base: hole}", "patches:",
             "  - {name: start-pad, height: 0.0, rect: {min: [0.0, 0.0], max: [1.2, 2.6]}}"]
    x = 1.2 + gap + half
    for k, z in enumerate(HEIGHTS):
        if shape == "disc":
            body = f"circle: {{center: [{x:.4f}, 1.3], radius: {size:.4f}}}"
        else:
            body = (f"rect: {{min: [{x - half:.4f}, {1.3 - half:.4f}], "
                    f"max: [{x + half:.4f}, {1.3 + half:.4f}]}}")
        lines.append(f"  - {{name: stone{k}, height: {z:.2f}, {body}}}")
        x += 2.0 * half + gap
    end = x - half
    lines += [f"  - {{name: goal-pad, height: 0.0, rect: {{min: [{end:.4f}, 0.0], "
              "max: [6.0, 2.6]}}",
              "planner: {optimal_lattice: dense}",
              "start: {left: [0.6, 1.425, 0.0], right: [0.6, 1.175, 0.0], support: right}",
              f"goal: {{center: [{min(end + 0.5, 5.6):.4f}, 1.3], radius: 0.3}}"]
    return "\n".join(lines) + "\n"


def plan_one(text: str, folder: Path, expansions: int) -> dict[str, object]:
    """Plan one world text; its steps, or why there is no plan."""
    path = folder / "world.yaml"
    path.write_text(text)
    prepared = prepare_world(path)
    t0 = time.process_time()
    outcome = plan_world(prepared.world, prepared.robot, prepared.emap, None,
                         PlanOptions(planner="optimal", iterations=expansions))
    cpu = time.process_time() - t0
    if outcome.success:
        return {"result": "steps", "steps": len(outcome.plan.footsteps) - 2, "cpu_s": cpu}
    reason = outcome.reason or ""
    kind = "proof" if "holds no plan" in reason else "cap"
    return {"result": kind, "steps": None, "cpu_s": cpu, "reason": reason[:400]}


def _cell(row: dict[str, object]) -> str:
    if row["result"] == "steps":
        return str(row["steps"])
    return str(row["result"])


def main(argv: list[str] | None = None) -> int:
    """Run the grid; print the table; write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--radii", type=float, nargs="+", default=[0.24, 0.27, 0.30, 0.33])
    parser.add_argument("--gaps", type=float, nargs="+", default=[0.0, 0.02, 0.04, 0.06])
    parser.add_argument("--robot", default="hrp4")
    parser.add_argument("--expansions", type=int, default=200_000)
    parser.add_argument("--json", type=Path,
                        default=ROOT / "benchmarks" / "results" / "round_stones.json")
    args = parser.parse_args(argv)
    rows: list[dict[str, object]] = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cases = [("disc", r, g) for r in args.radii for g in args.gaps]
        cases.append(("square", 0.45, 0.05))
        for shape, size, gap in cases:
            row = {"shape": shape, "size_m": size, "gap_m": gap,
                   **plan_one(world_text(shape, size, gap, args.robot), folder,
                              args.expansions)}
            rows.append(row)
            print(f"{shape:6s} {'r' if shape == 'disc' else 'a'} {size:.2f} m  gap {gap:.2f} m: "
                  f"{_cell(row):>6s}  ({row['cpu_s']:.1f} CPU s)", flush=True)
    print(f"\nsingle file of four discs (rows: radius [m]; columns: gap [m]), {args.robot}, "
          "dense lattice, optimal steps:")
    print("radius | " + " | ".join(f"{g:.2f}" for g in args.gaps))
    for r in args.radii:
        cells = [next(_cell(x) for x in rows if x["shape"] == "disc" and x["size_m"] == r
                      and x["gap_m"] == g) for g in args.gaps]
        print(f"{r:.2f}   | " + " | ".join(cells))
    square = rows[-1]
    print(f"square stones 0.45 m, gap 0.05 m: {_cell(square)}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"robot": args.robot, "expansions": args.expansions,
                                     "command": " ".join(sys.argv), "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
