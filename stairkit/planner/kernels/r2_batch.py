"""The R2 field's footing boxes and hops, many at once (numpy, for its search).

:func:`footing_codes` gives the footing boxes of every bin for cells of given *signatures*
(which offsets of ``geo.hull`` have the cell's height), :func:`hop_ok_many` tests many
hops box against box, :func:`tested_hops` every bin and image of a list of hops, and
:func:`bin_masks` the bit masks the search reads; each computes what the kernels
:func:`~stairkit.planner.kernels.r2_footing.footing_box` and
:func:`~stairkit.planner.kernels.r2_footing.hop_ok` (and their Python twins) compute,
with the same arithmetic, so that :func:`~stairkit.planner.kernels.r2_field.reach_search`
needs no numba.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.r2_footing import EMPTY, box_code
from stairkit.planner.kernels.r2_steps import sat_many
from stairkit.planner.kernels.r2_tables import R2Geometry

__all__ = ["Masks", "bin_masks", "footing_codes", "hop_ok_many", "tested_hops"]


class Masks(NamedTuple):
    """Bit masks of one geometry's tables (:func:`_masks`), over the rows of ``geo.hull``.

    Attributes:
        cell: (nbins, W) uint8 packed: the offsets of each bin's cell test.
        sub: (nbins * m * m, W) uint8 packed: those each (bin, sub-cell) adds.
        core: (W,) uint8 packed: the offsets of ``geo.core``.
        every: (W,) uint8 packed: every offset (a free cell's signature).
        hold: (E, 2) uint64: the bins holding each row of ``geo.all_off`` (128 bits).
        n_hull: Rows of ``geo.hull``.
    """

    cell: np.ndarray
    sub: np.ndarray
    core: np.ndarray
    every: np.ndarray
    hold: np.ndarray
    n_hull: int


_MASKS: list[tuple[R2Geometry, Masks]] = []


def bin_masks(geo: R2Geometry) -> Masks:
    """The bit masks of ``geo`` (the last geometry's are kept)."""
    if _MASKS and _MASKS[0][0] is geo:
        return _MASKS[0][1]
    span = 1 << 20
    hull_keys = (geo.hull[:, 0] + span // 2) * span + geo.hull[:, 1] + span // 2
    order = np.argsort(hull_keys)
    sorted_keys = hull_keys[order]
    nh = geo.hull.shape[0]

    def rows_to_bits(rows: np.ndarray, starts: np.ndarray) -> np.ndarray:
        """(len(starts) - 1, W) packed: segment k holds rows[starts[k]:starts[k + 1]]."""
        keys = (rows[:, 0] + span // 2) * span + rows[:, 1] + span // 2
        col = order[np.searchsorted(sorted_keys, keys)]
        seg = np.repeat(np.arange(starts.shape[0] - 1), np.diff(starts))
        bits = np.zeros((starts.shape[0] - 1, nh), dtype=np.bool_)
        bits[seg, col] = True
        return np.packbits(bits, axis=1)

    nb = geo.img_start.shape[0] - 1
    n_off = geo.all_off.shape[0]
    hold = np.zeros((n_off, 128 * ((nb + 127) // 128)), dtype=np.bool_)
    hold[np.repeat(np.arange(n_off), np.diff(geo.hold_start)), geo.hold] = True
    if hold.shape[1] > 128:
        raise ValueError(f"{nb} yaw bins: the field's masks hold at most 128")
    hold = np.pad(hold, ((0, 0), (0, 128 - hold.shape[1])))
    masks = Masks(cell=rows_to_bits(geo.cell_off, geo.cell_start),
                   sub=rows_to_bits(geo.sub_off, geo.sub_start),
                   core=rows_to_bits(geo.core, np.array([0, geo.core.shape[0]]))[0],
                   every=np.packbits(np.ones(nh, dtype=np.bool_)),
                   hold=np.ascontiguousarray(np.packbits(hold, axis=1)).view(np.uint64),
                   n_hull=nh)
    _MASKS[:] = [(geo, masks)]
    return masks


def footing_codes(geo: R2Geometry, signatures: np.ndarray) -> np.ndarray:
    """Footing box codes of every bin for cells of the given signatures (numpy).

    A cell's signature is the packed bits of the rows of ``geo.hull`` whose cell has its
    height (R1's tolerance); :func:`~stairkit.planner.kernels.r2_footing.footing_box` of a
    bin reads only those, so equal signatures have equal codes.

    Args:
        geo: The tables.
        signatures: (U, W) uint8 packed signatures.

    Returns:
        (U, nbins) int64 codes (:func:`~stairkit.planner.kernels.r2_footing.box_code`; -2:
        no footing).
    """
    masks = bin_masks(geo)
    m = geo.m
    nb = geo.img_start.shape[0] - 1
    sig = signatures[:, None, :]
    cell_ok = ((sig & masks.cell[None]) == masks.cell[None]).all(axis=2)
    sub_ok = ((sig & masks.sub[None]) == masks.sub[None]).all(axis=2)
    sub_ok = sub_ok.reshape(-1, nb, m, m) & cell_ok[:, :, None, None]
    rows, cols = sub_ok.any(axis=3), sub_ok.any(axis=2)
    i0, i1 = rows.argmax(axis=2), m - 1 - rows[:, :, ::-1].argmax(axis=2)
    j0, j1 = cols.argmax(axis=2), m - 1 - cols[:, :, ::-1].argmax(axis=2)
    codes = (i0 | (i1 << 4) | (j0 << 8) | (j1 << 12)).astype(np.int64)
    corners = (sub_ok[:, :, 0, 0] & sub_ok[:, :, 0, m - 1] & sub_ok[:, :, m - 1, 0]
               & sub_ok[:, :, m - 1, m - 1])
    codes[corners] = box_code(0, m - 1, 0, m - 1)
    codes[~rows.any(axis=2)] = EMPTY
    return codes


def hop_ok_many(geo: R2Geometry, di: np.ndarray, dj: np.ndarray, code_a: np.ndarray,
                code_c: np.ndarray, b: np.ndarray) -> np.ndarray:
    """:func:`~stairkit.planner.kernels.r2_footing.hop_ok` of many hops at once (numpy).

    Args:
        geo: The tables.
        di: Row offsets from cell a to cell c.
        dj: Column offsets.
        code_a: Footing box codes in cell a.
        code_c: Those in cell c.
        b: The bins of the steps.

    Returns:
        Bool per hop, the kernel's arithmetic in the same order.
    """
    res = geo.res
    sub = res / geo.m
    a_i0, a_i1 = code_a & 15, (code_a >> 4) & 15
    a_j0, a_j1 = (code_a >> 8) & 15, (code_a >> 12) & 15
    c_i0, c_i1 = code_c & 15, (code_c >> 4) & 15
    c_j0, c_j1 = (code_c >> 8) & 15, (code_c >> 12) & 15
    dx0 = dj * res + c_j0 * sub - (a_j1 + 1) * sub
    dx1 = dj * res + (c_j1 + 1) * sub - a_j0 * sub
    dy0 = di * res + c_i0 * sub - (a_i1 + 1) * sub
    dy1 = di * res + (c_i1 + 1) * sub - a_i0 * sub
    obb, box = geo.obb, geo.box
    out = np.zeros(b.shape[0], dtype=np.bool_)
    for k in range(obb.shape[1]):
        used = obb[b, k, 3] != 0.0
        if not used.any():
            break
        c, s = obb[b, k, 0], obb[b, k, 1]
        hx, hy = box[2] + obb[b, k, 2], box[3] + obb[b, k, 2]
        for sign in (1.0, -1.0):
            ly = sign * box[1]
            out |= used & sat_many(dx0, dx1, dy0, dy1, c * box[0] - s * ly, s * box[0] + c * ly,
                                   c, s, hx, hy)
    return out


def tested_hops(geo: R2Geometry, codes: np.ndarray, tgt: np.ndarray, row: np.ndarray,
                 id_a: np.ndarray, id_c: np.ndarray) -> np.ndarray:
    """Targets of the hops (source of signature ``id_a``, offset row ``row``) that exist.

    Every bin b holding the offset with a box in the source, every image of b with a box
    in the target, box against box (the loops of :func:`reach_search_reference`).
    """
    count = np.diff(geo.hold_start)[row]
    pair = np.repeat(np.arange(row.shape[0]), count)
    within = np.arange(pair.shape[0]) - np.repeat(np.cumsum(count) - count, count)
    b = geo.hold[geo.hold_start[row][pair] + within]
    code_a = codes[id_a[pair], b]
    keep = code_a >= 0
    pair, b, code_a = pair[keep], b[keep], code_a[keep]
    count = np.diff(geo.img_start)[b]
    step = np.repeat(np.arange(b.shape[0]), count)
    within = np.arange(step.shape[0]) - np.repeat(np.cumsum(count) - count, count)
    pair_s = pair[step]
    code_c = codes[id_c[pair_s], geo.img[geo.img_start[b][step] + within]]
    keep = code_c >= 0
    step, pair_s, code_c = step[keep], pair_s[keep], code_c[keep]
    off = geo.all_off[row[pair_s]]
    ok = hop_ok_many(geo, off[:, 0], off[:, 1], code_a[step], code_c, b[step])
    return np.unique(tgt[pair_s[ok]])
