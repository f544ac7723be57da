"""When the subassembly search runs out of its budget, the refusal says it gave up, not that parts are interlocked."""

from __future__ import annotations

import json

import pytest

from kr.model.loader import parse_assembly
from kr.plan import disassembly
from kr.plan.planner import Interlocked, plan
from tests.cli.conftest import run
from tests.kr.plan.test_disassembly import boxed_hooks


def test_a_spent_budget_gives_up(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setattr(disassembly, "MAX_SETS", 0)
    with pytest.raises(Interlocked) as err:
        plan(parse_assembly(boxed_hooks(2), "boxed-hooks.yaml"))
    assert err.value.gave_up
    assert "the search gave up" in str(err.value) and "may not be interlocked" in str(err.value)


def test_a_search_that_tried_every_set_is_sure(monkeypatch: pytest.MonkeyPatch):
    from tests.conftest import ROOT
    with pytest.raises(Interlocked) as err:
        plan(parse_assembly((ROOT / "examples" / "plan" / "hooks-roofed.yaml").read_text(), "hooks-roofed.yaml"))
    assert not err.value.gave_up


def test_the_cli_says_so(monkeypatch: pytest.MonkeyPatch, tmp_path):
    monkeypatch.setattr(disassembly, "MAX_SETS", 0)
    path = tmp_path / "boxed.yaml"
    path.write_text(boxed_hooks(2), encoding="utf-8")
    result = run("plan", str(path))
    assert result.exit_code == 1
    assert result.output.splitlines()[0].startswith(f"{path}: no assembly sequence found: no part can leave, and "
                                                    "none of the subassemblies tried can leave whole (the search "
                                                    "gave up:")
    assert json.loads(run("plan", str(path), "--json").output)["gave_up"] is True
