"""Verification of written videos before success is reported.

The encoder's exit status says only that ``ffmpeg`` ended well; a full disk or a killed
encoder can still leave a truncated MP4. :func:`verify_video` reads the file back with
``ffprobe`` and compares its frame count with the number of frames sent.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from stairkit.errors import ExportError

__all__ = ["verify_video"]


def verify_video(path: Path | str, frames: int, timeout_s: float = 120.0) -> int:
    """Check that ``path`` is a readable video holding exactly ``frames`` frames.

    Args:
        path: The video (its staging path, before the commit).
        frames: The number of frames the encoder was given.
        timeout_s: Longest time ``ffprobe`` may take [s].

    Returns:
        The frame count read back.

    Raises:
        ExportError: If the file is empty, does not decode, or holds another number of
            frames (for example a truncated file on a full disk).
    """
    path = Path(path)
    if not path.is_file() or path.stat().st_size == 0:
        raise ExportError(f"{path.name}: the video was not written (disk full?)")
    ffprobe = shutil.which("ffprobe")
    if ffprobe is None:
        raise ExportError("video: the ffprobe executable is not installed (apt-get install "
                          "ffmpeg): the written video cannot be verified")
    command = [ffprobe, "-v", "error", "-select_streams", "v:0", "-count_packets",
               "-show_entries", "stream=nb_read_packets", "-of", "csv=p=0", str(path)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s,
                              check=False)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise ExportError(f"{path.name}: cannot verify the video ({exc})") from exc
    text = done.stdout.strip().splitlines()[:1]
    if done.returncode != 0 or not text or not text[0].strip().isdigit():
        reason = (done.stderr.strip().splitlines() or ["no video stream"])[-1]
        raise ExportError(f"{path.name}: the written video does not read back ({reason})")
    counted = int(text[0].strip())
    if counted != frames:
        raise ExportError(f"{path.name}: the written video holds {counted} frames, "
                          f"{frames} were encoded (truncated file?)")
    return counted
