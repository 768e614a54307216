"""Malformed world documents, each with the line and key its first error must name.

``CASES`` is a list of ``(case_id, yaml_text, expected_line, expected_key_substring)``.
Every text is rejected by ``stairkit.world.parse_world`` / ``load_world`` with a
``WorldError`` whose first line reads ``FILE:<expected_line>: <key...>: ...`` and whose key
contains ``expected_key_substring``. The CLI tests import this table too (exit code 2, no
traceback, no file written).
"""

from __future__ import annotations

__all__ = ["BASE", "CASES", "replace_lines", "insert_after"]

# A valid world; the line numbers below refer to it.
BASE = """\
stairkit: 1
name: bad
map:
  resolution: 0.1
  extent: [0, 0, 4, 3]
  base: 0.0
patches:
  - name: block
    height: 0.2
    rect: {min: [1, 1], max: [2, 2]}
start:
  left: [0.5, 0.6, 0]
  right: [0.5, 0.4, 0]
  support: left
goal:
  center: [3.5, 2.5]
"""


def replace_lines(first: int, last: int, text: str) -> str:
    """BASE with lines first..last (1-based, inclusive) replaced by ``text`` (may be '')."""
    lines = BASE.splitlines()
    new = text.splitlines() if text else []
    return "\n".join(lines[: first - 1] + new + lines[last:]) + "\n"


def insert_after(line: int, text: str) -> str:
    """BASE with ``text`` inserted after line ``line`` (0: at the top)."""
    lines = BASE.splitlines()
    return "\n".join(lines[:line] + text.splitlines() + lines[line:]) + "\n"


def _set(line: int, text: str) -> str:
    return replace_lines(line, line, text)


_STAIRS = "    stairs: {start: [1, 1], yaw: 0, width: 1, tread: 0.3, rise: 0.1, steps: %s, from: 0}"

CASES: list[tuple[str, str, int, str]] = [
    # format, name, top level
    ("version-not-1", _set(1, "stairkit: 2"), 1, "stairkit"),
    ("version-boolean", _set(1, "stairkit: true"), 1, "stairkit"),
    ("name-with-spaces", _set(2, "name: Bad World"), 2, "name"),
    ("unknown-top-key", insert_after(2, "colour: red"), 3, "colour"),
    ("missing-goal", replace_lines(15, 16, ""), 1, "goal"),
    ("robot-not-text", insert_after(16, "robot: 5"), 17, "robot"),
    # map
    ("map-key-typo", _set(4, "  resoltion: 0.1"), 4, "map.resoltion"),
    ("missing-extent", replace_lines(5, 5, ""), 3, "map.extent"),
    ("extent-bad-type", _set(5, "  extent: [0, 0, four, 3]"), 5, "map.extent"),
    ("extent-not-whole-cells", _set(5, "  extent: [0, 0, 4.05, 3]"), 5, "map.extent"),
    ("extent-inverted", _set(5, "  extent: [4, 0, 0, 3]"), 5, "map.extent"),
    ("extent-huge", _set(5, "  extent: [0, 0, 100000, 100000]"), 5, "map.extent"),
    ("resolution-negative", _set(4, "  resolution: -0.1"), 4, "map.resolution"),
    ("resolution-nan", _set(4, "  resolution: .nan"), 4, "map.resolution"),
    ("base-bad-word", _set(6, "  base: floor"), 6, "map.base"),
    # patches
    ("patches-not-a-list", replace_lines(7, 10, "patches: {a: 1}"), 7, "patches"),
    ("patch-without-shape", replace_lines(10, 10, ""), 8, "patches[0]"),
    ("patch-two-shapes", insert_after(10, "    circle: {center: [1, 1], radius: 0.5}"), 11,
     "patches[0].circle"),
    ("patch-unknown-key", insert_after(9, "    colour: red"), 10, "patches[0].colour"),
    ("rect-negative-size", _set(10, "    rect: {center: [1, 1], size: [0.5, -1]}"), 10,
     "patches[0].rect.size"),
    ("rect-mixed-forms", _set(10, "    rect: {min: [1, 1], size: [1, 1]}"), 10,
     "patches[0].rect"),
    ("rect-max-below-min", _set(10, "    rect: {min: [2, 2], max: [1, 3]}"), 10,
     "patches[0].rect.max"),
    ("height-missing", replace_lines(9, 9, ""), 8, "patches[0].height"),
    ("height-not-a-number", _set(9, "    height: high"), 9, "patches[0].height"),
    ("height-infinite", _set(9, "    height: .inf"), 9, "patches[0].height"),
    ("duplicate-patch-name", insert_after(10, "  - name: block\n    height: 0.1\n"
                                          "    circle: {center: [3, 1], radius: 0.2}"),
     11, "patches[1].name"),
    ("polygon-self-intersecting", _set(10, "    polygon: [[1, 1], [2, 2], [2, 1], [1, 2]]"), 10,
     "patches[0].polygon"),
    ("polygon-two-vertices", _set(10, "    polygon: [[1, 1], [2, 2]]"), 10,
     "patches[0].polygon"),
    ("polygon-bad-vertex", _set(10, "    polygon: [[1, 1], [2, 2, 3], [2, 1]]"), 10,
     "patches[0].polygon[1]"),
    ("circle-zero-radius", _set(10, "    circle: {center: [1, 1], radius: 0}"), 10,
     "patches[0].circle.radius"),
    ("stairs-with-height", _set(10, _STAIRS % "3"), 9, "patches[0].height"),
    ("stairs-zero-steps", replace_lines(9, 10, _STAIRS % "0"), 9, "patches[0].stairs.steps"),
    ("stairs-fractional-steps", replace_lines(9, 10, _STAIRS % "2.5"), 9,
     "patches[0].stairs.steps"),
    ("stairs-missing-from", replace_lines(9, 10, "    stairs: {start: [1, 1], yaw: 0, width: 1, "
                                          "tread: 0.3, rise: 0.1, steps: 3}"), 9,
     "patches[0].stairs.from"),
    # start and goal
    ("feet-in-a-hole", _set(6, "  base: hole"), 12, "start.left"),
    ("foot-outside-extent", _set(12, "  left: [5.5, 0.6, 0]"), 12, "start.left"),
    ("pose-two-numbers", _set(12, "  left: [0.5, 0.6]"), 12, "start.left"),
    ("support-neither-foot", _set(14, "  support: both"), 14, "start.support"),
    ("goal-outside-extent", _set(16, "  center: [9, 2.5]"), 16, "goal.center"),
    ("goal-negative-radius", insert_after(16, "  radius: -1"), 17, "goal.radius"),
    # planner, events, expect
    ("criterion-unknown", insert_after(16, "planner:\n  criterion: speed"), 18,
     "planner.criterion"),
    ("criterion-bad-weight", insert_after(16, "planner:\n  criterion: steps+0*height"), 18,
     "planner.criterion"),
    ("seed-negative", insert_after(16, "planner:\n  seed: -3"), 18, "planner.seed"),
    ("event-unknown-patch", insert_after(16, "events:\n  - {at: 1.0, move: wall, by: [1, 0]}"),
     18, "events[0].move"),
    ("event-negative-time", insert_after(16, "events:\n  - {at: -1, remove: block}"), 18,
     "events[0].at"),
    ("event-remove-twice", insert_after(16, "events:\n  - {at: 1, remove: block}\n"
                                        "  - {at: 2, remove: block}"), 19, "events[1].remove"),
    ("event-at-and-when", insert_after(16, "events:\n  - {at: 1, when: {steps: 2}, remove: block}"),
     18, "events[0]"),
    ("event-neither-at-nor-when", insert_after(16, "events:\n  - {remove: block}"), 18,
     "events[0]"),
    ("event-when-zero-steps", insert_after(16, "events:\n  - {when: {steps: 0}, remove: block}"),
     18, "events[0].when.steps"),
    ("event-when-near-no-radius", insert_after(16, "events:\n  - {when: {near: [1, 1]}, "
                                               "remove: block}"), 18, "events[0].when.radius"),
    ("event-when-two-triggers", insert_after(16, "events:\n  - {when: {steps: 2, after: 1}, "
                                             "remove: block}"), 18, "events[0].when"),
    ("event-when-unknown-key", insert_after(16, "events:\n  - {when: {step: 2}, remove: block}"),
     18, "events[0].when.step"),
    ("event-when-remove-before-add", insert_after(
        16, "events:\n  - {when: {steps: 1}, remove: crate}\n"
        "  - {when: {steps: 2}, add: {name: crate, rect: {min: [1, 1], max: [2, 2]}, "
        "height: 0.3}}"),
     18, "events[0].remove"),
    ("expect-rate-above-one", insert_after(16, "expect:\n  plan:\n    success_rate: 1.5"), 19,
     "expect.plan.success_rate"),
    ("expect-falls-not-bool", insert_after(16, "expect:\n  simulate:\n    falls: maybe"), 19,
     "expect.simulate.falls"),
    # not YAML, unsafe YAML
    ("not-yaml", _set(2, "name: [unclosed"), 3, "(document)"),
    ("not-a-mapping", "- just\n- a list\n", 1, "(document)"),
    ("empty-file", "", 1, "(document)"),
    ("duplicate-key", insert_after(2, "name: again"), 3, "name"),
    ("python-tag", _set(2, "name: !!python/object/apply:os.system ['echo hi']"), 2, "name"),
    ("custom-tag", _set(6, "  base: !hole 0"), 6, "map.base"),
    ("alias", replace_lines(12, 13, "  left: &foot [0.5, 0.6, 0]\n  right: *foot"), 13,
     "start.right"),
    ("merge-key", insert_after(15, "  <<: {radius: 1}"), 16, "goal"),
]
