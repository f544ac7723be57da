"""Shared test settings and helpers.

- hypothesis runs derandomised in CI (``CI`` set), so a failure reproduces.
- :data:`ROOT`, :data:`EXAMPLES` -- the repository and its example assemblies.
- :func:`noisy_numbers`, :func:`assert_same_within_tolerance` -- what a written or
  printed model is checked with wherever one is written (writer, drivers, ``kr run``).

Test modules import the helpers as ``from tests.conftest import ...``.
"""

from __future__ import annotations

import dataclasses
import os
import re
from pathlib import Path

import numpy as np
from hypothesis import settings

from kr.geometry.formatting import rounded
from kr.model.assembly import AssemblyModel

settings.register_profile("ci", derandomize=True, deadline=None, max_examples=100)
settings.register_profile("dev", deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "dev")

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"

#: A number as YAML (or a printed line) writes it: not part of a name such as B1.
NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")


def noisy_numbers(text: str, within: float | None = None) -> list[str]:
    """The numbers in ``text`` that carry noise: :func:`rounded` (``within``) takes more than their last digit off."""
    return [n for n in NUMBER.findall(text) if len(repr(rounded(float(n), within))) < len(repr(float(n))) - 1]


def assert_same_within_tolerance(a: AssemblyModel, b: AssemblyModel) -> None:
    """Two models alike but for poses and motions, which agree within ``a``'s tolerance."""
    tol = a.tolerance
    assert a.tolerance == b.tolerance and a.relations == b.relations and list(a.objects) == list(b.objects)
    for name, obj in a.objects.items():
        other = b.objects[name]
        assert dataclasses.replace(obj, body2parent=other.body2parent) == other, name
        assert np.allclose(a.body2world[name][:3, :3], b.body2world[name][:3, :3], rtol=0, atol=tol.angular), name
        assert np.allclose(a.body2world[name][:3, 3], b.body2world[name][:3, 3], rtol=0, atol=tol.linear), name
    assert [type(t) for t in a.tasks] == [type(t) for t in b.tasks]
    for s, t in zip(a.tasks, b.tasks, strict=True):
        for f in dataclasses.fields(s):
            x, y = getattr(s, f.name), getattr(t, f.name)
            assert np.allclose(x, y, rtol=0, atol=tol.linear) if isinstance(x, np.ndarray) else x == y or not f.compare
