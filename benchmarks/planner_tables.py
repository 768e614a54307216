"""docs/results.md's Tables 1-4 from a campaign folder (``stairkit campaign``).

The tables come from a campaign run (``campaigns/paper_tables.yaml`` and
``campaigns/paper_table4.yaml`` into one folder); this script writes that folder's report
(``stairkit campaign report``) and puts its tables into docs/results.md between the markers
``<!-- campaign-tables:begin -->`` and ``<!-- campaign-tables:end -->``, leaving the rest of
the file as it is.

    python -m stairkit campaign run campaigns/paper_tables.yaml -o build/paper_tables
    python benchmarks/planner_tables.py build/paper_tables

The paper's numbers live in ``stairkit/campaign/data/paper_tables.csv``;
:data:`PAPER_RRTSTAR` and :data:`PAPER_MIN_STEPS` are read from it (for bench_planner.py).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stairkit.campaign.paper import paper_rows  # noqa: E402

__all__ = ["BEGIN", "END", "PAPER_MIN_STEPS", "PAPER_RRTSTAR", "splice"]

BEGIN, END = "<!-- campaign-tables:begin -->", "<!-- campaign-tables:end -->"

#: The paper's Tables 1-3: (avg cost, min cost, max cost, iterations, tree size,
#: successes of 100) by criterion, world and budget [s].
PAPER_RRTSTAR: dict[str, dict[str, dict[float, tuple[float, ...]]]] = {}
for _row in paper_rows():
    if _row.planner == "rrtstar":
        PAPER_RRTSTAR.setdefault(_row.criterion, {}).setdefault(_row.world, {})[
            _row.budget_s] = (_row.avg_cost, _row.min_cost, _row.max_cost, _row.iterations,
                              _row.tree_size, _row.successes)

#: Minimal step counts the paper reports (Table 1, 25 s, min cost).
PAPER_MIN_STEPS = {world: int(rows[25.0][1]) for world, rows in PAPER_RRTSTAR["steps"].items()}


def splice(document: str, tables: str) -> str:
    """``document`` with the text between the markers replaced by ``tables``."""
    if BEGIN in document and END in document:
        head, rest = document.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        return f"{head}{BEGIN}\n{tables.strip()}\n{END}{tail}"
    return f"{document.rstrip()}\n\n{BEGIN}\n{tables.strip()}\n{END}\n"


def main() -> None:
    from stairkit.campaign import write_report

    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", type=Path, help="campaign results folder")
    parser.add_argument("--markdown", type=Path, default=ROOT / "docs" / "results.md")
    args = parser.parse_args()
    write_report(args.folder)
    tables = (args.folder / "tables.md").read_text(encoding="utf-8")
    tables = tables.split("\n", 1)[1].replace("\n### ", "\n#### ")  # drop the title
    document = args.markdown.read_text(encoding="utf-8") if args.markdown.is_file() else ""
    args.markdown.write_text(splice(document, tables), encoding="utf-8")
    print(f"-> {args.markdown}")


if __name__ == "__main__":
    main()
