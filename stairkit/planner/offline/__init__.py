"""Off-line footstep planners beside the RRT* of §3.2: presets and the optimal reference."""

__all__: list[str] = []
