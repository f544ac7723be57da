"""The assembly tree of a plan: lines of steps, and the subassemblies built apart and joined to them.

- :class:`Line` -- something built: it starts from one unit (or several in place together:
  the base), and each of its ``adds`` joins to it, at one step, a part or a subassembly
  (itself a line) built apart.
- :func:`assembly_tree` -- the tree of a list of steps: the product's line.
- :func:`render` -- the tree as indented text; :func:`tree_json` as data.

How: in building order, each step joins its piece to every component (the units built
so far, connected by the relations made) that its relations reach; the component holding
the base (every stationary unit, one line started from them all, touching or not: they
are in place together) is the product's line; the others it joins are subassemblies,
built apart: work that can be done in parallel (a part that touched nothing built when
it was placed is joined too, but is no subassembly). A tower is one line of many steps, not a tree many
levels deep; the depth is how deeply subassemblies nest.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # kr.plan.report, which kr.plan.disassembly calls, imports this module: no cycle at run time
    from kr.plan.program import Step

__all__ = ["Line", "Add", "assembly_tree", "render", "tree_json"]


@dataclass
class Add:
    """Step ``step`` adds ``units`` (the piece's units not built before) and the lines ``joins`` built apart."""

    step: int
    units: tuple[str, ...]
    joins: list[Line] = field(default_factory=list)


@dataclass
class Line:
    """Built from ``start`` (a unit, placed at step ``step``; 0 for a base) by ``adds``, in order.

    ``start`` names units joined by `` + `` when it is several: the base's stationary units,
    or parts placed at one step touching nothing built."""

    start: str
    step: int = 0
    adds: list[Add] = field(default_factory=list)

    def lines(self) -> Iterator[tuple[Line, int]]:
        """This line and every subassembly's line inside it, with how deeply each is nested (0: this one)."""
        stack = [(self, 0)]
        while stack:
            line, depth = stack.pop()
            yield line, depth
            stack.extend((j, depth + 1) for add in reversed(line.adds) for j in reversed(add.joins) if j.adds)

    @property
    def depth(self) -> int:
        """How deeply subassemblies nest: 0 when everything is added to one line."""
        return max(depth for _, depth in self.lines())

    @property
    def parallel(self) -> int:
        """How many subassemblies (lines of more than one part) are built apart and joined."""
        return sum(1 for line, _ in self.lines() for add in line.adds for j in add.joins if j.adds)



def assembly_tree(steps: Sequence[Step], base: Sequence[str], unit_of: dict[str, str]) -> Line:
    """The product's line (see the module); without a base, the line of the first step's piece."""
    # The base is one line, whatever its number of stationary units: they are in place together.
    product = Line(" + ".join(base)) if base else None
    component: dict[str, Line] = {u: product for u in base} if product is not None else {}
    members: dict[int, list[str]] = {id(product): list(base)} if product is not None else {}
    for step in steps:
        reached = [u for u in step.piece if u in component]  # a subassembly built beforehand
        reached += [unit_of[o] for rel in step.makes for o in rel.objects if unit_of[o] not in step.piece]
        joined: list[Line] = []
        for u in reached:
            if u not in component:
                component[u] = Line(u)  # a subassembly's own base: where it starts
                members[id(component[u])] = [u]
            if all(component[u] is not line for line in joined):
                joined.append(component[u])
        new = tuple(u for u in step.piece if u not in component)
        if not joined:
            main = Line(" + ".join(new), step.number)  # touching nothing built: a line of its own
            members[id(main)] = list(new)
        else:
            # The product's line if it is among them, else the one holding the most.
            main = next((line for line in joined if line is product),
                        max(joined, key=lambda line: len(members[id(line)])))
            main.adds.append(Add(step.number, new, [line for line in joined if line is not main]))
            for line in joined:
                if line is not main:
                    members[id(main)].extend(members.pop(id(line)))
            members[id(main)].extend(new)
        for u in members[id(main)]:
            component[u] = main
    lines = list({id(line): line for line in component.values()}.values())
    if product is None:
        product = lines[0] if lines else Line("nothing")
    # Parts that touch nothing the product holds are lines of their own, built beside it.
    others = [line for line in lines if line is not product]
    if others:
        product.adds.append(Add(0, (), others))
    return product


def render(root: Line) -> str:
    """Indented text: each line's start, then its adds, a subassembly's line under the step joining it."""
    out: list[str] = []
    stack: list[tuple[str, int, Line | Add]] = [("", 0, root)]
    while stack:
        prefix, indent, item = stack.pop()
        pad = "  " * indent
        if isinstance(item, Line):
            out.append(f"{pad}{prefix}{item.start}" + (f" (step {item.step})" if item.step else ""))
            stack.extend(("", indent + 1, add) for add in reversed(item.adds))
        else:
            head = f"{item.step}. + " if item.step else "beside it: "
            parts = [j for j in item.joins if not j.adds]
            lines = [j for j in item.joins if j.adds]
            text = " + ".join(item.units)
            if parts:
                named = ", ".join(f"{j.start} (placed at step {j.step})" if j.step else j.start for j in parts)
                text = f"{text}, joining {named}" if text else named
            if lines:
                which = "the subassembly below" if len(lines) == 1 else f"the {len(lines)} subassemblies below"
                text = f"{text} and {which}" if text else which
            out.append(f"{pad}{head}{text}".rstrip())
            stack.extend(("", indent + 2, j) for j in reversed(lines))
    return "\n".join(out)


def tree_json(root: Line) -> dict[str, Any]:
    """The tree as data: ``{"start", "step", "adds": [{"step", "units", "joins": [line, ...]}]}``."""
    def shallow(line: Line) -> dict[str, Any]:
        return {"start": line.start, "step": line.step, "adds": []}

    top = shallow(root)
    stack: list[tuple[Line, dict[str, Any]]] = [(root, top)]
    while stack:
        line, data = stack.pop()
        for add in line.adds:
            joins = []
            for j in add.joins:
                child = shallow(j)
                joins.append(child)
                stack.append((j, child))
            data["adds"].append({"step": add.step, "units": list(add.units), "joins": joins})
    return top
