"""The contact graph expanded to a tree from one body (paper 8.2, Fig. 18).

The cooperative search treats the contact graph as a tree: each node of the tree is a
simple path from the target, so a body reachable along several paths appears once per
path. Attached groups are single nodes; a stationary group is a leaf, because the
search along a path ends there.

- :class:`TreeNode` -- one node of the expansion, with lazily generated children.
- :func:`contact_tree` -- the root node for a target body.
- :func:`walk` -- every node depth first (the order :func:`render_tree` prints).
- :func:`breadth_first` -- every node level by level; the first appearances of the
  groups in this walk are the ranks of :mod:`kr.search.cooperative`.
- :func:`render_tree` -- the tree as indented text, as ``kr tree`` prints it.

Children are made when asked for and nothing is kept, so a tree over a large graph
costs only what is looked at; a ``max_depth`` bounds it, and nodes cut by that bound
say so (:attr:`TreeNode.is_cut`).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import networkx as nx

from kr.search.groups import BodyName, Group, GroupIndex, check_body, check_bound, group_label

__all__ = ["TreeNode", "contact_tree", "walk", "breadth_first", "render_tree"]

CUT_MARKER = "..."
STATIONARY_MARK = " (stationary)"


@dataclass(frozen=True)
class TreeNode:
    """A simple path from the target's group, named by its last group.

    ``path`` runs from the root's group to this node's group, both included.
    """

    path: tuple[Group, ...]
    stationary: bool
    max_depth: int | None
    index: GroupIndex = field(repr=False, compare=False)

    @property
    def group(self) -> Group:
        """The attached group this node stands for."""
        return self.path[-1]

    @property
    def label(self) -> str:
        """The group's printed name, ``B3+B4``."""
        return group_label(self.group)

    @property
    def depth(self) -> int:
        """Number of contacts from the root: 0 for the root."""
        return len(self.path) - 1

    def _extensions(self) -> Iterator[Group]:
        if self.stationary:
            return
        on_path = set(self.path)
        for group in self.index.neighbours(self.group):
            if group not in on_path:
                yield group

    def children(self) -> Iterator[TreeNode]:
        """The paths one contact longer, in neighbour name order; none past ``max_depth``."""
        if self.max_depth is not None and self.depth >= self.max_depth:
            return
        for group in self._extensions():
            yield TreeNode(
                self.path + (group,),
                self.index.is_stationary(group),
                self.max_depth,
                self.index,
            )

    @property
    def is_cut(self) -> bool:
        """Whether ``max_depth`` hides children this node would otherwise have."""
        return (
            self.max_depth is not None
            and self.depth >= self.max_depth
            and next(self._extensions(), None) is not None
        )


def contact_tree(
    graph: nx.Graph,
    body: BodyName,
    stationary: Iterable[BodyName] = (),
    max_depth: int | None = None,
) -> TreeNode:
    """The root of the graph-to-tree expansion of ``graph`` from ``body``'s group.

    Parameters
    ----------
    graph : nx.Graph or nx.MultiGraph
        The contact graph, edges carrying ``kind``.
    body : str
        The body at the root.
    stationary : iterable of str
        Bodies that never move; their groups are leaves.
    max_depth : int >= 0, optional
        Deepest level generated (the root is level 0).

    Raises
    ------
    UnknownBodyError
        If ``body`` or a stationary body is not in the graph.
    BoundError
        If ``max_depth`` is out of range.
    """
    check_bound(max_depth, "max_depth", 0)
    index = GroupIndex(graph, stationary)
    check_body(graph, body)
    root = index.group_of(body)
    return TreeNode((root,), index.is_stationary(root), max_depth, index)


def walk(root: TreeNode) -> Iterator[TreeNode]:
    """Every node of the tree, depth first, children in order (no recursion limit)."""
    stack = [iter((root,))]
    while stack:
        node = next(stack[-1], None)
        if node is None:
            stack.pop()
            continue
        yield node
        stack.append(node.children())


def breadth_first(root: TreeNode) -> Iterator[TreeNode]:
    """Every node of the tree, level by level, children in order."""
    todo = deque([root])
    while todo:
        node = todo.popleft()
        yield node
        todo.extend(node.children())


def _line(node: TreeNode) -> str:
    return node.label + (STATIONARY_MARK if node.stationary else "")


def render_tree(root: TreeNode) -> str:
    """The tree as indented text in the style of ``tree(1)``, one node per line.

    A stationary node is marked ``(stationary)``; a node cut by the depth bound gets
    one child line ``...``. The text ends with a newline.

    Example
    -------
    >>> g = nx.Graph()
    >>> g.add_edges_from([("B1", "B2"), ("B1", "B3"), ("B2", "B3")], kind="against")
    >>> print(render_tree(contact_tree(g, "B1", stationary={"B3"})), end="")
    B1
    ├── B2
    │   └── B3 (stationary)
    └── B3 (stationary)
    """
    lines = [_line(root)]
    if root.is_cut:
        lines.append("└── " + CUT_MARKER)
    # Each frame: the prefix of its children's lines, and the children with one lookahead.
    stack: list[tuple[str, Iterator[TreeNode], TreeNode | None]] = []
    children = root.children()
    stack.append(("", children, next(children, None)))
    while stack:
        prefix, children, node = stack.pop()
        if node is None:
            continue
        following = next(children, None)
        stack.append((prefix, children, following))
        last = following is None
        lines.append(prefix + ("└── " if last else "├── ") + _line(node))
        inner = prefix + ("    " if last else "│   ")
        if node.is_cut:
            lines.append(inner + "└── " + CUT_MARKER)
        grandchildren = node.children()
        stack.append((inner, grandchildren, next(grandchildren, None)))
    return "\n".join(lines) + "\n"
