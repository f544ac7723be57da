"""Features of the same frame share one read-only array; a frame given writeable is still copied."""

from __future__ import annotations

import numpy as np
import pytest

from kr.geometry.features import Feature, block_features, frozen_frame
from kr.model.loader import parse_assembly


def test_faces_of_blocks_of_a_size_share_their_frames() -> None:
    a, b, c = block_features("A", (10.0, 10.0, 10.0)), block_features("B", (10.0, 10.0, 10.0)), \
        block_features("C", (10.0, 10.0, 12.0))
    assert a["top"].feature2body is b["top"].feature2body
    assert c["top"].feature2body is not a["top"].feature2body
    assert c["right"].feature2body is a["right"].feature2body  # the same x size: the same face frame
    assert c["top"].feature2body[2, 3] == 6.0 and a["top"].feature2body[2, 3] == 5.0
    assert not a["top"].feature2body.flags.writeable
    assert a["top"].ref == "A.top" and b["top"].ref == "B.top"


def test_a_file_s_equal_features_share_a_frame_and_its_own_are_kept_apart() -> None:
    model = parse_assembly("""assembly: t
objects:
  A: {shape: block, size: [1, 1, 1], features: {H: {kind: hole, at: [0, 0, 0.5], axis: [0, 0, 1], radius: 0.1, depth: 0.2}}}
  B: {shape: block, size: [1, 1, 1], features: {H: {kind: hole, at: [0, 0, 0.5], axis: [0, 0, 1], radius: 0.1, depth: 0.2},
                                                 K: {kind: hole, at: [0, 0, 0.5], axis: [0, 0, 1], xdir: [0, 1, 0], radius: 0.1, depth: 0.2}}}
""")
    ha, hb, kb = model.feature("A.H"), model.feature("B.H"), model.feature("B.K")
    assert ha.feature2body is hb.feature2body and kb.feature2body is not hb.feature2body
    assert kb.feature2body[:3, 0].tolist() == [0.0, 1.0, 0.0]


def test_a_writeable_frame_is_copied_and_a_shared_one_cannot_be_written() -> None:
    m = np.eye(4)
    f = Feature("A", "F", "face", m)
    m[0, 3] = 7.0
    assert f.feature2body[0, 3] == 0.0
    shared = frozen_frame(np.eye(4))
    assert frozen_frame(np.eye(4)) is shared and Feature("A", "G", "face", shared).feature2body is shared
    with pytest.raises(ValueError):
        shared[0, 0] = 2.0
    minus = np.eye(4)
    minus[0, 3] = -0.0
    assert frozen_frame(minus) is not shared  # kept by their bits: -0.0 is not 0.0
