"""``python -m stairkit`` entry point."""

from stairkit.cli.main import main

if __name__ == "__main__":
    raise SystemExit(main())
