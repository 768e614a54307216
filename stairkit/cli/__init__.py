"""Command line interface: ``stairkit <command>``; one module per command."""

__all__: list[str] = []
