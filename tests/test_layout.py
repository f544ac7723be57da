"""The layers of the code base: each package imports only the layers below it, with no cycle.

The order is the architecture (README, "Architecture"): ``frames``, ``rules`` and
``marked_yaml`` know nothing of robots; inside ``kr`` the subpackages build on each other
in one direction; only ``cli`` sees everything. Imports are read with :mod:`ast`, so a
violation is found whether or not the import runs.
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

from tests.conftest import ROOT

#: Each layer and the layers it may import (besides itself).
ALLOWED: dict[str, set[str]] = {
    "marked_yaml": set(),
    "frames": {"marked_yaml"},
    "rules": {"marked_yaml"},
    "kr.errors": set(),
    "kr.geometry": {"kr.errors"},
    "kr.dof": {"kr.errors", "kr.geometry", "rules", "marked_yaml"},
    "kr.model": {"kr.errors", "kr.geometry", "marked_yaml"},
    "kr.search": {"kr.errors"},
    "kr.kb": {"kr.errors", "kr.geometry", "kr.dof", "kr.model", "kr.search", "frames", "rules", "marked_yaml"},
    "kr.motion": {"kr.errors", "kr.geometry", "kr.dof", "kr.model", "kr.search", "kr.kb", "frames"},
    "kr.solve": {"kr.errors", "kr.geometry", "kr.dof", "kr.model", "kr.search", "kr.kb", "kr.motion", "frames"},
    "kr.plan": {"kr.errors", "kr.geometry", "kr.model", "kr.kb", "kr.motion", "kr.solve"},
    "kr.io": {"kr.errors", "kr.geometry", "kr.dof", "kr.model", "kr.search", "kr.kb", "frames"},
    "kr": set(),  # the lazy public map imports nothing eagerly
}
PACKAGES = ("marked_yaml", "frames", "rules", "kr", "cli")


def layer_of(module: str) -> str | None:
    """The layer a dotted module name belongs to (the longest key of ALLOWED that prefixes it)."""
    best = None
    for layer in ALLOWED:
        if module == layer or module.startswith(layer + "."):
            if best is None or len(layer) > len(best):
                best = layer
    if best is None and module.split(".")[0] == "cli":
        return "cli"
    return best


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(path: Path) -> set[str]:
    """The project modules a source file imports at run time, at any depth of the file.

    Imports under ``if TYPE_CHECKING:`` are for the type checker only and do not count.
    """
    found = set()
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            node.body = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module)
            found.update(f"{node.module}.{alias.name}" for alias in node.names)
    return {name for name in found if name.split(".")[0] in PACKAGES}


SOURCES = sorted(p for package in PACKAGES for p in (ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=[str(p.relative_to(ROOT)) for p in SOURCES])
def test_imports_only_lower_layers(path):
    """A module imports its own layer and the layers listed below it in ALLOWED, nothing above."""
    layer = layer_of(module_name(path))
    assert layer is not None, f"{path} belongs to no layer: add its package to ALLOWED"
    if layer == "cli":
        return
    wrong = sorted(name for name in imports_of(path)
                   if (target := layer_of(name)) not in (layer, None) and target not in ALLOWED[layer]
                   and not (target == "kr" and name == "kr"))
    assert not wrong, f"{module_name(path)} ({layer}) imports {wrong}"


def test_no_module_import_cycle():
    """No cycle among the project's modules (a cycle makes import order matter)."""
    graph = nx.DiGraph()
    names = {module_name(p): p for p in SOURCES}
    for name, path in names.items():
        graph.add_node(name)
        for target in imports_of(path):
            while target not in names and "." in target:
                target = target.rsplit(".", 1)[0]
            if target in names and target != name and not names[target].name == "__init__.py":
                graph.add_edge(name, target)
    cycles = list(nx.simple_cycles(graph))
    assert not cycles, f"import cycles: {cycles[:3]}"
