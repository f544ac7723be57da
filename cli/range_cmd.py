"""``kr range``: how far each freedom of a body, or of bodies moving together, goes, and what stops it.

- :func:`range_cmd` -- the command (``kr range FILE BODY [BODY...] [--json]``).
- :func:`range_lines` -- its text: the set's code, then one line per freedom and way.
- :func:`range_json` -- its ``--json`` document (docs/cli.md).
- :func:`stop_text`, :func:`stops_text` -- a stop, or the stops met at one place, in words.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import click

from cli.common import FILE_ARGUMENT, JSON_OPTION, echo_json, open_kb
from kr.geometry.formatting import number_text, vector_text
from kr.kb.dof_sources import and_text, relation_text
from kr.kb.domain import relation_kind
from kr.kb.knowledge_base import KnowledgeBase
from kr.motion.freedoms import SCREW, TRANSLATE, FreeMotion
from kr.motion.ranges import (
    CLEAR,
    COLLISION,
    FACE_EDGE,
    FIT_END,
    JOINT_LIMIT,
    SAMPLED,
    WHOLE_TURN,
    Freedom,
    RangeAnswer,
    Stop,
    Way,
    joint_stop_text,
    owner_body,
    ranges,
)

__all__ = ["range_cmd", "range_lines", "range_json", "stop_text", "stops_text"]

#: A fit's ends in words.
_ENDS = {"mouth": "the shaft out of the hole", "bottom": "the shaft's tip at the hole's bottom",
         "far-mouth": "the shaft's far end out of the hole's far mouth"}

#: An unbounded way's bound in words.
_BOUNDS = {CLEAR: "clear of every body and every relation's range", WHOLE_TURN: "a whole turn is clear",
           SAMPLED: "searched only as far as the drivers test a motion"}

_AXIS_NAMES = ("x", "y", "z")


@click.command("range")
@FILE_ARGUMENT
@click.argument("bodies", nargs=-1, required=True)
@JSON_OPTION
def range_cmd(file: str, bodies: tuple[str, ...], as_json: bool) -> None:
    """How far each freedom of BODY, or of several BODIES moving together, goes, and what stops it.

    Each freedom the exact reference leaves (a slide, a turn, a screw) is followed both
    ways until a body is met, a fit's depth range or an against's faces end, or nothing
    does. Attached bodies and the parts of assemblies come along; every other body stays.
    """
    kb = open_kb(file)
    answer = ranges(kb, bodies)
    if as_json:
        echo_json(range_json(file, answer))
        return
    for line in range_lines(kb, answer):
        click.echo(line)


def range_json(file: str, answer: RangeAnswer) -> dict[str, Any]:
    """The ``kr range --json`` document: ``file``, then the answer (:meth:`RangeAnswer.to_json`)."""
    return {"file": file, **answer.to_json()}


def range_lines(kb: KnowledgeBase, answer: RangeAnswer) -> list[str]:
    """The text of ``kr range``: the set and its code, then ``  WAY: DISTANCE to STOP`` for each freedom and way."""
    count = len(answer.freedoms)
    said = "no freedom" if not count else f"{count} freedom" + ("s" if count > 1 else "")
    lines = [f"{' + '.join(answer.bodies)}: {answer.constraint}, {said}"]
    for freedom in answer.freedoms:
        for sign, way in ((1.0, freedom.plus), (-1.0, freedom.minus)):
            lines.append(f"  {_way_name(kb, freedom.motion, sign)}: {_way_text(kb, freedom, way)}")
    return lines


def _direction_text(v: tuple[float, float, float], sign: float, kb: KnowledgeBase) -> str:
    """``+x`` ... ``-z`` for a world axis, else the signed vector."""
    for i, name in enumerate(_AXIS_NAMES):
        if abs(abs(v[i]) - 1.0) <= kb.model.tolerance.angular:
            return ("+" if v[i] * sign > 0.0 else "-") + name
    return vector_text([sign * x for x in v], kb.model.tolerance.angular)


def _way_name(kb: KnowledgeBase, m: FreeMotion, sign: float) -> str:
    tol = kb.model.tolerance
    direction = _direction_text(m.direction, sign, kb)
    if m.kind == TRANSLATE:
        return f"along {direction}"
    where = f"about {direction} through {vector_text(m.point or (0.0, 0.0, 0.0), tol.linear)}"
    if m.kind == SCREW:
        return f"screw {where}, pitch {number_text(m.pitch or 0.0, tol.linear)}"
    return where


def _way_text(kb: KnowledgeBase, freedom: Freedom, way: Way) -> str:
    tol = kb.model.tolerance
    stops = stops_text(kb, way.stops)
    if not math.isfinite(way.distance):
        return f"unbounded ({stops})"
    if freedom.kind == TRANSLATE:
        amount = number_text(way.distance, tol.linear)
    else:
        amount = f"{number_text(way.distance, math.degrees(tol.angular))} deg"
        if freedom.kind == SCREW:
            amount += f" (advancing {number_text(way.advance, tol.linear)})"
    if way.stop.bound == SAMPLED:
        return f"at least {amount} ({stops})"
    return f"{amount} to {stops}"


def _collision_text(stop: Stop, kb: KnowledgeBase) -> str:
    """``collision with B3``, ``collision with FRAME (its solid JAMB) and B2``."""
    parts = []
    for body in stop.bodies:
        own = [s for s in stop.solids if s != body and owner_body(kb.model, s) == body]
        parts.append(f"{body} (its solid{'s' if len(own) > 1 else ''} {and_text(own)})" if own else body)
    return "collision with " + and_text(parts)


def stop_text(kb: KnowledgeBase, stop: Stop) -> str:
    """One stop in words: ``collision with FRAME (its solid JAMB)``, ``the end of the fit S/H (...)``, ..."""
    return stops_text(kb, (stop,))


def stops_text(kb: KnowledgeBase, stops: Sequence[Stop]) -> str:
    """Stops met at one place in words, those of a kind together: ``the end of the fits A/B and C/D (...)``."""
    net = kb.net
    parts: list[str] = []
    fits: dict[tuple[str, str | None], list[str]] = {}
    edges: list[str] = []
    for stop in stops:
        if stop.kind == COLLISION:
            parts.append(_collision_text(stop, kb))
        elif stop.kind == FIT_END and stop.relation is not None:
            kind = relation_kind(net, stop.relation)
            fits.setdefault((kind, stop.end), []).append(
                f"{net.get1(stop.relation, 'first')}/{net.get1(stop.relation, 'second')}")
        elif stop.kind == FACE_EDGE and stop.relation is not None:
            edges.append(relation_text(net, stop.relation))
        elif stop.kind == JOINT_LIMIT and stop.relation is not None:
            parts.append(joint_stop_text(kb, stop))
        else:
            parts.append(_BOUNDS.get(stop.bound or "", stop.bound or stop.kind))
    for (kind, end), pairs in fits.items():
        kinds = kind + ("s" if len(pairs) > 1 else "")
        parts.append(f"the end of the {kinds} {and_text(pairs)} ({_ENDS.get(end or '', end)})")
    if edges:
        several = len(edges) > 1
        parts.append(f"the edge{'s' if several else ''} of the face{'s' if several else ''} in contact "
                     f"({and_text(edges)})")
    return " and ".join(parts)
