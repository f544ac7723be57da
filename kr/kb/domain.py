"""The assembly domain as frames: the generic frames and the demons that do the work.

This is the paper's frame network (Fig. 19b) on :mod:`frames`:

- objects (``block``, ``cylinder``, ``assembly``, all ``physical-object``), their
  features (``face``, ``hole``, ``shaft``), relations (``against``, ``fit`` with its
  kinds ``circular-fit``, ``restricted-fit``, ``key-fit``, ``thread``, ``attached``) and
  constraints (one generic frame per code, all ``constraint``) are frames;
- putting ``holds: true`` on a relation fires ``map-relation``, which makes one
  constraint frame on each of the two bodies (paper Fig. 3: against -> TPR along the
  body's own face normal, circular fit -> TLR, restricted -> RL, key -> TL, thread ->
  HEL; a curved contact, a cylinder's side or a sphere against a plane, ... -> TPRL,
  TPRP or RP, :data:`kr.geometry.curved.PAIRS`); removing that value fires
  ``unmap-relation``, which deletes them
  (``KnowledgeBase.remove_relation`` removes it before deleting the frame).
  ``attached`` maps to no constraint: it links the two bodies' ``attached_to``; a
  ``joint`` (one generic frame per kind, ``revolute-joint``, ...) maps to its kind's
  code on each body relative to the other (:data:`kr.kb.joints.JOINT_CODES`: revolute
  RL, prismatic TL, cylindrical TLR, planar TPR, spherical RP, screw HEL, fixed FIX),
  its vectors in each body's own coordinates;
- ``stationary: true`` on an object fires ``map-stationary`` (a STATIONARY constraint);
  on an assembly it holds every part still; what these two demons make is made by
  :func:`map_relation` and :func:`map_stationary`, which the bulk build of a loaded file
  calls itself (no demon fires in a bulk load);
- a body's ``dof`` slot is an if-needed demon (``compute-dof``) that simplifies the
  constraints of the body's attached group with the knowledge base's rule set, in world
  coordinates, and caches the answer as the body's own value; any change to a member's
  ``constraints``, ``pose`` or ``attached_to`` removes the cached answers of the group
  and of the assemblies its members belong to (``group-changed``), so the next ``get``
  recomputes them; a pose change also removes those of the bodies in a curved contact
  with the one moved, whose constraint depends on both poses; no other cached answer is
  touched.

Constraint frames keep their vectors in the body's own coordinates, as the paper does:
they do not change when the body moves, and are turned into world coordinates when
simplified. A curved contact's constraint depends on both bodies' poses (a roller's
line lies on the table, along the roller's axis), so its frame holds only its code, and
the world constraint is read from the relation's features as they are placed
(:func:`kr.dof.contacts.against_constraint`). The settings the demons need (rule set,
tolerance) are slots of the frame :data:`SETTINGS`, so the whole state is in the network.

The kinds only a sphere, a curved contact or a joint needs (``sphere``, ``TPRP``,
``TPRL``, ``RP``, ``joint`` and its kind's frame) are defined when a knowledge base
first holds one (:func:`define_kinds`), so that a knowledge base without them has the
frames it had before they came.
"""

from __future__ import annotations

import functools
from collections import deque
from collections.abc import Callable, Iterable, Sequence

import numpy as np

from frames import ALL, DemonCall, DemonRegistry, FrameWriter, Network
from kr.dof.constraints import AXIS_CODES, CURVED_CODES, NAMED_DOF, POINT_CODES, VECTOR_CODES, Constraint
from kr.dof.contacts import against_constraint
from kr.dof.simplify import Simplification, simplify
from kr.geometry.curved import pair_code
from kr.geometry.features import Feature, PlacedFeature, block_features, cylinder_features, feature_frame
from kr.geometry.gears import COUPLINGS, Mesh, MeshError, factor_of, mesh_of
from kr.geometry.tolerance import Tolerance
from kr.kb.joints import JOINT_CODES, JOINT_FRAMES, joint_constraint_slots

__all__ = [
    "SETTINGS",
    "RELATION_FRAMES",
    "CONSTRAINT_OF_FIT",
    "define_domain",
    "define_kinds",
    "against_code_of",
    "map_relation",
    "map_stationary",
    "builtin_kind",
    "domain_registry",
    "constraint_name",
    "relation_name",
    "tolerance_of",
    "rules_of",
    "group_members",
    "relation_kind",
    "is_joint",
    "coupling_kind",
    "mesh_constraint",
    "relation_mesh",
    "ancestors",
    "is_stationary",
    "dof_value",
    "world_constraints",
    "constraint_in_world",
    "world_line",
    "simplify_members",
    "simplify_constraints",
]

#: The instance frame holding the knowledge base's settings (rule set, tolerance, file).
SETTINGS = "knowledge-base"

#: The generic frame of each relation kind (fit by its kind).
RELATION_FRAMES = {
    "against": "against",
    "circular": "circular-fit",
    "restricted": "restricted-fit",
    "key": "key-fit",
    "thread": "thread",
    "attached": "attached",
}

#: The constraint code each fit kind maps to (paper Fig. 3).
CONSTRAINT_OF_FIT = {"circular": "TLR", "restricted": "RL", "key": "TL"}


def constraint_code(kind: str, fit_kind: str | None = None) -> str:
    """The constraint code a relation of ``kind`` puts on each of its bodies: an against of
    flat faces TPR, a thread HEL, a fit its fit kind's (circular when none is said). A curved
    contact's code depends on its features (:func:`against_code_of`)."""
    if kind == "against":
        return "TPR"
    if kind == "thread":
        return "HEL"
    return CONSTRAINT_OF_FIT[fit_kind or "circular"]

_FRAME = {"type": "frame"}


def relation_name(kind: str, first: str, second: str) -> str:
    """The frame name of a relation: ``against:B1.right:B2.left``."""
    return f"{kind}:{first}:{second}"


def constraint_name(body: str, cause: str) -> str:
    """The frame name of the constraint on ``body`` caused by ``cause`` (a relation or ``stationary``)."""
    return f"c:{body}:{cause}"


def builtin_kind(shape: str, feature: str) -> str:
    """The generic frame of a shape's built-in feature: ``block-top``, ``cylinder-shaft``."""
    return f"{shape}-{feature}"


def define_domain(net: Network) -> None:
    """Define the domain's generic frames in ``net`` (whose registry is :func:`domain_registry`)."""
    net.generic("thing")
    net.generic("physical-object", ("thing",), {
        "pose": {"if_added": "group-changed", "if_removed": "group-changed"},
        "stationary": {"default": False, "if_added": "map-stationary", "if_removed": "unmap-stationary"},
        "part_of": _FRAME,
        "features": _FRAME,
        "constraints": {"type": "frame", "if_added": "group-changed", "if_removed": "group-changed"},
        "attached_to": {"type": "frame", "if_added": "group-changed", "if_removed": "group-changed"},
        "dof": {"if_needed": "compute-dof", "cache": True},
    })
    net.put_facet("physical-object", "pose", "if_added", "pose-moved")
    net.put_facet("physical-object", "pose", "if_removed", "pose-moved")
    net.generic("primitive", ("physical-object",))
    net.generic("block", ("primitive",), {"size": {}})
    net.generic("cylinder", ("primitive",), {"radius": {}, "length": {}})
    net.generic("assembly", ("physical-object",), {"parts": _FRAME, "rigid": {"default": False}})
    net.generic("feature", ("thing",), {
        "of": _FRAME, "at": {}, "axis": {}, "xdir": {},
        "world_at": {"if_needed": "world-at"}, "world_axis": {"if_needed": "world-axis"},
        "builtin": {"default": False},
    })
    net.generic("face", ("feature",), {"extent": {}, "radius": {}, "length": {}, "surface": {"default": "plane"}})
    net.generic("hole", ("feature",), {"radius": {}, "rect": {}, "depth": {}, "through": {"default": False}})
    net.generic("shaft", ("feature",), {"radius": {}, "rect": {}, "length": {}})
    for shape, features in (("block", block_features("-", (2.0, 2.0, 2.0))),
                            ("cylinder", cylinder_features("-", 1.0, 2.0))):
        for f in features.values():
            if f.is_curved:
                continue  # a curved face's frame is a face holding its own (define_kinds: none needed)
            # A built-in feature's directions are the same on every object of the shape:
            # its generic frame holds them once and each object's feature inherits them.
            net.generic(builtin_kind(shape, f.name), (f.kind,), {
                "axis": {"value": [tuple(float(x) for x in f.axis)]},
                "xdir": {"value": [tuple(float(x) for x in f.xdir)]},
                "builtin": {"value": [True]},
            })
    net.generic("relation", ("thing",), {
        "first": _FRAME, "second": _FRAME, "bodies": _FRAME, "owner": _FRAME, "listed_in": _FRAME,
        "holds": {"if_added": "map-relation", "if_removed": "unmap-relation"},
        "order": {},
    })
    net.generic("against", ("relation",))
    net.generic("fit", ("relation",), {"fit_kind": {}, "clearance": {}})
    net.generic("circular-fit", ("fit",), {"fit_kind": {"default": "circular"}})
    net.generic("restricted-fit", ("fit",), {"fit_kind": {"default": "restricted"}})
    net.generic("key-fit", ("fit",), {"fit_kind": {"default": "key"}})
    net.generic("thread", ("relation",), {"pitch": {}, "clearance": {}})
    net.generic("attached", ("relation",))
    net.generic("constraint", ("thing",), {
        "code": {}, "cv": {}, "point": {}, "pitch": {},
        "body": _FRAME, "partner": _FRAME, "relation": _FRAME,
    })
    for code in NAMED_DOF:
        if code not in CURVED_CODES:
            net.generic(code, ("constraint",), {"code": {"default": code}})
    net.generic("settings", ("thing",), {
        "rules": {}, "linear": {}, "angular": {}, "file": {}, "name": {}, "next_order": {"default": 0},
    })


def define_kinds(net: Network, shapes: Iterable[str] = (), codes: Iterable[str] = (),
                 joints: Iterable[str] = (), couplings: Iterable[str] = ()) -> None:
    """Define the kinds a sphere (``shapes``), curved contacts or joints (``codes``), the ``joints``
    or the ``couplings`` (gear, belt) need, if not yet there.

    Called before a bulk build with what the model holds, and by ``map-relation`` for a
    curved contact made later; a kind defined once stays (a rollback takes back one
    defined in its transaction).
    """
    if "sphere" in shapes and "sphere" not in net:
        net.generic("sphere", ("primitive",), {"radius": {}})
    for kind in joints:
        if "joint" not in net:
            net.generic("joint", ("relation",), {
                "joint_kind": {}, "name": {}, "origin": {}, "axis": {}, "pitch": {}, "turn_limits": {},
                "slide_limits": {}, "turn": {}, "slide": {}, "zero": {},
            })
        if JOINT_FRAMES[kind] not in net:
            net.generic(JOINT_FRAMES[kind], ("joint",), {"joint_kind": {"default": kind}})
    for kind in couplings:
        if kind not in net:
            net.generic(kind, ("relation",), {"ratio": {}, "meshed": {}})
    for code in (*codes, *(["TPRP"] if couplings else [])):
        if code in CURVED_CODES and code not in net:
            net.generic(code, ("constraint",), {"code": {"default": code}})


def _surface_of(net: Network, feature: str) -> str:
    """A feature frame's surface as :data:`kr.geometry.curved.PAIRS` names it."""
    if net.isa(feature, "hole"):
        return "hole"
    return str(net.get1(feature, "surface"))


def against_code_of(net: Network, first: str, second: str) -> str:
    """The code an against between the feature frames ``first`` and ``second`` puts on both bodies."""
    found = pair_code(_surface_of(net, first), _surface_of(net, second))
    return "TPR" if found is None else found[0]


# ---------------------------------------------------------------------- reading helpers


#: The file's relation kinds, most specific first, as :func:`relation_kind` tells them.
_RELATION_KINDS = ("attached", "thread", "fit", "against")


def relation_kind(net: Network, rel: str) -> str:
    """The file's kind of the relation frame ``rel``: against, fit, thread, attached, joint, gear or belt."""
    if is_joint(net, rel):
        return "joint"
    coupling = coupling_kind(net, rel)
    if coupling is not None:
        return coupling
    return next(kind for kind in _RELATION_KINDS if net.isa(rel, kind))


def coupling_kind(net: Network, rel: str) -> str | None:
    """``gear`` or ``belt`` for a relation frame coupling two turns (kinds defined only where used), else None."""
    return next((kind for kind in COUPLINGS if kind in net and net.isa(rel, kind)), None)


def is_joint(net: Network, rel: str) -> bool:
    """Is the relation frame ``rel`` a joint (whose kinds a knowledge base without one does not define)?"""
    return "joint" in net and net.isa(rel, "joint")


def ancestors(net: Network, name: str) -> list[str]:
    """The assemblies ``name`` is a part of, innermost first."""
    out = []
    parents = net.get(name, "part_of")
    while parents:
        out.append(parents[0])
        parents = net.get(parents[0], "part_of")
    return out


def is_stationary(net: Network, name: str) -> bool:
    """Is object ``name``, or an assembly it is a part of, declared stationary?"""
    return bool(net.get1(name, "stationary")) or any(net.get1(a, "stationary") for a in ancestors(net, name))


def tolerance_of(net: Network) -> Tolerance:
    """The knowledge base's tolerance, from :data:`SETTINGS`."""
    return _tolerance(net.get1(SETTINGS, "linear"), net.get1(SETTINGS, "angular"))


@functools.lru_cache(maxsize=64)
def _tolerance(linear: float, angular: float) -> Tolerance:
    # Made and checked once for the values a knowledge base holds: every DOF answer asks for it.
    return Tolerance(linear=linear, angular=angular)


def rules_of(net: Network) -> str:
    """The knowledge base's rule set (a shipped name or a path), from :data:`SETTINGS`."""
    return net.get1(SETTINGS, "rules")


def _pose(net: Network, body: str) -> np.ndarray:
    return np.array(net.get1(body, "pose"), dtype=np.float64)


def group_members(net: Network, bodies: Iterable[str]) -> frozenset[str]:
    """Every object that moves when ``bodies`` move together.

    Moving an object moves the objects attached to it, the parts of an assembly, and,
    for a part of a rigid assembly, the whole assembly (whose parts are attached).
    """
    seen: set[str] = set()
    todo = deque(bodies)
    while todo:
        name = todo.popleft()
        if name in seen:
            continue
        seen.add(name)
        todo.extend(net.get(name, "attached_to"))
        if net.isa(name, "assembly"):
            todo.extend(net.get(name, "parts"))
        for parent in net.get(name, "part_of"):
            if net.get1(parent, "rigid"):
                todo.append(parent)
    return frozenset(seen)


def world_constraints(net: Network, members: frozenset[str]) -> list[Constraint]:
    """The constraints on ``members`` from outside them, in world coordinates.

    A constraint whose partner is a member is internal to the set (no relative motion)
    and left out; STATIONARY has no partner and always counts, also for a part of a
    stationary assembly that is not itself among the members.
    """
    out: list[Constraint] = []
    held = sorted({a for body in members for a in ancestors(net, body)
                   if a not in members and net.get1(a, "stationary")})
    out += [Constraint("STATIONARY", source="stationary") for _ in held[:1]]
    for body in sorted(members):
        names = net.get(body, "constraints")
        if not names:
            continue
        pose = net.get1(body, "pose")
        for name in names:
            if net.get1(name, "ako") != "STATIONARY" and net.get1(name, "partner") in members:
                continue
            out.append(_to_world(net, name, pose))
    return out


def constraint_in_world(net: Network, name: str) -> Constraint:
    """The constraint frame ``name`` in world coordinates, its body placed as it is now."""
    return _to_world(net, name, net.get1(net.get1(name, "body"), "pose"))


def _rotate(pose: Sequence[Sequence[float]], v: Sequence[float]) -> tuple[float, float, float]:
    # Plain arithmetic: for one 3-vector it is several times faster than numpy's call.
    r0, r1, r2 = pose[0], pose[1], pose[2]
    return (r0[0] * v[0] + r0[1] * v[1] + r0[2] * v[2],
            r1[0] * v[0] + r1[1] * v[1] + r1[2] * v[2],
            r2[0] * v[0] + r2[1] * v[1] + r2[2] * v[2])


def _placed_frame(net: Network, feature: str) -> PlacedFeature:
    """A feature frame as a placed :class:`~kr.geometry.features.Feature`, from its slots and its object's pose."""
    body = net.get1(feature, "of")
    get = net.get1
    frame = feature_frame(get(feature, "at"), get(feature, "axis"), get(feature, "xdir"))
    name = feature.partition(".")[2]
    if net.isa(feature, "hole"):
        f = Feature(body, name, "hole", frame, radius=get(feature, "radius", None), rect=get(feature, "rect", None),
                    through=True)
    else:
        f = Feature(body, name, "face", frame, radius=get(feature, "radius", None), length=get(feature, "length", None),
                    extent=get(feature, "extent", None), surface=str(get(feature, "surface")))
    return PlacedFeature(f, _pose(net, body) @ f.feature2body)


def _curved_world(net: Network, name: str) -> Constraint:
    """A curved contact's or a mesh's world constraint, read from its relation's features as they are placed."""
    rel = net.get1(name, "relation")
    if coupling_kind(net, rel) is not None:
        return mesh_constraint(net, rel)
    return against_constraint(_placed_frame(net, net.get1(rel, "first")), _placed_frame(net, net.get1(rel, "second")),
                              rel)


def world_line(net: Network, feature: str) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """A feature's axis in the world: the point at its origin, its direction."""
    pose = net.get1(net.get1(feature, "of"), "pose")
    x, y, z = _rotate(pose, net.get1(feature, "at"))
    return (x + pose[0][3], y + pose[1][3], z + pose[2][3]), _rotate(pose, net.get1(feature, "axis"))


def relation_mesh(net: Network, rel: str) -> Mesh:
    """The mesh of the gear or belt frame ``rel``, its axes as they are placed now.

    Raises :class:`~kr.geometry.gears.MeshError` for axes that no longer mesh.
    """
    a, b = (world_line(net, net.get1(rel, end)) for end in ("first", "second"))
    return mesh_of(a, b, factor_of(str(coupling_kind(net, rel)), float(net.get1(rel, "ratio"))), tolerance_of(net))


def mesh_constraint(net: Network, rel: str) -> Constraint:
    """A gear's or belt's constraint on each of its bodies: TPRP along the mesh's normal at its pitch point.

    Axes that no longer mesh (a motion tilted one, on its way to being refused) leave
    nothing to move: FIX.
    """
    try:
        mesh = relation_mesh(net, rel)
    except MeshError:
        return Constraint("FIX", source=rel)
    return Constraint("TPRP", mesh.normal, mesh.point, source=rel)


def _to_world(net: Network, name: str, pose: Sequence[Sequence[float]]) -> Constraint:
    code = net.get1(name, "ako")  # a constraint frame is an instance of its code's frame
    if code == "STATIONARY":
        return Constraint(code, source="stationary")
    if code == "FIX":  # a fixed joint's
        return Constraint(code, source=net.get1(name, "relation"))
    if code in CURVED_CODES and not net.get(name, "point"):  # a contact's, read from its features
        return _curved_world(net, name)
    cv = _rotate(pose, net.get1(name, "cv")) if code in VECTOR_CODES else None
    point = pitch = None
    if code in POINT_CODES:
        x, y, z = _rotate(pose, net.get1(name, "point"))
        point = (x + pose[0][3], y + pose[1][3], z + pose[2][3])
    if code == "HEL":
        pitch = net.get1(name, "pitch")
    return Constraint(code, cv, point, pitch, net.get1(name, "relation"))


def simplify_members(net: Network, members: frozenset[str], rules: str | None = None, *,
                     trace: bool = True) -> Simplification:
    """Simplify the outside constraints of ``members`` with ``rules`` (default: the KB's set)."""
    return simplify_constraints(net, world_constraints(net, members), rules, trace=trace)


def simplify_constraints(net: Network, constraints: Sequence[Constraint], rules: str | None = None, *,
                         trace: bool = True) -> Simplification:
    """Simplify world ``constraints`` with ``rules`` (default: the KB's set) under the KB's tolerance."""
    return simplify(constraints, rules if rules is not None else rules_of(net), tol=tolerance_of(net), trace=trace)


# ---------------------------------------------------------------------- demons


def map_relation(net: Network, rel: str, out: FrameWriter) -> None:
    """Make what the relation frame ``rel`` holding means: the ``map-relation`` demon's work.

    One constraint frame on each body, put in its ``constraints`` (an attachment links
    the two bodies' ``attached_to`` instead). Read through ``net``, written through
    ``out``: the demon writes into the network, the bulk build (:mod:`kr.kb.build`) into
    its load, so both make the same frames.
    """
    first, second = net.get1(rel, "first"), net.get1(rel, "second")
    if net.isa(rel, "attached"):
        out.put(first, "attached_to", second)
        out.put(second, "attached_to", first)
        return
    if is_joint(net, rel):
        code = JOINT_CODES[str(net.get1(rel, "joint_kind"))]
        for body, partner in ((first, second), (second, first)):
            name = constraint_name(body, rel)
            held: dict[str, dict[str, object]] = {
                **joint_constraint_slots(net, rel, body), "body": {"value": [body]},
                "partner": {"value": [partner]}, "relation": {"value": [rel]}}
            out.instance(name, (code,), held)
            out.put(body, "constraints", name)
        return
    coupled = coupling_kind(net, rel) is not None
    if coupled or net.isa(rel, "against"):
        code, pitch = "TPRP" if coupled else against_code_of(net, first, second), None
        if code in CURVED_CODES:
            for body, partner in ((net.get1(first, "of"), net.get1(second, "of")),
                                  (net.get1(second, "of"), net.get1(first, "of"))):
                name = constraint_name(body, rel)
                out.instance(name, (code,), {"body": {"value": [body]}, "partner": {"value": [partner]},
                                             "relation": {"value": [rel]}})
                out.put(body, "constraints", name)
            return
    elif net.isa(rel, "thread"):
        code, pitch = constraint_code("thread"), net.get1(rel, "pitch")
    else:
        code, pitch = constraint_code("fit", net.get1(rel, "fit_kind")), None
    for feature, other in ((first, second), (second, first)):
        body, partner = net.get1(feature, "of"), net.get1(other, "of")
        name = constraint_name(body, rel)
        point = net.get1(feature, "at") if code in AXIS_CODES else None
        slots = {
            "cv": {"value": [net.get1(feature, "axis")]},
            "body": {"value": [body]}, "partner": {"value": [partner]}, "relation": {"value": [rel]},
        }
        if point is not None:
            slots["point"] = {"value": [point]}
        if pitch is not None:
            slots["pitch"] = {"value": [pitch]}
        out.instance(name, (code,), slots)
        out.put(body, "constraints", name)


def map_stationary(body: str, out: FrameWriter) -> None:
    """Make what ``stationary: true`` on ``body`` means, a STATIONARY constraint (the ``map-stationary`` demon)."""
    name = constraint_name(body, "stationary")
    out.instance(name, ("STATIONARY",), {"body": {"value": [body]}})
    out.put(body, "constraints", name)


def _map_relation(call: DemonCall) -> None:
    if call.value is True:
        net, rel = call.network, call.frame
        if net.isa(rel, "against"):
            define_kinds(net, codes=(against_code_of(net, net.get1(rel, "first"), net.get1(rel, "second")),))
        elif is_joint(net, rel):  # its kinds are there: the frame is one
            define_kinds(net, codes=(JOINT_CODES[str(net.get1(rel, "joint_kind"))],))
        elif (coupling := coupling_kind(net, rel)) is not None:
            define_kinds(net, couplings=(coupling,))
        map_relation(net, rel, net)


def _unmap_relation(call: DemonCall) -> None:
    net, rel = call.network, call.frame
    first, second = net.get1(rel, "first"), net.get1(rel, "second")
    if net.isa(rel, "attached"):
        net.remove(first, "attached_to", second)
        net.remove(second, "attached_to", first)
        return
    joint = is_joint(net, rel)  # between objects, not features
    for end in (first, second):
        name = constraint_name(end if joint else net.get1(end, "of"), rel)
        if name in net:
            net.delete(name)


def _map_stationary(call: DemonCall) -> None:
    if call.value is True:
        map_stationary(call.frame, call.network)


def _unmap_stationary(call: DemonCall) -> None:
    name = constraint_name(call.frame, "stationary")
    if call.value is True and name in call.network:
        call.network.delete(name)


def _group_changed(call: DemonCall) -> None:
    net = call.network
    changed = [call.frame]
    if call.slot == "attached_to" and call.value in net:
        changed.append(call.value)  # an attachment changes the groups on both sides
    if call.slot == "pose":
        # a curved contact's constraint follows both poses: the partner's answer changes too
        changed += [net.get1(c, "partner") for c in net.get(call.frame, "constraints")
                    if net.get1(c, "ako") in CURVED_CODES]
    members = group_members(net, changed)
    # An assembly's answer depends on its parts, so theirs changing changes it.
    for name in members | {a for member in members for a in ancestors(net, member)}:
        net.remove(name, "dof", ALL)


def _compute_dof(call: DemonCall) -> Sequence[object]:
    net, body = call.network, call.frame
    if net.is_generic(body):
        return []  # a kind has no pose and no relations: nothing to answer, nothing to inherit
    result = simplify_members(net, group_members(net, (body,)), trace=False).result
    return [dof_value(result, rules_of(net))]


def dof_value(result: Constraint, rules: str) -> dict[str, object]:
    """A simplified constraint as the plain value the ``dof`` slot holds."""
    value: dict[str, object] = {"code": result.code, "cv": result.cv, "point": result.point, "rules": rules}
    if result.pitch is not None:
        value["pitch"] = result.pitch
    if result.roll is not None:
        value["roll"] = result.roll
    return value


def _world_at(call: DemonCall) -> Sequence[object]:
    net, feature = call.network, call.frame
    if net.is_generic(feature):
        return []
    pose = _pose(net, net.get1(feature, "of"))
    local = np.asarray(net.get1(feature, "at"), dtype=np.float64)
    return [tuple(float(x) for x in pose[:3, :3] @ local + pose[:3, 3])]


def _world_axis(call: DemonCall) -> Sequence[object]:
    net, feature = call.network, call.frame
    if net.is_generic(feature):
        return []
    pose = _pose(net, net.get1(feature, "of"))
    return [tuple(float(x) for x in pose[:3, :3] @ np.asarray(net.get1(feature, "axis"), dtype=np.float64))]


def domain_registry(on_moved: Callable[[str], None] | None = None) -> DemonRegistry:
    """A registry holding the domain's demons, by the names the generic frames use.

    ``on_moved(name)`` is told of every pose change (the ``pose-moved`` demon), for a
    caller that keeps something derived from poses outside the network.
    """
    registry = DemonRegistry()

    def pose_moved(call: DemonCall) -> None:
        if on_moved is not None:
            on_moved(call.frame)

    registry.add("pose-moved", pose_moved)
    registry.add("map-relation", _map_relation)
    registry.add("unmap-relation", _unmap_relation)
    registry.add("map-stationary", _map_stationary)
    registry.add("unmap-stationary", _unmap_stationary)
    registry.add("group-changed", _group_changed)
    registry.add("compute-dof", _compute_dof)
    registry.add("world-at", _world_at)
    registry.add("world-axis", _world_axis)
    return registry
