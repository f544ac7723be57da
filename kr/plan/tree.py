"""The assembly tree of a plan: which subassemblies can be built apart and then joined.

- :class:`Node` -- a part (a leaf: one unit) or a join (a step and what it joins).
- :func:`assembly_tree` -- the tree of a list of steps.
- :func:`render` -- the tree as indented text.

How: in building order, each step joins its piece with every component (a set of
units built so far, connected by the relations made) that its relations reach; the
component holding the base is the product so far. Two components a step joins that
are both more than one part were built apart from each other: work that can be done in
parallel. A step's ordering with respect to the others in another component is free.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from kr.plan.program import Step

__all__ = ["Node", "assembly_tree", "render"]


@dataclass
class Node:
    """A leaf (``unit`` set, ``step`` the step that brings it, 0 for the base) or a join of ``children`` by ``step``."""

    label: str
    step: int
    children: list[Node] = field(default_factory=list)

    @property
    def size(self) -> int:
        return 1 if not self.children else sum(c.size for c in self.children)

    @property
    def depth(self) -> int:
        return 0 if not self.children else 1 + max(c.depth for c in self.children)

    def walk(self) -> Iterable[Node]:
        yield self
        for c in self.children:
            yield from c.walk()


def assembly_tree(steps: Sequence[Step], base: Sequence[str], unit_of: dict[str, str]) -> Node:
    """The tree: leaves the base units and each step's piece, joins the steps (see the module)."""
    component: dict[str, Node] = {}
    for u in base:
        component[u] = Node(u, 0)
    members: dict[int, set[str]] = {id(n): {u} for u, n in component.items()}
    for step in steps:
        # The subassembly it brings (built beforehand), and what its relations reach.
        reached = [u for u in step.piece if u in component]
        reached += [unit_of[obj] for rel in step.makes for obj in rel.objects if unit_of[obj] not in step.piece]
        joined: list[Node] = []
        for u in reached:
            if u not in component:
                component[u] = Node(u, 0)  # a subassembly's own base: where its building starts
                members[id(component[u])] = {u}
            if all(component[u] is not n for n in joined):
                joined.append(component[u])
        new = [u for u in step.piece if u not in component]
        leaf = [Node(" + ".join(new), step.number)] if new else []
        node = Node(f"step {step.number}", step.number, [*joined, *leaf]) if joined else leaf[0]
        united = set(step.piece).union(*(members.pop(id(n)) for n in joined))
        members[id(node)] = united
        for u in united:
            component[u] = node
    roots = list({id(n): n for n in component.values()}.values())
    if len(roots) == 1:
        return roots[0]
    return Node("product", 0, sorted(roots, key=lambda n: n.step))


def parallel_joins(root: Node) -> int:
    """How many joins bring together two or more components of more than one part each."""
    return sum(1 for n in root.walk() if sum(1 for c in n.children if c.children) >= 2)


def render(root: Node) -> str:
    """Indented text, a join above what it joins."""
    lines: list[str] = []

    def visit(node: Node, depth: int) -> None:
        lines.append("  " * depth + node.label)
        for c in node.children:
            visit(c, depth + 1)

    visit(root, 0)
    return "\n".join(lines)
