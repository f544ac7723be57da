"""Tests of kr.model.numbers through the loader: every number field takes its range, and only it."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.errors import LoadError
from kr.model.loader import parse_assembly
from kr.model.numbers import (
    ANGLE,
    ANGULAR_TOLERANCE,
    COORDINATE,
    DIRECTION,
    GAP,
    LENGTH,
    LINEAR_TOLERANCE,
    MATRIX_ENTRY,
    NAME_LENGTH,
    ROTATION,
    TURNS,
    Range,
)
from kr.model.readers import Reader, got

_BLOCK = "  A: {shape: block, size: [10, 10, 10]}\n"
_FIT = ("  S: {shape: cylinder, radius: 2, length: 10, pose: {xyz: [0, 0, 7]}}\n"
        "  H:\n"
        "    shape: block\n"
        "    size: [10, 10, 10]\n"
        "    features:\n"
        "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, through: true}\n")

#: Each number field: a file with V where the number goes (one line holds it), and the field's range.
FIELDS = {
    "block size": ("objects:\n  A: {shape: block, size: [V, 10, 10]}\n", LENGTH),
    "cylinder radius": ("objects:\n  C: {shape: cylinder, radius: V, length: 1}\n", LENGTH),
    "cylinder length": ("objects:\n  C: {shape: cylinder, radius: 1, length: V}\n", LENGTH),
    "face extent": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                    "      F: {kind: face, at: [0, 0, 0], normal: [0, 0, 1], extent: [V, 1]}\n", LENGTH),
    "face radius": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                    "      F: {kind: face, at: [0, 0, 0], normal: [0, 0, 1], radius: V}\n", LENGTH),
    "hole depth": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                   "      h: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], radius: 1, depth: V}\n", LENGTH),
    "profile rect": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                     "      h: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], profile: {rect: [1, V]}, depth: 1}\n",
                     LENGTH),
    "shaft length": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                     "      s: {kind: shaft, at: [0, 0, 0], axis: [0, 0, 1], radius: 1, length: V}\n", LENGTH),
    "feature at": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                   "      s: {kind: shaft, at: [0, V, 0], axis: [0, 0, 1], radius: 1, length: 1}\n", COORDINATE),
    "feature axis": ("objects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n"
                     "      s: {kind: shaft, at: [0, 0, 0], axis: [0, 1, V], radius: 1, length: 1}\n", DIRECTION),
    "pose xyz": ("objects:\n  A: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 0, V]}}\n", COORDINATE),
    "pose rpy": ("objects:\n  A: {shape: block, size: [1, 1, 1], pose: {rpy: [0, 0, V]}}\n", ANGLE),
    "pose matrix": ("objects:\n  A: {shape: block, size: [1, 1, 1], pose: {matrix: "
                    "[[1, 0, 0, V], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n", MATRIX_ENTRY),
    "file clearance": ("clearance: V\nobjects:\n" + _BLOCK, GAP),
    "fit clearance": ("objects:\n" + _FIT + "relations:\n  - fit: {shaft: S.shaft, hole: H.h, clearance: V}\n", GAP),
    "thread pitch": ("objects:\n" + _FIT + "relations:\n  - thread: {shaft: S.shaft, hole: H.h, pitch: V}\n", LENGTH),
    "move by xyz": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, by: {xyz: [V, 0, 0]}}\n", COORDINATE),
    "move to xyz": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, to: {xyz: [V, 0, 0]}}\n", COORDINATE),
    "move to rpy": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, to: {rpy: [V, 0, 0]}}\n", ANGLE),
    "rotate angle": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, by: {rotate: {axis: [0, 0, 1], "
                     "angle: V}}}\n", ROTATION),
    "rotate axis": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, by: {rotate: {axis: [0, 1, V], "
                    "angle: 90}}}\n", DIRECTION),
    "rotate about": ("objects:\n" + _BLOCK + "tasks:\n  - move: {object: A, by: {rotate: {axis: [0, 0, 1], "
                     "angle: 90, about: [V, 0, 0]}}}\n", COORDINATE),
    "insert depth": ("objects:\n" + _FIT + "tasks:\n  - insert: {shaft: S.shaft, hole: H.h, depth: V}\n", GAP),
    "insert pitch": ("objects:\n" + _FIT + "tasks:\n  - insert: {shaft: S.shaft, hole: H.h, pitch: V}\n", LENGTH),
    "screw turns": ("objects:\n" + _FIT + "tasks:\n  - screw: {shaft: S.shaft, hole: H.h, turns: V}\n", TURNS),
    "tolerance linear": ("tolerance: {linear: V}\nobjects:\n" + _BLOCK, LINEAR_TOLERANCE),
    "tolerance angular": ("tolerance: {angular: V}\nobjects:\n" + _BLOCK, ANGULAR_TOLERANCE),
}


def _file(field: str, value: str) -> str:
    return "assembly: t\n" + FIELDS[field][0].replace("V", value)


def _problems(text: str) -> list[str]:
    try:
        parse_assembly(text, "f.yaml")
    except LoadError as err:
        return [str(p) for p in err.problems]
    return []


def _outside(allowed: Range) -> list[str]:
    """Numbers just outside ``allowed``, as YAML writes them, that are not caught as 'positive' or 'at least 0'."""
    out = [repr(allowed.most * 1.000001), repr(-allowed.most * 1.000001) if allowed.least < 0 else "1e308"]
    if allowed.least > 0:
        out.append(repr(allowed.least * 0.999))
    return out


@pytest.mark.parametrize("field", FIELDS)
def test_the_bounds_are_allowed(field):
    """A field's least and most values load."""
    allowed = FIELDS[field][1]
    for value in (allowed.least, allowed.most):
        assert _problems(_file(field, repr(float(value)))) == [], (field, value)


@pytest.mark.parametrize("field", FIELDS)
def test_beyond_the_bounds_is_refused_where_written(field):
    """A value past either bound is one problem, on the value's line, naming the field's range."""
    allowed = FIELDS[field][1]
    for value in _outside(allowed):
        text = _file(field, value)
        line = next(i for i, row in enumerate(text.splitlines(), 1) if value in row)
        found = _problems(text)
        assert len(found) == 1 and found[0].startswith(f"f.yaml:{line}:"), (value, found)
        assert f"to be {allowed.text}, got " in found[0], found


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("value", ["18446744073709551616", "-" + "9" * 400, ".nan", ".inf", "-.inf", "'1e999'"],
                         ids=["2**64", "400-digits", "nan", "inf", "-inf", "1e999"])
def test_big_integers_and_non_finite_numbers_are_refused(field, value):
    """An integer beyond a float, NaN and the infinities are one placed problem each, never a crash."""
    found = _problems(_file(field, value))
    assert len(found) == 1 and found[0].startswith("f.yaml:"), found
    assert len(found[0]) < 300, found


def test_the_messages():
    """Out of range names the range; at or below 0 says positive; below 0 for a gap says at least 0."""
    assert _problems(_file("block size", "18446744073709551616")) == [
        "f.yaml:3:28: expected the size of A[0] to be a length from 1e-9 to 1e9, got 18446744073709551616"]
    assert _problems(_file("block size", "1e-320")) == [
        "f.yaml:3:28: expected the size of A[0] to be a length from 1e-9 to 1e9, got 1e-320"]
    assert _problems(_file("block size", "0")) == ["f.yaml:3:28: expected the size of A[0] to be positive, got 0"]
    assert _problems(_file("file clearance", "-1")) == ["f.yaml:2:12: expected the clearance to be at least 0, got -1"]
    assert _problems(_file("move by xyz", "1e308")) == [
        "f.yaml:5:34: expected the motion ('by') xyz[0] to be a coordinate from -1e9 to 1e9, got 1e+308"]
    assert _problems(_file("rotate angle", "1e9")) == [
        "f.yaml:5:61: expected the rotation angle (degrees) to be an angle from -36000 to 36000 degrees (100 turns), "
        "got 1000000000"]
    assert _problems(_file("block size", "9" * 400))[0].endswith(", got " + "9" * 60 + "…(400 digits)")


@pytest.mark.parametrize("allowed", [LENGTH, GAP, COORDINATE, ANGLE, ROTATION, TURNS, LINEAR_TOLERANCE,
                                     ANGULAR_TOLERANCE], ids=lambda r: r.text)
@given(value=st.one_of(st.integers(), st.integers(min_value=-(2**2000), max_value=2**2000),
                       st.floats(allow_nan=True, allow_infinity=True)))
def test_a_number_is_read_within_its_range_or_refused(allowed, value):
    """Whatever number a file holds, the reader returns it within the range, or records one problem: never raises."""
    reader = Reader("f.yaml")
    read = reader.number(value, None, "x", allowed)
    if read is None:
        assert len(reader.problems) == 1
    else:
        assert not reader.problems and math.isfinite(read) and allowed.least <= read <= allowed.most


class TestNames:
    """Names are at most NAME_LENGTH characters; a long one is refused with an excerpt, not whole."""

    def test_longest_name_loads(self):
        """A name of NAME_LENGTH characters is a name."""
        name = "N" * NAME_LENGTH
        model = parse_assembly(f"assembly: t\nobjects:\n  {name}: {{shape: block, size: [1, 1, 1]}}\n")
        assert name in model.objects

    def test_longer_name_is_refused(self):
        """One more character is refused, the name cut short in the message."""
        name = "N" * (NAME_LENGTH + 1)
        assert _problems(f"assembly: t\nobjects:\n  {name}: {{shape: block, size: [1, 1, 1]}}\n") == [
            f"f.yaml:3:3: expected an object name of at most {NAME_LENGTH} characters, "
            f"got the string '{'N' * 60}…' ({NAME_LENGTH + 1} characters)"]


class TestLongValues:
    """A long wrong value is quoted by its start, an ellipsis and its length, wherever it stands."""

    @pytest.mark.parametrize(("text", "start"), [
        ("objects: {A: {shape: " + "x" * 100_000 + "}}\n", "f.yaml:2:22: expected shape 'block', 'cylinder', 'sphere' or"),
        ("objects: {A: {shape: block, size: [1, 1, 1], " + "k" * 1000 + ": 1}}\n", "f.yaml:2:46: unknown key 'kkk"),
        ("objects: " + "o" * 100_000 + "\n", "f.yaml:2:10: expected objects to be a mapping"),
        ("objects: {A: {shape: block, size: [1, 1, 1]}}\nrelations: [{attached: [A, " + "Z" * 100_000 + "]}]\n",
         "f.yaml:3:28: unknown object 'ZZZ"),
        ("objects: {A: {shape: block, size: [1, 1, 1]}}\nrelations: [{against: [A.top, A." + "f" * 100_000 + "]}]\n",
         "f.yaml:3:31: unknown feature 'fff"),
        ("objects: {A: {shape: block, size: [1, 1, 1]}}\ntasks: [{break: [" + "b" * 100_000 + ", 1]}]\n",
         "f.yaml:3:17: expected break to name two features or two objects, got ['bbb"),
        ("objects: {A: {shape: block, size: [1, 1, 1]}}\ntasks: [{" + ", ".join(f"k{i}: 1" for i in range(500))
         + "}]\n", "f.yaml:3:9: expected a task: a mapping with one key among"),
    ], ids=["shape", "key", "objects", "object", "feature", "break", "many-keys"])
    def test_cut(self, text, start):
        """The message starts as for a short value and stays short."""
        found = _problems("assembly: t\n" + text)
        assert found and found[0].startswith(start), found
        assert len(found[0]) < 400, found[0][:500]

    def test_an_objects_many_features_are_not_all_listed(self):
        """An unknown feature of an object with many lists a dozen of them and how many there are."""
        features = "".join(f"      f{i}: {{kind: face, at: [0, 0, 0], normal: [0, 0, 1]}}\n" for i in range(300))
        text = ("assembly: t\nobjects:\n  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n" + features
                + "  B: {shape: block, size: [1, 1, 1]}\nrelations:\n  - against: [A.nope, B.top]\n")
        (found,) = _problems(text)
        assert found.endswith("(it has: right, left, back, front, top, bottom, f0, f1, f2, f3, f4, f5, ... "
                              "(306 in all))"), found

    def test_got_of_a_whole_float_is_its_integer(self):
        """YAML reads 1e9 as 1000000000.0; a message says 1000000000."""
        assert got(1e9) == "1000000000" and got(0.5) == "0.5" and got(1e308) == "1e+308"
