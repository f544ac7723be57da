"""An orthographic drawing of a knowledge base in one view: :func:`render`.

What is drawn, in order (each in its group, see :mod:`kr.io.plot.primitives`):

1. the contact patch of every against (:mod:`kr.io.plot.contacts`): filled in a light
   tint of the against's colour where two flat faces overlap (first, so that the edges
   show over it), a thick segment for a line contact, a dot for a point contact, a ring
   for a sphere on a hole's rim;
2. every body (:mod:`kr.io.plot.bodies`), stationary bodies darker and hatched;
3. each relation as a segment between the points it joins (a feature's origin, or a
   body's for a relation between bodies), coloured by kind: the kinds of
   :data:`RELATION_COLOURS`, and any other kind of relation frame (named by its
   frame's kind, before the first ``:`` of its name) in a colour of
   :data:`OTHER_COLOURS`, so that a new relation kind is drawn without a change here;
4. each ``--dof`` body's freedoms (:mod:`kr.io.plot.freedoms`): a slide an arrow from
   the body's centre, a turn its axis as a dashed line through its point (a screw's
   too, role ``axis screw``); seen end on, a slide is a ring with a dot, an axis a ring
   with a cross;
5. the labels (:mod:`kr.io.plot.labels`), each with a leader to its anchor: a body's
   name and DOF code, and for a body that cannot move alone (FIX) the first set of the
   cooperative order (``kr groups``) that can move, with that set's code as ``kr dof``
   gives it; the name of each feature a relation names;
6. the legend: the file and view, the relation kinds, each ``--dof`` body's code and
   freedoms.

Deterministic: the same knowledge base and arguments give the same primitives.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from kr.errors import ExportError
from kr.io.plot.bodies import BodyOutline, body_outlines
from kr.io.plot.contacts import AREA, LINE, POINT, RING, Patch, contact_patch
from kr.io.plot.freedoms import SCREW, SLIDE, TURN, Freedom, freedoms_of
from kr.io.plot.labels import LabelRequest, place_labels
from kr.io.plot.layout import Legend, convex_hull, fit, hatch, text_scale
from kr.io.plot.primitives import Dot, Drawing, Line, Point, Polyline, Primitive, Text, check_size, view_rotation

if TYPE_CHECKING:
    from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["render", "RELATION_COLOURS", "OTHER_COLOURS", "DOF_COLOURS", "relation_kind", "moving_group",
           "label_text", "MAX_GROUP_SETS", "MAX_GROUP_SIZE"]

#: The relation kinds in legend order, each with its colour.
RELATION_COLOURS: dict[str, str] = {
    "against": "#d62728", "fit": "#2ca02c", "thread": "#9467bd", "attached": "#ff7f0e",
}
#: The colours of other relation kinds, given in the order of their names.
OTHER_COLOURS = ("#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f")
#: The colours of the ``--dof`` bodies' freedoms, in the order asked.
DOF_COLOURS = ("#0b8a8a", "#c71585", "#6b8e23", "#b8860b", "#4b0082")

#: How many sets of the cooperative order, of how many bodies at most, a label looks
#: through for the group a FIX body moves with (the drivers try 64 sets of 7 before they
#: refuse a motion; a picture of a crowded assembly may not take that long a body).
MAX_GROUP_SETS, MAX_GROUP_SIZE = 16, 7

_BODY = "#1f5fa8"
_STATIONARY = "#303030"
_HATCH = "#a0a0a0"
_INK = "#000000"
_FEATURE_INK = "#505050"
_LEADER = "#909090"
_MARKER = 4.0  # half-size of a relation end's diamond, pixels
_END_ON = 4.0  # an arrow or axis shorter than this in the image is seen end on, pixels
_REACH = 1.5  # an arrow's length, and an axis's half-length, in the body's radii
_MIN_ARROW = 48.0  # the shortest an arrow (or half an axis) is drawn, pixels
_TINT = 0.3  # how much of the against's colour a flat patch's fill keeps


def relation_kind(kb: KnowledgeBase, rel: str) -> str:
    """The kind a relation is drawn as: one of :data:`RELATION_COLOURS`, else its frame's kind (its name's prefix)."""
    known = next((kind for kind in RELATION_COLOURS if kb.net.isa(rel, kind)), None)
    return known if known is not None else rel.split(":", 1)[0]


def _point_of(kb: KnowledgeBase, ref: str) -> np.ndarray:
    """Where a relation's end is: a body's origin, or a feature's."""
    if ref in kb.model.objects:
        return np.asarray(kb.pose(ref)[:3, 3], dtype=np.float64)
    return np.asarray(kb.placed(ref).origin, dtype=np.float64)


def _ends(kb: KnowledgeBase, rel: str) -> tuple[str, str]:
    return str(kb.net.get1(rel, "first")), str(kb.net.get1(rel, "second"))


def moving_group(kb: KnowledgeBase, body: str, codes: dict[frozenset[str], str] | None = None
                 ) -> tuple[tuple[str, ...], str] | None:
    """For a body that cannot move alone (FIX), the first set of its cooperative order that can, and its code.

    Looks through the first :data:`MAX_GROUP_SETS` sets of at most :data:`MAX_GROUP_SIZE`
    bodies, in the neighbourhood the drivers search; ``codes`` keeps each set's code
    between the bodies of one drawing (their orders share sets).
    """
    codes = {} if codes is None else codes
    if kb.dof(body, trace=False).result.code != "FIX":
        return None
    own = set(kb.moving_with(body))
    for bodies in kb.cooperative_order(body, max_size=MAX_GROUP_SIZE, limit=MAX_GROUP_SETS,
                                       radius=MAX_GROUP_SIZE - 1):
        if set(bodies) <= own:
            continue
        key = frozenset(bodies)
        if key not in codes:
            codes[key] = kb.dof(bodies, trace=False).result.code
        if codes[key] not in ("FIX", "STATIONARY", "UNRESOLVED"):
            return tuple(bodies), codes[key]
    return None


def label_text(kb: KnowledgeBase, body: str, codes: dict[frozenset[str], str] | None = None) -> str:
    """A body's label: ``B2 FIX``, or ``B2 FIX (with B1: TL)`` when a group it moves with can move."""
    text = f"{body} {kb.dof(body, trace=False).result.code}"
    group = moving_group(kb, body, codes)
    if group is not None:
        others = [b for b in group[0] if b != body]
        text += f" (with {', '.join(others)}: {group[1]})"
    return text


def _circle_points(centre: Point, radius: float) -> tuple[Point, ...]:
    t = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
    return tuple((float(centre[0] + radius * np.cos(a)), float(centre[1] + radius * np.sin(a))) for a in t)


def _tint(colour: str, share: float = _TINT) -> str:
    """``colour`` mixed with white, ``share`` of it kept."""
    rgb = [int(colour[i:i + 2], 16) for i in (1, 3, 5)]
    return "#" + "".join(f"{round(255 - share * (255 - c)):02x}" for c in rgb)


def _patch_primitives(p: Patch, image: np.ndarray, colour: str) -> list[Primitive]:
    pts = tuple((float(x), float(y)) for x, y in image)
    if p.shape == AREA:
        return [Polyline(pts, colour, 1.5, True, "contacts", "patch area", _tint(colour))]
    if p.shape == LINE:
        return [Line(pts[0], pts[1], colour, 4.0, "contacts", "patch line")]
    if p.shape == POINT:
        return [Dot(pts[0], 4.0, colour, "contacts", "patch point")]
    if p.shape == RING:
        return [Polyline(pts, colour, 3.0, True, "contacts", "patch ring")]
    raise ExportError(f"contact {p.relation}: expected a patch shape among area, line, point, ring, got {p.shape!r}")


def _patches(kb: KnowledgeBase, kinds: dict[str, str]) -> list[Patch]:
    found = []
    for rel, kind in kinds.items():
        if kind != "against":
            continue
        first, second = _ends(kb, rel)
        try:
            patch = contact_patch(rel, kb.placed(first), kb.placed(second))
        except ValueError:  # a pair the loader refuses; nothing to draw
            continue
        if patch is not None:
            found.append(patch)
    return found


def _centre_and_reach(kb: KnowledgeBase, name: str, outlines: dict[str, BodyOutline]) -> tuple[np.ndarray, float]:
    """Where a ``--dof`` body's arrows start (its centre, a set's mean centre) and how long they are."""
    members = [m for m in kb.primitives_of([name]) if m in outlines]
    points = np.vstack([outlines[m].points() for m in members])
    centre = np.mean([outlines[m].centre for m in members], axis=0)
    radius = float(np.max(np.linalg.norm(points - centre, axis=1)))
    return centre, _REACH * max(radius, 1.0)


def _freedom_world(f: Freedom, centre: np.ndarray, reach: float) -> np.ndarray:
    """A freedom's two world points: an arrow's start and tip, an axis's two ends."""
    if f.kind == SLIDE or f.point is None:
        return np.array([centre, centre + reach * f.direction])
    return np.array([f.point - reach * f.direction, f.point + reach * f.direction])


def _freedom_primitives(f: Freedom, ends: np.ndarray, point: Point, colour: str, group: str) -> list[Primitive]:
    (x0, y0), (x1, y1) = ((float(x), float(y)) for x, y in ends)
    length = float(np.hypot(x1 - x0, y1 - y0))
    role = "arrow" if f.kind == SLIDE else "axis"
    if length < _END_ON:  # along the line of sight: a ring about the point, a dot in a slide's, a cross in an axis's
        centre = (x0, y0) if f.kind == SLIDE else point
        ring = Polyline(_circle_points(centre, 6.0), colour, 1.5, True, group, role)
        if f.kind == SLIDE:
            return [ring, Dot(centre, 2.0, colour, group, role)]
        (cx, cy), r = centre, 4.0
        return [ring, Line((cx - r, cy - r), (cx + r, cy + r), colour, 1.5, group, role),
                Line((cx - r, cy + r), (cx + r, cy - r), colour, 1.5, group, role)]
    if f.kind == SLIDE:
        ux, uy = (x1 - x0) / length, (y1 - y0) / length
        head = min(10.0, length / 3)
        base = (x1 - head * ux, y1 - head * uy)
        wing = (-uy * head / 2.5, ux * head / 2.5)
        triangle = ((x1, y1), (base[0] + wing[0], base[1] + wing[1]), (base[0] - wing[0], base[1] - wing[1]))
        return [Line((x0, y0), base, colour, 2.0, group, "arrow"),
                Polyline(triangle, colour, 1.0, True, group, "arrow-head", colour)]
    return [Line((x0, y0), (x1, y1), colour, 1.5, group, "axis" if f.kind != SCREW else "axis screw", True),
            Dot(point, 2.5, colour, group, "axis-point")]


def _freedom_words(code: str, freedoms: list[Freedom]) -> str:
    counts = {kind: sum(1 for f in freedoms if f.kind == kind) for kind in (SLIDE, TURN, SCREW)}
    words = [f"{n} {kind}{'s' if n > 1 else ''}" for kind, n in counts.items() if n]
    return f"{code}: {', '.join(words) if words else 'no motion'}"


def render(kb: KnowledgeBase, view: str = "iso", size: Sequence[int] = (800, 600), labels: bool = True,
           dof: Sequence[str] = (), feature_labels: bool = True) -> Drawing:
    """An orthographic drawing of ``kb``'s bodies and relations, fitted to ``size`` with a margin.

    Parameters
    ----------
    kb : KnowledgeBase
        The assembly to draw, in its current poses.
    view : str
        One of :data:`~kr.io.plot.primitives.VIEWS`: ``top`` looks down z (x right, y
        up), ``front`` looks along +y (x right, z up), ``side`` along -x (y right, z up),
        ``iso`` from (1, -1, 1).
    size : (int, int)
        The image's width and height in pixels.
    labels : bool
        Whether to label each body with its name and DOF code (and, with
        ``feature_labels``, each feature a relation names).
    dof : names
        Bodies whose freedoms to draw (as ``kr dof BODY`` finds them), each in its colour.
    feature_labels : bool
        Whether to label the features relations name (only with ``labels``).

    Raises
    ------
    ExportError
        An unknown view.
    BoundError
        A size that is not two whole numbers from MIN_SIZE to MAX_SIZE.
    UnknownBodyError
        A ``dof`` name that is not an object of the assembly.
    """
    rot = view_rotation(view)
    width, height = check_size(tuple(size))
    scale_text = text_scale((width, height))
    margin = max(0.05 * min(width, height), min(8.0, min(width, height) / 8))

    bodies = body_outlines(kb, rot)
    outlines = {b.name: b for b in bodies}
    kinds = {rel: relation_kind(kb, rel) for rel in kb.relations()}
    others = sorted(set(kinds.values()) - set(RELATION_COLOURS))
    colours = {**RELATION_COLOURS, **{k: OTHER_COLOURS[i % len(OTHER_COLOURS)] for i, k in enumerate(others)}}
    relations = [(rel, kind, np.array([_point_of(kb, ref) for ref in _ends(kb, rel)])) for rel, kind in kinds.items()]
    patches = _patches(kb, kinds)

    asked = list(dict.fromkeys(dof))
    answers = {name: kb.dof(name, trace=False) for name in asked}
    freedoms: dict[str, list[Freedom]] = {}
    reaches: dict[str, tuple[np.ndarray, float]] = {}
    for name, answer in answers.items():
        reaches[name] = centre, reach = _centre_and_reach(kb, name, outlines)
        freedoms[name] = freedoms_of(answer.twists, centre, answer.tol)
    freedom_ends = {name: [_freedom_world(f, *reaches[name]) for f in freedoms[name]] for name in asked}

    legend = Legend(width, margin, scale_text, _INK)
    legend.title(f"{kb.model.name} ({view})")
    for kind in [*RELATION_COLOURS, *others]:
        legend.entry(kind, colours[kind])
    for i, name in enumerate(asked):
        legend.entry(f"{name} {_freedom_words(answers[name].result.code, freedoms[name])}",
                     DOF_COLOURS[i % len(DOF_COLOURS)], role="dof")
    legend_items, legend_bottom = legend.items, legend.bottom
    if legend_bottom > height / 4:  # too small an image for a legend
        legend_items, legend_bottom = [], 0.0

    world = ([b.points() for b in bodies] + [ends for _, _, ends in relations]
             + [e for ends in freedom_ends.values() for e in ends])
    uv = np.vstack(world) @ rot[:2].T if world else np.zeros((0, 2))
    scale, offset = fit(uv, (width, height), legend_bottom, margin)
    world2image = np.hstack([np.array([scale * rot[0], -scale * rot[1]]), offset[:, None]])
    drawing = Drawing(width, height, view, world2image, patches=patches, freedoms=freedoms)
    out = drawing.primitives

    def flat(points: np.ndarray) -> tuple[Point, ...]:
        return tuple((float(x), float(y)) for x, y in drawing.project(points))

    for p in patches:
        out.extend(_patch_primitives(p, drawing.project(p.points), colours["against"]))

    for body in bodies:
        group, colour = f"body {body.name}", _STATIONARY if body.stationary else _BODY
        line_width = 2.0 if body.stationary else 1.0
        if body.stationary:
            out.extend(hatch(convex_hull(drawing.project(body.points())), _HATCH, group))
        for seg in body.segments:
            if len(seg) == 2:
                start, end = flat(seg)
                out.append(Line(start, end, colour, line_width, group))
            else:
                out.append(Polyline(flat(seg), colour, line_width, False, group))
        for loop in body.loops:
            out.append(Polyline(flat(loop), colour, line_width, True, group))

    for _, kind, ends in relations:
        colour = colours[kind]
        (x0, y0), (x1, y1) = flat(ends)
        out.append(Line((x0, y0), (x1, y1), colour, 2.0, "relations"))
        for x, y in ((x0, y0), (x1, y1)):
            diamond = ((x + _MARKER, y), (x, y + _MARKER), (x - _MARKER, y), (x, y - _MARKER))
            out.append(Polyline(diamond, colour, 1.0, True, "relations", "end"))

    for i, name in enumerate(asked):
        colour = DOF_COLOURS[i % len(DOF_COLOURS)]
        centre, reach = reaches[name]
        reach = max(reach, _MIN_ARROW / scale)  # a small body's arrows are still seen
        for f in freedoms[name]:
            ends = _freedom_world(f, centre, reach)
            point = flat(ends[:1])[0] if f.point is None else flat(f.point[None, :])[0]
            out.extend(_freedom_primitives(f, drawing.project(ends), point, colour, f"dof {name}"))

    if labels:
        _label(kb, drawing, bodies, relations, feature_labels, scale_text, legend_bottom)
    out.extend(legend_items)
    return drawing


def _label(kb: KnowledgeBase, drawing: Drawing, bodies: list[BodyOutline],
           relations: list[tuple[str, str, np.ndarray]], features: bool, scale: int, legend_bottom: float) -> None:
    """Place the labels of the bodies (then of the relations' features) and draw each with its leader."""
    wanted: list[tuple[str, str, str, np.ndarray]] = []  # text, group, colour, world anchor
    codes: dict[frozenset[str], str] = {}
    for body in bodies:
        wanted.append((label_text(kb, body.name, codes), f"body {body.name}", _STATIONARY if body.stationary else _INK,
                       body.centre))
    if features:
        refs = dict.fromkeys(ref for rel, _, _ in relations for ref in _ends(kb, rel) if ref not in kb.model.objects)
        wanted += [(ref, "features", _FEATURE_INK, kb.placed(ref).origin) for ref in refs]
    anchors = [drawing.project(anchor) for _, _, _, anchor in wanted]
    requests = [LabelRequest(text, (float(x), float(y)), Text((0, 0), text, colour, scale).size)
                for (text, _, colour, _), (x, y) in zip(wanted, anchors, strict=True)]
    obstacles = [(0.0, 0.0, float(drawing.width), legend_bottom)] if legend_bottom > 0 else []
    placed = place_labels(requests, drawing.width, drawing.height, 3.0 * scale + 2.0, obstacles)
    drawing.labels = placed
    for label, (text, group, colour, _) in zip(placed, wanted, strict=True):
        start, end = label.leader
        drawing.primitives.append(Line(start, end, _LEADER, 1.0, group, "leader"))
        drawing.primitives.append(Dot(end, 1.5, _LEADER, group, "anchor"))
        drawing.primitives.append(Text((label.box[0], label.box[1]), text, colour, scale, group, "label"))
