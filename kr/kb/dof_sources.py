"""Where a DOF answer came from: the relations that produced it, or what holds it still.

A code's meaning (:data:`kr.dof.constraints.CODE_MEANINGS`) says what the bodies can do;
this module says why, from the answer itself, so that ``kr dof`` never glosses an RL as a
restricted fit when two other contacts made it.

- :func:`contributing_sources` -- the constraint sources (relation frames) the result
  follows from, and those the rules found to add nothing, read from the firings.
- :class:`Link`, :func:`stationary_chain` -- how the bodies asked about reach an object
  declared stationary (attached to it, a part of it, an assembly with a part attached
  to it), following the links along which bodies move together.
- :func:`relation_text` -- a relation frame as ``against B2.bottom B3.top``.
- :func:`and_text` -- ``A, B and C``.
- :func:`gloss` -- the line ``kr dof`` prints after ``--``: meaning, then where from.
- :func:`sources_json` -- the same as data, for ``kr dof --json``.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

from frames import Network
from kr.dof.constraints import CODE_MEANINGS
from kr.kb.dof_query import DofAnswer
from rules import Fact, Firing

__all__ = ["contributing_sources", "Link", "stationary_chain", "relation_text", "and_text", "gloss", "sources_json",
           "STATIONARY_SOURCE", "LINKS"]

#: The ``source`` of a STATIONARY constraint: a declaration, not a relation.
STATIONARY_SOURCE = "stationary"

#: The links along which bodies move together, as :class:`Link` names them, and their words.
LINKS: dict[str, str] = {
    "attached-to": "attached to",
    "has-part": "has the part",
    "part-of": "a part of",
}


def contributing_sources(answer: DofAnswer) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The sources of the constraints the result follows from, and of those that add nothing.

    Read from the rule firings: a fact a rule asserts follows from the facts the rule
    matched; a fact a rule drops while keeping another adds nothing to it. Without
    firings to read (one constraint, the exact reference, an unresolved answer) every
    constraint counts. Both tuples keep the order of ``answer.constraints``.
    """
    given = list(dict.fromkeys(c.source for c in answer.constraints if c.source is not None))
    simplification = answer.simplification
    used: set[str] | None = None
    if simplification.resolved and simplification.trace:
        used = _traced(simplification.trace, given)
    elif simplification.resolved and len(given) == 1:
        used = set(given)
    if used is None:
        return tuple(given), ()
    return tuple(s for s in given if s in used), tuple(s for s in given if s not in used)


def _traced(trace: Sequence[Firing], given: list[str]) -> set[str] | None:
    """The sources the one fact left follows from, or None when the firings do not say."""
    origins: dict[int, set[str]] = {}
    alive: set[int] = set()
    seen: set[str] = set()

    def origin(fact: Fact) -> set[str]:
        if fact.tag not in origins:  # a given constraint, first seen here
            source = fact.fields.get("source")
            origins[fact.tag] = {source} if isinstance(source, str) else set()
            alive.add(fact.tag)
            if isinstance(source, str):
                seen.add(source)
        return origins[fact.tag]

    for firing in trace:
        union = set().union(*(origin(f) for f in firing.matched))
        for fact in firing.asserted:
            origins[fact.tag] = set(union)
            alive.add(fact.tag)
        for fact in firing.retracted:
            origin(fact)
            alive.discard(fact.tag)
    untouched = [s for s in given if s not in seen]
    if len(alive) == 1 and not untouched:
        return origins[next(iter(alive))]
    if not alive and len(untouched) == 1:
        return {untouched[0]}
    return None


@dataclass(frozen=True)
class Link:
    """One step from ``body`` to ``to`` along which they move together (a :data:`LINKS` name)."""

    body: str
    link: str
    to: str

    def to_json(self) -> dict[str, str]:
        return {"body": self.body, "link": self.link, "to": self.to}


def stationary_chain(net: Network, bodies: Sequence[str]) -> tuple[str, tuple[Link, ...]] | None:
    """The object declared stationary that holds ``bodies`` still, and the links to it.

    Breadth first from the bodies along the links by which bodies move together
    (attached bodies, an assembly's parts, the rigid assembly of a part), so that the
    chain is a shortest one; an assembly declared stationary holds its parts even when
    it does not move with them. None when nothing declared stationary is reached.
    """
    came: dict[str, Link | None] = {b: None for b in bodies}
    todo = deque(bodies)
    while todo:
        name = todo.popleft()
        if net.get1(name, "stationary"):
            return name, _back(came, name)
        up: list[Link] = []
        child = name
        for parent in _parents(net, name):
            up.append(Link(child, "part-of", parent))
            if net.get1(parent, "stationary"):
                return parent, _back(came, name) + tuple(up)
            child = parent
        for link in _links(net, name):
            if link.to not in came:
                came[link.to] = link
                todo.append(link.to)
    return None


def _parents(net: Network, name: str) -> list[str]:
    out, parents = [], net.get(name, "part_of")
    while parents:
        out.append(parents[0])
        parents = net.get(parents[0], "part_of")
    return out


def _links(net: Network, name: str) -> list[Link]:
    links = [Link(name, "attached-to", other) for other in net.get(name, "attached_to")]
    if net.isa(name, "assembly"):
        links += [Link(name, "has-part", part) for part in net.get(name, "parts")]
    links += [Link(name, "part-of", parent) for parent in net.get(name, "part_of") if net.get1(parent, "rigid")]
    return links


def _back(came: dict[str, Link | None], name: str) -> tuple[Link, ...]:
    chain: list[Link] = []
    link = came[name]
    while link is not None:
        chain.append(link)
        link = came[link.body]
    return tuple(reversed(chain))


def relation_text(net: Network, source: str) -> str:
    """A constraint's source in words: ``against B2.bottom B3.top``, ``declared stationary``."""
    if source == STATIONARY_SOURCE or source not in net:
        return "declared stationary" if source == STATIONARY_SOURCE else source
    kind = net.linearisation(source)[1]
    return f"{kind} {net.get1(source, 'first')} {net.get1(source, 'second')}"


def and_text(items: Sequence[str]) -> str:
    """``A``, ``A and B``, ``A, B and C``."""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _chain_text(chain: tuple[Link, ...], subject: str | None) -> str:
    """``attached to FRAME, which is declared stationary``; with a subject, ``B2 is attached ...``."""
    if not chain:
        return f"{subject} is declared stationary" if subject else "declared stationary"
    steps = [f"{LINKS[link.link]} {link.to}" for link in chain]
    head = f"{subject} is {steps[0]}" if subject else steps[0]
    return ", which is ".join([head, *steps[1:]]) + ", which is declared stationary"


def gloss(net: Network, answer: DofAnswer) -> str:
    """What the answer's code means and where it came from, as ``kr dof`` prints it after ``--``.

    ``never moves; attached to FRAME, which is declared stationary``;
    ``rotate about the axis CV through POINT only; from against LEAF2.bottom LEAF1.top
    and circular-fit PIN.shaft LEAF2.H``. Several bodies asked: the chain names the one
    it starts from.
    """
    code = answer.result.code
    meaning = CODE_MEANINGS.get(code, "")
    several = len(answer.bodies) > 1
    if code == "STATIONARY":
        held = stationary_chain(net, answer.bodies)
        if held is None:
            return meaning
        holder, chain = held
        subject = (chain[0].body if chain else holder) if several else None
        return f"{meaning}; {_chain_text(chain, subject)}"
    if code == "UNRESOLVED":
        return meaning
    used, unused = contributing_sources(answer)
    if not used:
        return f"{meaning}; no relation constrains {'them' if several else 'it'}" if code == "FREE" else meaning
    text = f"{meaning}; from {and_text([relation_text(net, s) for s in used])}"
    if unused:
        verb = "adds" if len(unused) == 1 else "add"
        text += f" ({and_text([relation_text(net, s) for s in unused])} {verb} nothing)"
    return text


def sources_json(net: Network, answer: DofAnswer) -> dict[str, object]:
    """``{"sources": [...], "redundant": [...], "held_by": {...} | null}`` for ``kr dof --json``.

    ``sources`` are the relation frames the result follows from, ``redundant`` those the
    rules found to add nothing (both empty for STATIONARY, UNRESOLVED lists every one in
    ``sources``); ``held_by`` is, for STATIONARY, the object declared stationary and the
    links that reach it.
    """
    held: dict[str, object] | None = None
    used: tuple[str, ...] = ()
    unused: tuple[str, ...] = ()
    if answer.result.code == "STATIONARY":
        found = stationary_chain(net, answer.bodies)
        if found is not None:
            held = {"body": found[0], "links": [link.to_json() for link in found[1]]}
    else:
        used, unused = contributing_sources(answer)
    return {"sources": [s for s in used if s != STATIONARY_SOURCE],
            "redundant": [s for s in unused if s != STATIONARY_SOURCE], "held_by": held}
