"""The constraint an against puts on a body, in the world, from its two placed features.

- :func:`against_code` -- the code an against between two features leaves (TPR for two
  flat faces; TPRL, TPRP or RP for a curved contact, :data:`kr.geometry.curved.PAIRS`).
- :func:`against_constraint` -- the world constraint on the body of one of its features.

Flat faces leave each body TPR along its own face's normal (paper Fig. 3), which moves
with the body. A curved contact leaves both bodies the one relative motion of the
contact, which depends on both poses (a roller's contact line is on the table, its
direction the roller's axis): it is read from the features as they are placed
(:func:`kr.geometry.curved.contact_of`).
"""

from __future__ import annotations

from kr.dof.constraints import Constraint
from kr.geometry.curved import contact_of, is_curved_against, pair_of, surface_text
from kr.geometry.features import Feature, PlacedFeature

__all__ = ["against_code", "against_constraint"]


def _vec(v: object) -> tuple[float, float, float]:
    x, y, z = (float(c) for c in v)  # type: ignore[attr-defined]
    return (x, y, z)


def against_code(a: Feature, b: Feature) -> str:
    """The code an against between ``a`` and ``b`` leaves both bodies.

    Raises
    ------
    ValueError
        For features no against joins.
    """
    found = pair_of(a, b)
    if found is None:
        raise ValueError(f"expected an against kr knows, got {surface_text(a)} against {surface_text(b)}")
    return found[0]


def against_constraint(own: PlacedFeature, other: PlacedFeature, source: str | None = None) -> Constraint:
    """The world constraint an against between ``own`` and ``other`` puts on ``own``'s body.

    Raises
    ------
    ValueError
        For features no against joins.
    """
    if not is_curved_against(own.feature, other.feature):
        return Constraint("TPR", _vec(own.axis), source=source)
    contact = contact_of(own, other)
    return Constraint(contact.code, None if contact.normal is None else _vec(contact.normal), _vec(contact.point),
                      source=source, roll=None if contact.roll is None else _vec(contact.roll))
