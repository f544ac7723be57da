"""What kr plan says of a stuck unit: one wording (stuck_text), which the refusal's lines use, and which
kr.plan.disassembly may use for its exception's message (report imports nothing of the search at run time)."""

from __future__ import annotations

import json
import subprocess
import sys

from kr.plan.disassembly import Interlocked, Stuck
from kr.plan.report import interlock_lines, stuck_text
from tests.conftest import ROOT

UP, DOWN = (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)


def test_a_blocked_unit():
    stuck = Stuck("RING", ((UP, (("SHAFT", "COLLAR2"),)), (DOWN, (("SHAFT", "COLLAR1"),))), ())
    assert stuck_text(stuck) == "RING: blocked +z by SHAFT (COLLAR2); -z by SHAFT (COLLAR1)"


def test_a_unit_blocked_by_a_body_of_its_own_name_and_by_nothing():
    stuck = Stuck("B", ((UP, (("LID", "LID"), ("BOX", "WALL"))), (DOWN, ())), ())
    assert stuck_text(stuck) == "B: blocked +z by LID, BOX (WALL); -z by nothing"


def test_a_unit_with_no_way_out():
    assert stuck_text(Stuck("BLOCK", (), ("FRAME", "PIN"))) == \
        "BLOCK: no way out: its relations with FRAME, PIN admit no common direction"


def test_the_refusal_lines_are_the_stuck_texts_marked():
    ring = Stuck("RING", ((UP, (("SHAFT", "COLLAR2"),)),), ())
    behind = Stuck("CAP", ((UP, (("RING", "RING"),)),), ())
    err = Interlocked("no part or subassembly can leave", (ring, behind), ("RING",))
    assert interlock_lines(err, "f.yaml") == [
        "f.yaml: no assembly sequence: RING interlocked", f" * {stuck_text(ring)}", f"   {stuck_text(behind)}"]


def test_report_imports_nothing_of_the_search():
    """So kr.plan.disassembly may import it (no import cycle)."""
    code = "import json, sys, kr.plan.report; print(json.dumps([m for m in sys.modules if m.startswith('kr.plan.')]))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    loaded = json.loads(out)
    assert not {"kr.plan.disassembly", "kr.plan.planner", "kr.plan.program"} & set(loaded), loaded
