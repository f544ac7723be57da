"""kr's public map: every name it lists resolves, lazily, and its example runs."""

from __future__ import annotations

import doctest
import subprocess
import sys

import pytest

import kr
from tests.conftest import ROOT


@pytest.mark.parametrize("name", kr.__all__)
def test_every_public_name_resolves(name):
    """Each name of the map is found in the module it names."""
    assert getattr(kr, name) is not None


def test_unknown_name_is_an_attribute_error():
    """A name outside the map is an AttributeError, as for any module."""
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        kr.nothing  # noqa: B018


def test_import_kr_loads_no_subpackage():
    """``import kr`` alone imports none of its subpackages (a one-line query pays only for what it uses)."""
    code = "import sys, kr; print(sorted(m for m in sys.modules if m.startswith('kr.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]"


def test_the_docstring_example_runs(monkeypatch):
    """The example in kr's docstring works as written, from the repository root."""
    monkeypatch.chdir(ROOT)
    result = doctest.testmod(kr, verbose=False)
    assert result.attempted == 5
    assert result.failed == 0
