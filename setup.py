"""Build hook: copy the bundled worlds/ and robots/ into the wheel as stairkit/data/.

The repository keeps them at its root (docs/architecture.md); an installed stairkit finds
the copies through importlib.resources (stairkit/resources.py). Everything else about the
package is in pyproject.toml.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
BUNDLED = ("worlds", "robots")


class BuildWithData(build_py):
    """``build_py`` that also copies the bundled folders under ``stairkit/data``."""

    def run(self) -> None:
        """Build the modules, then copy the data folders next to them."""
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install reads the repository's folders directly
        for name in BUNDLED:
            source = ROOT / name
            if not source.is_dir():
                raise SystemExit(f"setup.py: {source} is missing: cannot bundle {name}/")
            target = Path(self.build_lib) / "stairkit" / "data" / name
            shutil.copytree(source, target, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))


setup(cmdclass={"build_py": BuildWithData})
