"""A done motion's record (kr run --json, --program): what a robot would be sent, replayable."""

from __future__ import annotations

import numpy as np

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.tasks import Insert
from kr.motion.drivers import run_task

#: A bearing posed with rpy (cos 90 degrees leaves about 6e-17 of rotation in its pose)
#: pushed into a wall's bore: a pure translation of (-20, 0, 0).
BEARING = """\
assembly: bearing
objects:
  WALL:
    shape: block
    size: [10, 60, 60]
    stationary: true
    features: {B: {kind: hole, at: [5, 0, 0], axis: [1, 0, 0], radius: 11, depth: 10}}
  BRG: {shape: cylinder, radius: 11, length: 10, pose: {xyz: [20, 0, 0], rpy: [0, 90, 0]}}
"""


def test_a_translation_after_a_noisy_pose_is_recorded_as_a_translation():
    """The record of a pure translation keeps it, however noisy the body's pose (it was no motion)."""
    kb = KnowledgeBase.from_text(BEARING)
    before = kb.pose("BRG").copy()
    outcome = run_task(kb, Insert("BRG.shaft", "WALL.B", 10.0))
    assert outcome.status == "done", outcome.reason
    (motion,) = outcome.motions
    record = motion.to_json()
    assert record["axis"] is None and record["point"] is None and record["angle"] == 0.0
    assert np.allclose(record["translation"], (-20.0, 0.0, 0.0), atol=1e-9)
    replayed = before.copy()
    replayed[:3, 3] += np.asarray(record["translation"])
    assert np.allclose(replayed, kb.pose("BRG"), atol=1e-9)
