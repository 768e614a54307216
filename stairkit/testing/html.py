"""A static HTML page of a regression run: ``DIR/index.html`` and its pictures.

One section per world (``<section class="world pass|fail" id="world-<name>">``) with its
summary line, a table of every check (status, measured, bound, message; failing rows
marked ``class="check failed"``) and the world, plan, gait and golden-difference pictures,
copied beside it as ``<world>-<kind>.png``. It needs no network.
"""

from __future__ import annotations

import html
import json
import shutil
from datetime import datetime, timezone
from pathlib import Path

from stairkit.export import AtomicOutput
from stairkit.testing.records import WorldReport

__all__ = ["write_html"]

_STYLE = """
body { font-family: sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; }
.summary { font-family: monospace; }
section.world { border: 1px solid #ccc; border-left: 8px solid #2ca02c; margin: 1em 0;
  padding: 0.5em 1em; }
section.world.fail { border-left-color: #d62728; background: #fff6f6; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ddd; padding: 2px 6px; text-align: left; vertical-align: top; }
tr.failed td { background: #f8d0d0; }
tr.skipped td { color: #888; }
.badge { font-weight: bold; padding: 0 0.4em; }
.fail .badge { color: #d62728; } .pass .badge { color: #2ca02c; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure img { max-width: 560px; border: 1px solid #ccc; }
"""
_ORDER = ("world", "plan", "gait", "golden")
#: Marks ``<body data-images="decoded/total">`` once the page has loaded (the page reads
#: the same without it).
_LOADED = ("<script>window.addEventListener('load', function () { var i = "
           "document.images, n = 0; for (var k = 0; k < i.length; k++) { if (i[k].complete "
           "&& i[k].naturalWidth > 0) { n++; } } document.body.dataset.images = n + '/' + "
           "i.length; });</script>")


def _measured(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return json.dumps(value)


def _world_section(report: WorldReport, pictures: dict[str, str]) -> str:
    state = "pass" if report.passed else "fail"
    rows = []
    for c in report.checks:
        kind = " (performance)" if c.performance else ""
        rows.append(
            f'<tr class="check {c.status}"><td>{html.escape(c.name)}{kind}</td>'
            f"<td>{c.status}</td><td>{html.escape(_measured(c.measured))}</td>"
            f"<td>{html.escape(c.bound)}</td><td>{html.escape(c.message)}</td></tr>")
        if c.status == "failed" and c.details.get("runs"):
            seeds = "; ".join(
                f"seed {r['seed']}: {'ok' if r['success'] else 'no plan'}, cost {r['cost']}, "
                f"{r['iterations']} iterations, closest {r['closest_goal_distance']:.3f} m"
                for r in c.details["runs"])
            rows.append(f'<tr class="seeds"><td></td><td colspan="4">{html.escape(seeds)}'
                        "</td></tr>")
    table = ("<table><tr><th>expectation</th><th>status</th><th>measured</th><th>bound</th>"
             "<th>message</th></tr>" + "".join(rows) + "</table>") if rows else \
        "<p>no expectations</p>"
    figures = "".join(
        f'<figure><img src="{html.escape(pictures[k])}" alt="{k} of {html.escape(report.world)}">'
        f"<figcaption>{k}</figcaption></figure>" for k in _ORDER if k in pictures)
    return (f'<section class="world {state}" id="world-{html.escape(report.world)}" '
            f'data-status="{state}"><h2><span class="badge">{state.upper()}</span> '
            f"{html.escape(report.world)}</h2>"
            f'<p class="summary">{html.escape(report.summary_line())}</p>'
            f"<p>{html.escape(report.path)}</p>{table}<div>{figures}</div></section>")


def write_html(folder: Path | str, reports: list[WorldReport]) -> Path:
    """Write ``folder/index.html`` and copy each world's pictures beside it.

    Returns:
        The path of ``index.html``.
    """
    folder = Path(folder)
    failed = [r for r in reports if not r.passed]
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    sections = []
    with AtomicOutput(folder) as out:
        for report in reports:
            local: dict[str, str] = {}
            for kind, source in report.pictures.items():
                name = f"{report.world}-{kind}.png"
                shutil.copyfile(source, out.path(name))
                local[kind] = name
            sections.append(_world_section(report, local))
        head = (f"<h1>stairkit test: {len(reports) - len(failed)} passed, {len(failed)} failed"
                f"</h1><p>{stamp}</p>")
        index = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                 f"<title>stairkit test report</title><style>{_STYLE}</style></head>"
                 f"<body>{head}{''.join(sections)}{_LOADED}</body></html>\n")
        out.path("index.html").write_text(index, encoding="utf-8")
    return folder / "index.html"
