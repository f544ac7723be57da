"""Tests of kr.model.objects for the shapes with curved faces: the sphere and its surface, the
cylinder's side, and the against relations between them as the loader reads and checks them."""

from __future__ import annotations

import numpy as np
import pytest

from kr.errors import LoadError
from kr.model.loader import parse_assembly

HEAD = "assembly: t\nobjects:\n"
TABLE = "  TABLE: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}\n"


def problems(text: str) -> list[str]:
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "f.yaml")
    return str(info.value).splitlines()


def test_a_sphere_has_a_radius_and_its_surface() -> None:
    """A sphere is a shape with a radius; it brings the built-in feature ``surface`` (a curved face)."""
    model = parse_assembly(HEAD + "  BALL: {shape: sphere, radius: 12.5, pose: {xyz: [1, 2, 3]}}\n", "f.yaml")
    ball = model.objects["BALL"]
    assert (ball.shape, ball.radius, ball.length, ball.size) == ("sphere", 12.5, None, None)
    surface = model.feature("BALL.surface")
    assert (surface.kind, surface.surface, surface.radius, surface.builtin) == ("face", "sphere", 12.5, True)
    assert np.allclose(model.placed("BALL.surface").origin, [1, 2, 3])


def test_a_sphere_may_have_extra_features() -> None:
    """A hole drilled in a ball is a feature like any other's."""
    model = parse_assembly(HEAD + "  BALL: {shape: sphere, radius: 5, features: {H: {kind: hole, at: [0, 0, 5], "
                                  "axis: [0, 0, 1], radius: 1, depth: 4}}}\n", "f.yaml")
    assert sorted(model.objects["BALL"].features) == ["H", "surface"]


@pytest.mark.parametrize(("line", "message"), [
    ("  BALL: {shape: sphere}\n", "f.yaml:3:9: missing key 'radius' in object BALL (sphere)"),
    ("  BALL: {shape: sphere, radius: 0}\n", "f.yaml:3:33: expected the radius of BALL to be positive, got 0"),
    ("  BALL: {shape: sphere, radius: 1, length: 2}\n",
     "f.yaml:3:36: unknown key 'length' in object BALL (sphere) (allowed: shape, radius, pose, stationary, features)"),
], ids=["no-radius", "zero-radius", "a-length"])
def test_a_bad_sphere_is_refused_at_its_place(line: str, message: str) -> None:
    """A sphere without a positive radius, or with a cylinder's key, is refused with its place."""
    assert problems(HEAD + line) == [message]


def test_the_curved_againsts_load_and_are_checked() -> None:
    """A roller on the table, a ball on it and a ball on the roller load; a lifted ball is refused by how much."""
    text = (HEAD + TABLE
            + "  ROLLER: {shape: cylinder, radius: 10, length: 60, pose: {xyz: [0, 0, 10], rpy: [0, 90, 0]}}\n"
            + "  BALL: {shape: sphere, radius: 5, pose: {xyz: [50, 20, 5]}}\n"
            + "  TOP: {shape: sphere, radius: 4, pose: {xyz: [0, 0, 24]}}\n"
            + "relations:\n  - against: [ROLLER.side, TABLE.top]\n  - against: [TABLE.top, BALL.surface]\n"
            + "  - against: [TOP.surface, ROLLER.side]\n")
    model = parse_assembly(text, "f.yaml")
    assert [r.kind for r in model.relations] == ["against"] * 3
    lifted = text.replace("xyz: [50, 20, 5]", "xyz: [50, 20, 5.5]")
    assert problems(lifted)[0] == ("f.yaml:9:5: TABLE.top against BALL.surface: sphere and plane are 0.5 apart "
                                   "(must touch at a point)")
