"""DOF questions: what a body, or a set of bodies moving together, can still do.

Two ways to ask, with the same answer:

- :func:`asked_set` -- the bodies asked, what moves with them, the constraints from outside.
- :func:`dof_answer` -- computed on the spot, with everything ``kr dof --explain``
  shows: the members that move with the bodies, the outside relations, their
  constraints in world coordinates and the rule set's run over them.
- :func:`dof_slot` -- a body's ``dof`` slot, which its if-needed demon
  (``compute-dof``, :mod:`kr.kb.domain`) computes and the frames cache until a member's
  constraints, pose or attachments change.
- :class:`DofAnswer` -- the answer of :func:`dof_answer`, and its ``kr dof --json``
  document; :attr:`DofAnswer.twists`, the motions allowed as the exact reference finds
  them, whatever rule set answered.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from frames import Network
from kr.dof.constraints import Constraint
from kr.dof.simplify import Simplification
from kr.dof.twists import exact_basis, readable_basis
from kr.geometry.formatting import rounded
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.kb.bodies import check_body
from kr.kb.domain import group_members, simplify_constraints, tolerance_of, world_constraints
from kr.model.assembly import AssemblyModel

__all__ = ["DofAnswer", "dof_answer", "dof_slot", "asked_set"]


@dataclass(frozen=True)
class DofAnswer:
    """What a set of bodies moving together can still do.

    ``bodies`` as asked; ``members`` every object that moves with them (attached
    groups, parts of assemblies); ``relations`` the relations with outside bodies that
    constrain them; ``constraints`` those relations' constraints in world coordinates;
    ``simplification`` the rule set's run over them; ``tol`` the knowledge base's
    tolerance.
    """

    bodies: tuple[str, ...]
    members: tuple[str, ...]
    relations: tuple[str, ...]
    constraints: tuple[Constraint, ...]
    simplification: Simplification
    tol: Tolerance = field(default=DEFAULT, compare=False)

    @property
    def result(self) -> Constraint:
        """The simplified constraint."""
        return self.simplification.result

    @cached_property
    def twists(self) -> np.ndarray:
        """What the bodies may do at this instant, by the exact reference whatever rule set
        answered: orthonormal world twists ``[wx, wy, wz, vx, vy, vz]`` at the world origin
        (:func:`kr.dof.twists.readable_basis`), one row per freedom."""
        return readable_basis(exact_basis(self.constraints, self.tol))

    def to_json(self) -> dict[str, object]:
        """The ``kr dof --json`` document (docs/cli.md), plus ``members``."""
        data: dict[str, object] = {"bodies": list(self.bodies)}
        data.update(self.result.to_json())
        data["rules"] = self.simplification.rules
        data["members"] = list(self.members)
        if self.result.code == "UNRESOLVED":
            data["remaining"] = [c.to_json() for c in self.simplification.remaining]
        data["freedoms"] = int(self.twists.shape[0])
        data["twists"] = [[rounded(float(x)) for x in row] for row in self.twists]
        return data


def asked_set(net: Network, model: AssemblyModel, bodies: str | Sequence[str]
               ) -> tuple[tuple[str, ...], frozenset[str], tuple[Constraint, ...]]:
    """The bodies asked (each checked), every object moving with them, and the world constraints on that set
    from outside it: what a question about several bodies moving together starts from.

    Raises :class:`UnknownBodyError` if a body is not an object of the assembly.
    """
    asked = (bodies,) if isinstance(bodies, str) else tuple(bodies)
    for name in asked:
        check_body(model, name)
    members = group_members(net, asked)
    return asked, members, tuple(world_constraints(net, members))


def dof_answer(net: Network, model: AssemblyModel, bodies: str | tuple[str, ...] | list[str],
               rules: str | None = None, *, trace: bool = True) -> DofAnswer:
    """What ``bodies`` moving together can still do, simplified with ``rules`` (default: the KB's set).

    The firings are kept only with ``trace`` (``--explain`` shows them).

    Raises
    ------
    UnknownBodyError
        If a body is not an object of the assembly.
    """
    asked, members, constraints = asked_set(net, model, bodies)
    simplification = simplify_constraints(net, constraints, rules, trace=trace)
    relations = tuple(dict.fromkeys(c.source for c in constraints
                                    if c.source is not None and c.source != "stationary"))
    return DofAnswer(asked, tuple(sorted(members)), relations, constraints, simplification, tolerance_of(net))


def dof_slot(net: Network, model: AssemblyModel, body: str) -> dict[str, object]:
    """A copy of the body's ``dof`` slot (computed by its if-needed demon, then cached by the frames)."""
    check_body(model, body)
    return dict(net.get1(body, "dof"))  # the frames hold a read-only mapping
