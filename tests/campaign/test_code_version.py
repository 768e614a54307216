"""Each campaign run records the code that made it; the report says when a folder mixes them."""

from __future__ import annotations

import re
from pathlib import Path

import stairkit
from stairkit.campaign.adapter import code_version
from stairkit.campaign.report import _code_note

ROOT = Path(__file__).resolve().parents[2]


def test_the_code_version_names_the_package_and_its_commit() -> None:
    code = code_version()
    assert code["version"] == stairkit.__version__
    if (ROOT / ".git").exists():  # a checkout (CI's clean clone); an archive has no commit
        assert re.fullmatch(r"[0-9a-f]{40}", code["commit"])
        assert isinstance(code["dirty"], bool)
    else:
        assert code["commit"] is None


def test_the_report_tells_mixed_and_unknown_code_versions() -> None:
    one = {"code": {"version": "0.1.0", "commit": "a" * 40, "dirty": False}}
    other = {"code": {"version": "0.1.0", "commit": "b" * 40, "dirty": False}}
    assert _code_note([one, one]) == ""
    mixed = _code_note([one, other, one])
    assert "2 code versions (aaaaaaaa, bbbbbbbb)" in mixed
    assert "not known" in _code_note([{}, {}])
    assert "2 code versions (aaaaaaaa, unknown)" in _code_note([one, {}])
