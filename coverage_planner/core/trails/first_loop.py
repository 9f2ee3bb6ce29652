"""The first loop (half a swath inside the edge, round every obstacle) and the fill passes, both patterns."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import pyclipper
from shapely.geometry.base import BaseGeometry

from .base import (
    ARC_TOLERANCE,
    CHAIN_GAP_FACTOR,
    MIN_LOOP_FRACTION,
    MIN_PASS_SHARE,
    SPECK_AREA,
    ClipperFrame,
    FieldStart,
    Region,
    clip_boolean,
    clip_offset,
    coords_length,
    region_list,
    ring_trail,
    tree_components,
)
from .centre import centre_passes, chain_passes

# --------------------------------------------------------------------------------------------
# The first loop and the fill passes (both patterns)
# --------------------------------------------------------------------------------------------


def level_loops(comps, frame: ClipperFrame, w: float) -> tuple[list, list, list[np.ndarray]]:
    """(paths flown, summit outers, loop coordinates) of one offset level's components.

    A component without holes whose loop is shorter than ``MIN_LOOP_FRACTION·w`` is a point-like
    summit: no loop; the centre-line stage covers it with the dry ground around it.
    """
    kept, summits, rings = [], [], []
    for outer, holes in comps:
        ring = ring_trail(outer, frame)
        if not holes and coords_length(ring) < MIN_LOOP_FRACTION * w:
            summits.append(outer)
            continue
        kept.append(outer)
        kept.extend(holes)
        rings.append(ring)
        rings.extend(ring_trail(h, frame) for h in holes)
    return kept, summits, rings


@dataclass(frozen=True)
class _FirstLoop:
    """The first closed loop of a field, ``r`` inside its edge and round every obstacle.

    Attributes
    ----------
    inner : Clipper paths of the area shrunk by ``r``: where a swath centre may go without
        spraying outside.
    rings : the loops flown (closed coordinate arrays), each component's outer ring before its holes.
    narrow_parts : what no swath reaches without spraying outside (the area minus its opening).
    summit_dry : the ground round point-like summits that get no loop (for centre passes).
    """

    inner: list
    rings: list[np.ndarray]
    narrow_parts: list[Region]
    summit_dry: list[Region]


def first_loop(st: FieldStart, w: float) -> _FirstLoop:
    """Level 0 of the offset pattern, also the headland of the zigzag pattern."""
    frame, base, r = st.frame, st.base, w / 2.0
    eps = 2.0 * ARC_TOLERANCE
    comps = tree_components(clip_offset(base, -r, frame, tree=True))
    inner = [q for outer, holes in comps for q in (outer, *holes)]
    kept, summits, rings = level_loops(comps, frame, w)
    reached = clip_offset(kept, r + eps, frame, arc_tolerance=eps)
    reached_all = clip_offset(inner, r + eps, frame, arc_tolerance=eps) if summits else reached
    narrow_parts = region_list(clip_boolean(base, reached_all, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA)
    summit_dry: list[Region] = []
    if summits:
        within = clip_boolean(base, reached_all, pyclipper.CT_INTERSECTION, tree=False)
        summit_dry = region_list(clip_boolean(within, reached, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA)
    return _FirstLoop(inner, rings, narrow_parts, summit_dry)


def simplify_tolerance(w: float) -> float:
    """How far (m) a centre line may be simplified: 2 % of a swath, at most 10 cm."""
    return min(0.1, 0.02 * w)


def fill_passes(
    dry: Sequence[Region], w: float, inside: BaseGeometry | None, budget: float
) -> list[np.ndarray]:
    """Centre passes for the dry pieces that matter, largest first.

    Passes whose ends lie within ``CHAIN_GAP_FACTOR·w`` of each other, with a link inside ``inside``
    that turns by under 60 degrees, are flown as one; then every pass serving at least
    ``MIN_PASS_SHARE·w²`` of dry ground is flown, and smaller ones down to half that while more than
    ``budget`` m² would stay dry.
    """
    if not dry:
        return []
    r = w / 2.0
    passes = centre_passes(dry, r, simplify=simplify_tolerance(w))
    passes = chain_passes(passes, gap=CHAIN_GAP_FACTOR * w, inside=inside)
    left = float(sum(p.area for p in dry))
    out = []
    for c, served in sorted(passes, key=lambda cs: -cs[1]):
        if served >= MIN_PASS_SHARE * w * w or (left > budget and served >= MIN_PASS_SHARE * w * w / 2):
            out.append(c)
            left -= served
    return out
