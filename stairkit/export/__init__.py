"""Writers of every output file (npz, PLY, PNG, JSON, video); nothing here is imported upstream."""

from stairkit.export.atomic import AtomicOutput, atomic_write_bytes, atomic_write_text

__all__ = ["AtomicOutput", "atomic_write_bytes", "atomic_write_text"]
