"""The record of a run: one :class:`Firing` per rule fired, in order.

- :class:`Firing` -- the rule, the facts it matched (pattern order), what it asserted
  and what it retracted; ``str()`` is IF/THEN text naming the facts.
- :func:`render_trace` -- the firings as numbered IF/THEN lines (``kr dof --explain``),
  with a caller's labels for facts (say, the relation a constraint came from).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from rules.memory import Fact

__all__ = ["Firing", "render_trace"]

Label = Callable[[Fact], str]


def _default_label(fact: Fact) -> str:
    return f"{fact} #{fact.tag}"


@dataclass(frozen=True)
class Firing:
    """One rule firing: ``rule`` (its name), ``matched`` (pattern order), ``asserted`` and ``retracted`` facts.

    A modify shows as the retraction of the old fact and the assertion of the new one.
    """

    rule: str
    matched: tuple[Fact, ...]
    asserted: tuple[Fact, ...]
    retracted: tuple[Fact, ...]
    description: str = ""

    def render(self, label: Label = _default_label, *, describe: bool = False) -> str:
        """IF the matched facts THEN the asserted and retracted ones, labelled by ``label``."""
        condition = " AND ".join(label(fact) for fact in self.matched) or "(nothing)"
        effects = [f"assert {label(fact)}" for fact in self.asserted]
        effects += [f"retract {label(fact)}" for fact in self.retracted]
        head = f"{self.rule} ({self.description})" if describe and self.description else self.rule
        return f"{head}: IF {condition} THEN {'; '.join(effects) or 'nothing'}"

    def __str__(self) -> str:
        return self.render()


def render_trace(firings: Sequence[Firing], label: Label = _default_label, *, describe: bool = False) -> str:
    """The firings as numbered IF/THEN lines, one a firing; ``describe`` adds each rule's description.

    Example
    -------
    >>> a = Fact("n", {"v": 1}, 1)
    >>> b = Fact("m", {"v": 2}, 2)
    >>> print(render_trace([Firing("double", (a,), (b,), (a,), "n to m")], describe=True))
    1. double (n to m): IF n(v=1) #1 THEN assert m(v=2) #2; retract n(v=1) #1
    """
    return "\n".join(f"{number}. {firing.render(label, describe=describe)}" for number, firing in enumerate(firings, 1))
