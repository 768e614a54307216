"""Compiled kernels shared by the footstep planners."""

__all__: list[str] = []
