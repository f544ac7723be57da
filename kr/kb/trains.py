"""Gear trains in the frames: which units a gear or belt couples, and how they may move with each other.

A *unit* is a body's attached group (what moves with it rigidly, :func:`~kr.kb.domain.group_members`).

- :func:`train_of` -- the units a body's unit is coupled to through gears and belts, its own first.
- :func:`units_of` -- a set of bodies split into its units.
- :func:`coupled_answer` -- the coupled motions of a set's units (:func:`kr.dof.coupled.coupled_motions`),
  when a gear or belt joins two of them; none otherwise.
- :func:`driven_twists` -- every unit's twist when the first is driven by a given twist
  (:func:`kr.dof.coupled.driven_motion`), or None.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Sequence

import numpy as np

from frames import Network
from kr.dof.constraints import Constraint
from kr.dof.coupled import Link, coupled_motions, driven_motion
from kr.geometry.gears import COUPLINGS, MeshError
from kr.geometry.tolerance import Tolerance
from kr.kb.domain import ancestors, constraint_in_world, coupling_kind, group_members, relation_mesh, tolerance_of

__all__ = ["train_of", "units_of", "coupled_answer", "driven_twists"]


def units_of(net: Network, bodies: Iterable[str]) -> list[frozenset[str]]:
    """``bodies`` and what moves with them, split into attached groups, in the order first met."""
    units: list[frozenset[str]] = []
    seen: set[str] = set()
    for body in bodies:
        if body in seen:
            continue
        unit = group_members(net, (body,))
        seen |= unit
        units.append(unit)
    return units


def _has_couplings(net: Network) -> bool:
    """Does the knowledge base hold a gear or belt at all (their kinds are defined only where used)?"""
    return any(kind in net for kind in COUPLINGS)


def _couplings(net: Network, body: str) -> list[str]:
    """The gear and belt frames naming ``body``."""
    if not _has_couplings(net):
        return []
    return [rel for rel, _, key in net.graph.in_edges(body, keys=True)
            if key == "bodies" and coupling_kind(net, rel) is not None]


def train_of(net: Network, body: str) -> list[frozenset[str]]:
    """The units coupled to ``body``'s through gears and belts (transitively), ``body``'s first."""
    first = group_members(net, (body,))
    units = [first]
    seen = set(first)
    todo = deque([first])
    while todo:
        unit = todo.popleft()
        for member in sorted(unit):
            for rel in _couplings(net, member):
                for other in net.get(rel, "bodies"):
                    if other in seen:
                        continue
                    found = group_members(net, (other,))
                    seen |= found
                    units.append(found)
                    todo.append(found)
    return units


def _system(net: Network, units: Sequence[frozenset[str]]) -> tuple[list[list[Constraint]], list[Link], bool]:
    """Each unit's constraints from outside the units, the relations between units, and whether one is a coupling."""
    index = {member: u for u, unit in enumerate(units) for member in unit}
    own: list[list[Constraint]] = []
    links: list[Link] = []
    coupled = False
    for u, unit in enumerate(units):
        cs: list[Constraint] = []
        held = [a for body in unit for a in ancestors(net, body) if a not in index and net.get1(a, "stationary")]
        if held:
            cs.append(Constraint("STATIONARY", source="stationary"))
        for body in sorted(unit):
            for name in net.get(body, "constraints"):
                partner = net.get1(name, "partner", None)
                if net.get1(name, "ako") == "STATIONARY" or partner not in index:
                    cs.append(constraint_in_world(net, name))
                elif index[partner] > u:  # one side of each relation between two units
                    rel = net.get1(name, "relation")
                    coupled = coupled or coupling_kind(net, rel) is not None
                    links.append((u, index[partner], [constraint_in_world(net, name)]))
        own.append(cs)
    return own, links, coupled


def coupled_answer(net: Network, bodies: Iterable[str]) -> list[dict[str, np.ndarray]]:
    """The motions of ``bodies``' units with each other that are no rigid motion of them all.

    Asked only when a gear or belt joins two of the units (else none: a set moves as one).
    Each motion maps every member to its world twist, scaled so that the first unit that
    moves does so by a unit twist (one radian when it turns), its first component positive.
    """
    if not _has_couplings(net):
        return []
    units = units_of(net, bodies)
    own, links, coupled = _system(net, units)
    if not coupled:
        return []
    out = []
    for twists in coupled_motions(own, links, tolerance_of(net)):
        first = next(t for t in twists if float(np.linalg.norm(t)) > 0.0)
        turn = float(np.linalg.norm(first[:3]))
        size = turn if turn > 0.0 else float(np.linalg.norm(first[3:]))
        leading = next(float(x) for x in first if x != 0.0)  # its first turn (or slide) positive
        twists = twists / (size if leading > 0.0 else -size) + 0.0  # no -0.0
        out.append({member: twists[u] for u, unit in enumerate(units) for member in sorted(unit)})
    return out


def driven_twists(net: Network, units: Sequence[frozenset[str]], twist: np.ndarray) -> np.ndarray | None:
    """Each unit's world twist when ``units[0]`` moves by ``twist`` and the others as the relations make them."""
    own, links, _ = _system(net, units)
    tol = tolerance_of(net)
    twists = driven_motion(own, links, 0, twist, tol)
    if twists is None:
        return None
    twists[0] = twist  # as asked, not as solved (up to rounding): a joint's value keeps it exactly
    _exact_turns(net, units, twists, tol)
    return twists


def _exact_turns(net: Network, units: Sequence[frozenset[str]], twists: np.ndarray, tol: Tolerance) -> None:
    """Each unit that turns about its mesh's axis by the ratio, as solved, given that turn exactly.

    The null space is exact only up to rounding; a gear's second turns ``-ratio`` times
    the first, and the product says so to the last bit (a turn of 90 deg by a ratio of 2
    is 180, not 180.00000000001), so that the joints' values saved are the numbers meant.
    """
    index = {member: u for u, unit in enumerate(units) for member in unit}
    done = {0}
    todo = deque([0])
    while todo:
        u = todo.popleft()
        for member in sorted(units[u]):
            for rel in _couplings(net, member):
                ends = [index.get(body) for body in net.get(rel, "bodies")]  # a's unit, b's
                v = ends[1] if ends[0] == u else ends[0]
                if v is None or v in done:
                    continue
                exact = _geared_turn(net, rel, twists[u], u == ends[0], tol)
                if exact is not None and float(np.linalg.norm(exact - twists[v])) <= tol.angular * max(
                        1.0, float(np.linalg.norm(twists[v]))):
                    twists[v] = exact
                    done.add(v)
                    todo.append(v)


def _geared_turn(net: Network, rel: str, driving: np.ndarray, driving_is_a: bool, tol: Tolerance
                 ) -> np.ndarray | None:
    """The other end's twist when one end of the gear or belt ``rel`` turns by ``driving`` about its own axis."""
    try:
        mesh = relation_mesh(net, rel)
    except MeshError:
        return None
    (pa, ua), (pb, ub) = mesh.axes
    p_in, u_in, p_out, u_out = (pa, ua, pb, ub) if driving_is_a else (pb, ub, pa, ua)
    w = driving[:3]
    rate = float(np.dot(w, u_in))
    about = np.cross(np.asarray(p_in, dtype=np.float64), w)
    if float(np.linalg.norm(w - rate * np.asarray(u_in))) > tol.angular * max(1.0, abs(rate)) or \
            float(np.linalg.norm(driving[3:] - about)) > tol.linear * max(1.0, abs(rate)):
        return None  # not a turn about its own axis: leave the solved twist
    out = rate * mesh.factor if driving_is_a else rate / mesh.factor
    w_out = out * np.asarray(u_out, dtype=np.float64)
    return np.r_[w_out, np.cross(np.asarray(p_out, dtype=np.float64), w_out)]
