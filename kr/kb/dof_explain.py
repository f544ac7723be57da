"""``kr dof --explain``'s why, from the exact reference: the relations that add nothing, and who forbids what.

:mod:`kr.dof.explain` does the reasoning on world constraints; this module asks it
about bodies of a knowledge base and says the answer in the words ``kr dof`` uses: a
relation as ``against B2.bottom B3.top`` (its frame in JSON), with its place in the file.

- :func:`explain_freedoms` -- the :class:`Explanation` of what bodies moving together can
  do (``kr dof --explain``; ``kr solve --explain`` may call it too).
- :class:`Explanation` -- the redundant relations and the freedoms lacked, with
  :meth:`~Explanation.lines` for text and :meth:`~Explanation.to_json` for
  ``kr dof --json --explain``'s ``explanation``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from kr.dof.constraints import Constraint, Vec3
from kr.dof.explain import LostFreedom, Redundancy, explain_constraints, reference_point
from kr.dof.twists import exact_simplify
from kr.kb.dof_query import DofAnswer, dof_answer
from kr.kb.dof_sources import STATIONARY_SOURCE, and_text, relation_text, stationary_chain
from kr.kb.domain import relation_name, tolerance_of
from marked_yaml import Mark

if TYPE_CHECKING:
    from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["Explanation", "explain_freedoms"]


@dataclass(frozen=True)
class Explanation:
    """Why a set of bodies can do what it can, by the exact reference.

    ``bodies`` as asked; ``exact`` the exact reference's answer (the explanation is of
    it, whatever rule set answered); ``about`` the reference point the freedoms are
    named at; ``redundant`` relations that can be removed all together leaving the
    motion unchanged, in file order, each with what it adds nothing to; ``lacks`` a
    basis of the freedoms the bodies lack, each with the relations that forbid it.
    ``words`` says each source (relation frame, or ``stationary``) as ``kr dof`` writes
    it; ``places`` the ``FILE:LINE:COL`` of each relation read from the file.
    """

    bodies: tuple[str, ...]
    exact: Constraint
    about: Vec3
    redundant: tuple[Redundancy, ...]
    lacks: tuple[LostFreedom, ...]
    words: Mapping[str, str]
    places: Mapping[str, str]

    def _say(self, sources: Sequence[str]) -> str:
        return and_text([self.words.get(s, s) for s in sources])

    def lines(self, answered: Constraint | None = None) -> list[str]:
        """The text ``kr dof --explain`` prints; a line on the exact answer when ``answered`` differs from it."""
        out = []
        if answered is not None and not answered.same_as(self.exact):
            out.append(f"exact reference: {self.exact}  -- what the lines below explain; "
                       f"the rule set answers {answered}")
        for r in self.redundant:
            given = f"adds nothing to {self._say(r.given)}" if r.given else "adds nothing"
            out.append(f"redundant: {self.words.get(r.source, r.source)} ({given})")
        if not self.redundant:
            out.append("redundant: none")
        for lost in self.lacks:
            out.append(f"lacks {lost.name}: {self._say(lost.sources)}")
        if not self.lacks:
            out.append("lacks: nothing")
        return out

    def to_json(self) -> dict[str, Any]:
        """``{"exact", "about", "redundant": [{relation, given, place}], "lacks": [{freedom, twist, relations}]}``."""
        return {
            "exact": self.exact.to_json(),
            "about": list(self.about),
            "redundant": [{"relation": r.source, "given": list(r.given), "place": self.places.get(r.source)}
                          for r in self.redundant],
            "lacks": [{"freedom": lost.name, "twist": list(lost.twist), "relations": list(lost.sources)}
                      for lost in self.lacks],
        }


def explain_freedoms(kb: KnowledgeBase, bodies: str | Sequence[str], *, answer: DofAnswer | None = None) -> Explanation:
    """Why ``bodies`` moving together can do what they can, by the exact reference.

    ``answer`` is their :class:`~kr.kb.dof_query.DofAnswer` when already at hand (its
    members and constraints are reused; its rule set does not matter).

    Raises
    ------
    UnknownBodyError
        If a body is not an object of the assembly.
    """
    net, model = kb.net, kb.model
    if answer is None:
        answer = dof_answer(net, model, (bodies,) if isinstance(bodies, str) else tuple(bodies), "exact", trace=False)
    tol = tolerance_of(net)
    places = {relation_name(r.kind, r.first, r.second): r.mark for r in model.relations if isinstance(r.mark, Mark)}
    relations = sorted(answer.relations, key=lambda rel: _file_order(rel, places, net.get1(rel, "order")))
    constraints = answer.constraints
    exact = exact_simplify(constraints, tol)
    report = explain_constraints(constraints, relations, reference_point(exact, _centroid(kb, answer.members)), tol)
    words = {rel: relation_text(net, rel) for rel in relations}
    if any(c.source == STATIONARY_SOURCE for c in constraints):
        held = stationary_chain(net, answer.members)
        words[STATIONARY_SOURCE] = f"{held[0]} declared stationary" if held is not None else "declared stationary"
    return Explanation(answer.bodies, exact, report.about, report.redundant, report.lacks,
                       words, {rel: str(places[rel]) for rel in relations if rel in places})


def _file_order(rel: str, places: Mapping[str, Mark], order: int) -> tuple[int, int, int, int]:
    """Where a relation stands in the file: by its place; one made since (no place) after, as added."""
    mark = places.get(rel)
    return (0, mark.line, mark.column, order) if mark is not None else (1, 0, 0, order)


def _centroid(kb: KnowledgeBase, members: Sequence[str]) -> np.ndarray:
    """The mean position of the primitive bodies among ``members`` (the origin if none)."""
    bodies = [m for m in members if not kb.model.objects[m].is_assembly]
    if not bodies:
        return np.zeros(3)
    return np.mean([kb.pose(m)[:3, 3] for m in bodies], axis=0)
