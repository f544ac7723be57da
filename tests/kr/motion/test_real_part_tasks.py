"""Real parts: a nut started on its thread by insert with a pitch, screwed and seated; a gear drawn off its key."""

from __future__ import annotations

import pytest

from kr.errors import LoadError
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.tasks import Insert
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from tests.conftest import EXAMPLES


def nut_apart() -> str:
    """The bolted joint of examples/bolted-joint-nut.yaml with the nut off the bolt, 20 below its tip."""
    text = (EXAMPLES / "bolted-joint-nut.yaml").read_text(encoding="utf-8")
    text = text.replace("pose: {xyz: [0, 0, -12.125]}", "pose: {xyz: [0, 0, -45]}")
    text = text.replace("  - thread: {shaft: SHANK.shaft, hole: NUT.thread, pitch: 1.25}\n", "")
    return text[: text.index("tasks:")] + (
        "tasks:\n"
        "  - insert: {shaft: SHANK.shaft, hole: NUT.thread, depth: 3, moving: hole, pitch: 1.25}\n"
        "  - screw: {shaft: SHANK.shaft, hole: NUT.thread, turns: 2, moving: hole}\n"
        "  - establish-against: [NUT.top, BASE.bottom]\n")


def test_the_nut_goes_on_its_thread_then_is_screwed_and_seated():
    """Put on (a thread of pitch 1.25), two turns (720 deg, 2.5 up), seated by the turns the gap takes."""
    model = parse_assembly(nut_apart(), "onto.yaml")
    kb = KnowledgeBase(model)
    z0 = kb.pose("NUT")[2, 3]
    put_on = run_task(kb, model.tasks[0])
    assert put_on.status == "done", put_on.reason
    (thread,) = [r for r in kb.relations() if r.startswith("thread:")]
    assert kb.net.get1(thread, "pitch") == 1.25
    assert kb.dof("NUT").result.code == "HEL"
    after_insert = kb.pose("NUT")[2, 3]
    assert after_insert - z0 == pytest.approx(19.0)
    screwed = run_task(kb, model.tasks[1], 1)
    assert screwed.status == "done", screwed.reason
    assert kb.pose("NUT")[2, 3] - after_insert == pytest.approx(2.5)
    assert screwed.motions[0].to_json()["turns"] == pytest.approx(2.0)
    seated = run_task(kb, model.tasks[2], 2)
    assert seated.status == "done", seated.reason
    gap = 14.5  # from the screwed nut's top to the base's bottom, worked out from the poses
    assert seated.motions[0].to_json()["turns"] == pytest.approx(gap / 1.25)
    assert all(kb.relation_misses(r) == [] for r in kb.relations())


def test_a_pitch_is_read_checked_and_written_back():
    """insert's pitch: positive, on circular profiles only, and saved as given."""
    model = parse_assembly(nut_apart(), "onto.yaml")
    assert model.tasks[0] == Insert("SHANK.shaft", "NUT.thread", 3.0, "hole", 1.25)
    assert "pitch: 1.25" in dump_assembly(model)
    bad = nut_apart().replace("moving: hole, pitch: 1.25}", "moving: hole, pitch: -1}")
    with pytest.raises(LoadError, match=r"onto.yaml:\d+:\d+: expected the thread's pitch to be positive"):
        parse_assembly(bad, "onto.yaml")


GEAR_ON_KEY = """\
assembly: geared
objects:
  SHAFT:
    shape: cylinder
    radius: 6
    length: 60
    stationary: true
    features:
      SEAT: {kind: hole, at: [0, 6, 0], axis: [0, 1, 0], xdir: [1, 0, 0], profile: {rect: [4, 12]}, depth: 2}
  KEY:
    shape: block
    size: [4, 4, 12]
    pose: {xyz: [0, 6, 0]}
    features:
      K: {kind: shaft, at: [0, 0, -6], axis: [0, 0, -1], profile: {rect: [4, 4]}, length: 12}
  GEAR:
    shape: cylinder
    radius: 20
    length: 10
    features:
      BORE: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 6, depth: 10, through: true}
      KEYWAY: {kind: hole, at: [0, 6, 5], axis: [0, 0, 1], profile: {rect: [4, 4]}, depth: 10, through: true}
relations:
  - attached: [KEY, SHAFT]
  - fit: {shaft: SHAFT.shaft, hole: GEAR.BORE}
  - fit: {shaft: KEY.K, hole: GEAR.KEYWAY}
tasks:
  - break: [SHAFT.shaft, GEAR.BORE]
  - break: [KEY.K, GEAR.KEYWAY]
  - move: {object: GEAR, by: {xyz: [0, 0, -40]}}
"""


def test_a_gear_is_drawn_off_its_shaft_and_key_once_its_fits_are_broken():
    """With the fits broken, the gear slides off along the shaft: its bore and keyway are cut out."""
    model = parse_assembly(GEAR_ON_KEY, "geared.yaml")
    kb = KnowledgeBase(model)
    for index, task in enumerate(model.tasks):
        outcome = run_task(kb, task, index)
        assert outcome.status == "done", outcome.reason
    assert kb.pose("GEAR")[2, 3] == pytest.approx(-40.0)


def test_the_gear_drawn_sideways_hits_the_shaft():
    """Drawn across the shaft instead, the gear's bore does not clear it: refused, nothing moved."""
    text = GEAR_ON_KEY.replace("by: {xyz: [0, 0, -40]}", "by: {xyz: [40, 0, 0]}")
    model = parse_assembly(text, "geared.yaml")
    kb = KnowledgeBase(model)
    for index, task in enumerate(model.tasks[:2]):
        assert run_task(kb, task, index).status == "done"
    before = kb.pose("GEAR").copy()
    outcome = run_task(kb, model.tasks[2], 2)
    assert outcome.status == "refused" and "interpenetrate" in (outcome.reason or "")
    assert (kb.pose("GEAR") == before).all()
