"""Tests of kr.model.pose_patch: the patched text loads with the new poses and every other line as written."""

from __future__ import annotations

import dataclasses
import difflib

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.transforms import rpy_from_matrix, transform_from_xyz_rpy
from kr.model import pose_patch
from kr.model.assembly import AssemblyModel
from kr.model.loader import parse_assembly
from kr.model.pose_patch import PosePatchError, format_pose, replace_poses
from kr.model.poses import matrix_from_written
from tests.conftest import EXAMPLES

EXAMPLE_TEXTS = {path.name: path.read_text(encoding="utf-8") for path in sorted(EXAMPLES.glob("*.yaml"))}

#: Every form an object and its pose are written in, comments throughout; no relations, so any pose loads.
FORMS = """\
# Every form of object and pose.
format: 1
assembly: forms   # its name
objects:
  FLOW: {shape: block, size: [10, 10, 10]}            # flow, no pose
  FLOWPOSED: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}  # flow, posed
  MULTI: {shape: cylinder, radius: 2, length: 8,
          pose: {xyz: [1, 2, 3],
                 rpy: [0, 90, 0]}}   # a flow pose on two lines
  BLOCK:          # block, no pose
    shape: block
    size: [4, 4, 4]
    stationary: true
  BLOCKPOSED:
    # its shape
    shape: block
    size: [4, 4, 4]
    pose:         # a block pose
      xyz: [1, 2, 3]   # where
      rpy: [0, 0, 90]
    # after the pose
    features:
      F: {kind: face, at: [0, 0, 2], normal: [0, 0, 1]}
  LISTED:
    shape: block
    size:
      - 3
      - 3
      - 3
    pose:
      xyz:
        - 1
        - 2
        - 3
  SIZED:
    shape: block
    size:
      - 3
      - 3
      - 3
    stationary: false
  MATRIX:
    shape: block
    size: [1, 1, 1]
    pose: {matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}  # identity
  7:
    size: [2, 2, 2]
    shape: block
  ARM:            # an assembly, parts first, no shape key
    parts:
      UPPER:
        shape: block
        size: [2, 2, 10]
      LOWER: {shape: block, size: [2, 2, 10], pose: {xyz: [0, 0, -10]}}
      WRIST:
        shape: assembly
        pose: {rpy: [0, 0, 45]}
        parts:
          HAND: {shape: cylinder, radius: 1, length: 3}   # the last part
  LAST: {shape: block, size: [1, 1, 1]}
"""

coordinates = st.integers(-1000, 1000) | st.floats(-1e3, 1e3, allow_nan=False)
angles = st.integers(-180, 180) | st.floats(-180, 180, allow_nan=False)
xyz_rpy = st.fixed_dictionaries({}, optional={"xyz": st.lists(coordinates, min_size=3, max_size=3),
                                              "rpy": st.lists(angles, min_size=3, max_size=3)})


def as_matrix(pose: dict) -> dict:
    """The same pose as ``{matrix}``."""
    m = transform_from_xyz_rpy(pose.get("xyz", (0, 0, 0)), np.radians(pose.get("rpy", (0, 0, 0))))
    return {"matrix": m.tolist()}


poses = xyz_rpy | xyz_rpy.map(as_matrix)


def with_poses(model: AssemblyModel, new: dict[str, dict]) -> AssemblyModel:
    """``model`` with the objects in ``new`` posed as given (the loader builds every pose by matrix_from_written)."""
    objects = {name: dataclasses.replace(obj, body2parent=matrix_from_written(new[name])) if name in new else obj
               for name, obj in model.objects.items()}
    return dataclasses.replace(model, objects=objects)


def object_nodes(text: str) -> dict[str, yaml.Node]:
    """Every object's value node, at any depth."""
    out: dict[str, yaml.Node] = {}
    tables = [dict((k.value, v) for k, v in yaml.compose(text).value)["objects"]]
    while tables:
        for key, node in tables.pop().value:
            out[key.value] = node
            tables.extend(v for k, v in node.value if k.value == "parts")
    return out


def last_line(node: yaml.Node) -> int:
    """The line of a node's last character (a block collection's end mark is at the next token)."""
    if isinstance(node, yaml.ScalarNode) or node.flow_style:
        return node.end_mark.line
    return max(last_line(n) for pair_or_node in node.value for n in (
        pair_or_node if isinstance(node, yaml.MappingNode) else [pair_or_node]))


def lines_that_may_change(text: str, names) -> set[int]:
    """The lines of ``text`` a patch may rewrite: a flow object's, a pose's (its key's through its last value's)."""
    out: set[int] = set()
    nodes = object_nodes(text)
    for name in names:
        node = nodes[name]
        if node.flow_style:
            out.update(range(node.start_mark.line, node.end_mark.line + 1))
        for key, value in node.value:
            if key.value == "pose":
                out.update(range(key.start_mark.line, last_line(value) + 1))
    return out


def assert_only_poses_changed(before: str, after: str, new: dict[str, dict]) -> None:
    """Every line outside the patched poses is as it was; every line changed carries a new pose."""
    allowed = lines_that_may_change(before, new)
    written = ["pose: " + format_pose(p) for p in new.values()]
    old, patched = before.splitlines(), after.splitlines()
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, old, patched, autojunk=False).get_opcodes():
        if tag != "equal":
            assert set(range(i1, i2)) <= allowed, (tag, old[i1:i2])
            assert all(any(w in line for w in written) for line in patched[j1:j2]), patched[j1:j2]
    assert all(w in after for w in written)


class TestExamples:
    """Every example, its bodies moved in patched text, loads to the same model with the new poses."""

    @settings(max_examples=60)
    @given(st.sampled_from(sorted(EXAMPLE_TEXTS)), xyz_rpy, st.data())
    def test_a_rigid_motion_of_every_body(self, name, motion, data):
        """The top-level objects all moved by one rigid motion (so that every relation still holds), some
        parts rewritten in another form; only those lines change and the file loads with those poses."""
        text = EXAMPLE_TEXTS[name]
        model = parse_assembly(text, name)
        move = matrix_from_written(motion)
        new = {}
        for obj in model.objects.values():
            if obj.parent is None:
                m = move @ obj.body2parent
            elif data.draw(st.booleans(), label=f"rewrite {obj.name}"):
                m = obj.body2parent
            else:
                continue
            new[obj.name] = data.draw(st.sampled_from([
                {"matrix": m.tolist()},
                {"xyz": m[:3, 3].tolist(), "rpy": np.degrees(rpy_from_matrix(m)).tolist()}]))
        patched = replace_poses(text, new)
        assert parse_assembly(patched, name) == with_poses(model, new)
        assert_only_poses_changed(text, patched, new)

    @pytest.mark.parametrize("name", sorted(EXAMPLE_TEXTS))
    def test_every_object_in_its_own_pose(self, name):
        """Every object given the pose it has: the file loads to the same model."""
        text = EXAMPLE_TEXTS[name]
        model = parse_assembly(text, name)
        new = {n: {"matrix": obj.body2parent.tolist()} for n, obj in model.objects.items()}
        patched = replace_poses(text, new)
        assert parse_assembly(patched, name) == model
        assert_only_poses_changed(text, patched, new)


class TestForms:
    """Every way of writing an object and its pose, with comments, patched with random poses."""

    @given(st.sampled_from(["\n", "\r\n"]), st.data())
    def test_random_poses_on_random_objects(self, newline, data):
        """Random poses on a random choice of objects: loaded with exactly those poses, nothing else changed."""
        text = FORMS.replace("\n", newline)
        model = parse_assembly(text)
        names = data.draw(st.lists(st.sampled_from(list(model.objects)), unique=True), label="objects")
        new = {n: data.draw(poses, label=n) for n in names}
        patched = replace_poses(text, new)
        assert parse_assembly(patched) == with_poses(model, new)
        assert_only_poses_changed(text, patched, new)
        assert patched.count("\r\n") == patched.count("\n") if newline == "\r\n" else "\r" not in patched

    @pytest.mark.parametrize("loader", [yaml.SafeLoader, getattr(yaml, "CSafeLoader", yaml.SafeLoader)],
                             ids=["python", "libyaml"])
    def test_comments_kept(self, loader, monkeypatch):
        """Comments stay, but for those on a block pose's lines; the new poses stand where the writer puts them
        (with either of PyYAML's loaders: the marks are the same)."""
        monkeypatch.setattr(pose_patch, "_Loader", loader)
        names = ("FLOW", "MULTI", "BLOCK", "BLOCKPOSED", "LISTED", "SIZED", "7", "ARM", "HAND")
        patched = replace_poses(FORMS, {n: {"xyz": [1, 2, 3]} for n in names})
        expected = (FORMS
                    .replace("size: [10, 10, 10]}            # flow, no pose",
                             "size: [10, 10, 10], pose: {xyz: [1, 2, 3]}}            # flow, no pose")
                    .replace("pose: {xyz: [1, 2, 3],\n                 rpy: [0, 90, 0]}}", "pose: {xyz: [1, 2, 3]}}")
                    .replace("    size: [4, 4, 4]\n    stationary", "    size: [4, 4, 4]\n    pose: {xyz: [1, 2, 3]}\n"
                             "    stationary")
                    .replace("pose:         # a block pose\n      xyz: [1, 2, 3]   # where\n      rpy: [0, 0, 90]\n",
                             "pose: {xyz: [1, 2, 3]}\n")
                    .replace("    pose:\n      xyz:\n        - 1\n        - 2\n        - 3\n", "    pose: {xyz: [1, 2, 3]}\n")
                    .replace("      - 3\n    stationary: false", "      - 3\n    pose: {xyz: [1, 2, 3]}\n"
                             "    stationary: false")
                    .replace("    shape: block\n  ARM:", "    shape: block\n    pose: {xyz: [1, 2, 3]}\n  ARM:")
                    .replace("no shape key\n    parts:", "no shape key\n    pose: {xyz: [1, 2, 3]}\n    parts:")
                    .replace("length: 3}   # the last", "length: 3, pose: {xyz: [1, 2, 3]}}   # the last"))
        assert patched == expected

    @pytest.mark.parametrize(("before", "after"), [
        ("pose: solve   # to find", "pose: {xyz: [1, 2, 3]}   # to find"),
        ("pose: {xyz: [0, 0, 0], rough: true}", "pose: {xyz: [1, 2, 3]}"),
        ("pose:    # nothing yet", "pose: {xyz: [1, 2, 3]}    # nothing yet"),
        ("{shape: block, size: [1, 1, 1], }", "{shape: block, size: [1, 1, 1], pose: {xyz: [1, 2, 3]}, }"),
    ], ids=["solve", "rough", "empty", "trailing-comma"])
    def test_values_replaced_where_they_stand(self, before, after):
        """A scalar or flow value is replaced in place, whatever it was; a flow object's trailing comma kept."""
        template = "objects:\n  B: {}\n" if before.startswith("{") else "objects:\n  B:\n    shape: block\n    {}\n"
        assert replace_poses(template.format(before), {"B": {"xyz": [1, 2, 3]}}) == template.format(after)

    def test_nothing_to_patch(self):
        """No poses: the text as it was."""
        assert replace_poses(FORMS, {}) == FORMS


class TestRefused:
    """What cannot be patched safely is refused, naming the object, and the caller writes the file anew."""

    @pytest.mark.parametrize(("text", "name", "match"), [
        ("objects:\n  A: {shape: block}\n", "B", "object 'B' is not in the file"),
        ("objects:\n  A: {parts: {B: {shape: block}}}\n  C: {parts: {B: {shape: block}}}\n", "B",
         "object 'B' is named 2 times"),
        ("objects:\n  B: [1, 2]\n", "B", "object 'B' is not a mapping"),
        ("objects:\n  A: &a {shape: block}\n  B: *a\n", "A", "object 'A' is anchored"),
        ("objects:\n  A: &a {shape: block}\n  B: *a\n", "B", "object 'B' is anchored"),
        ("objects:\n  B: !!map {shape: block}\n", "B", "object 'B' is anchored"),
        ("objects:\n  A: &p {parts: {B: {shape: block}}}\n", "B", "object 'B' is anchored"),
        ("base: &b {shape: block}\nobjects:\n  B: {<<: *b, size: [1, 1, 1]}\n", "B", "object 'B' is .* merged"),
        ("objects:\n  A: {pose: &p {xyz: [0, 0, 0]}}\n  B: {pose: *p}\n", "A", "the pose of 'A' has an anchor"),
        ("objects:\n  A: {pose: &p {xyz: [0, 0, 0]}}\n  B: {pose: *p}\n", "B", "the pose of 'B' has an anchor"),
        ("objects:\n  B: {pose: {xyz: &v [0, 0, 0], rpy: *v}}\n", "B", "the pose of 'B' has an anchor"),
        ("objects:\n  B: {pose: !!map {xyz: [0, 0, 0]}}\n", "B", "the pose of 'B' has an anchor"),
        ("objects:\n  B: {pose: {xyz: [0, 0, 0]}, pose: solve}\n", "B", "object 'B' has 2 poses"),
        ("objects:\n  B:\n    ? pose\n    :\n      xyz: [0, 0, 0]\n", "B", "object 'B': the patched text does not read"),
        ("objects: [\n", "B", "not YAML"),
    ], ids=["unknown", "duplicate", "not-mapping", "anchored", "alias", "tagged", "inside-anchor", "merge",
            "anchored-pose", "alias-pose", "anchor-in-pose", "tagged-pose", "two-poses", "explicit-key", "bad-yaml"])
    def test_refused(self, text, name, match):
        """Each case raises PosePatchError, a ValueError, with the object named."""
        with pytest.raises(PosePatchError, match=match) as caught:
            replace_poses(text, {name: {"xyz": [1, 2, 3]}})
        assert isinstance(caught.value, ValueError)


class TestFormatPose:
    """A pose as one flow mapping, numbers as given."""

    @pytest.mark.parametrize(("pose", "text"), [
        ({"xyz": [10, 0, 5], "rpy": [0, 0, 90]}, "{xyz: [10, 0, 5], rpy: [0, 0, 90]}"),
        ({"xyz": [0.5, -1.0, 1e-5]}, "{xyz: [0.5, -1.0, 1.0e-05]}"),
        ({"xyz": np.array([1.5, 2, 3]), "rpy": (np.int64(0), 0, np.float64(90.0))},
         "{xyz: [1.5, 2.0, 3.0], rpy: [0, 0, 90.0]}"),
        ({"matrix": np.eye(4).astype(int)}, "{matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}"),
        ({"xyz": [1, 2, 3], "rough": True}, "{xyz: [1, 2, 3], rough: true}"),
        ({}, "{}"),
    ], ids=["ints", "floats", "numpy", "matrix", "rough", "identity"])
    def test_text(self, pose, text):
        """Keys in the pose's order, whole numbers without a point, floats as YAML spells them."""
        assert format_pose(pose) == text

    @given(poses)
    def test_reads_back(self, pose):
        """What is written reads back as the same pose."""
        assert yaml.safe_load(format_pose(pose)) == pose

    @given(st.floats(allow_nan=False))
    def test_every_float_reads_back(self, x):
        """Any float, of any size or an infinity, reads back (with YAML 1.1's rules) as the same double."""
        assert yaml.safe_load(format_pose({"xyz": [x]})) == {"xyz": [x]}

    @pytest.mark.parametrize(("pose", "text"), [
        ({"on": "yes"}, '{"on": "yes"}'),
        ({"a b": "solve"}, '{"a b": solve}'),
    ], ids=["yaml-words", "not-a-word"])
    def test_words_quoted(self, pose, text):
        """A key or string YAML would read as something else is quoted."""
        assert format_pose(pose) == text
        assert yaml.safe_load(text) == pose
