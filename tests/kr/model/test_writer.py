"""Tests of kr.model.writer: load(dump(load(f))) == load(f), and nothing the user wrote is lost."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import (
    matrix_from_axis_angle,
    transform_from,
    transform_from_axis_angle_point,
    transform_from_xyz_rpy,
)
from kr.model import files
from kr.model.assembly import AssemblyModel
from kr.model.loader import parse_assembly
from kr.model.tasks import Move
from kr.model.writer import dump_assembly, pose_to_yaml, write_assembly
from tests.conftest import assert_same_within_tolerance, noisy_numbers
from tests.kr.model.test_loader import TOUR


def round_trip(text: str) -> tuple[AssemblyModel, AssemblyModel, str]:
    model = parse_assembly(text, "in.yaml")
    dumped = dump_assembly(model)
    return model, parse_assembly(dumped, "out.yaml"), dumped


class TestRoundTrip:
    """What is loaded, written and loaded again is the same model."""

    def test_tour(self):
        """Every part of the format survives, and writing again gives the same text."""
        model, again, dumped = round_trip(TOUR)
        assert again == model
        assert dump_assembly(again) == dumped
        for name in model.objects:
            assert np.array_equal(again.body2world[name], model.body2world[name])

    def test_relations_stay_in_the_list_they_were_written_in(self):
        """A relation between parts listed at the top stays at the top; one listed inside stays inside."""
        text = (
            "assembly: t\n"
            "objects:\n"
            "  G:\n"
            "    parts:\n"
            "      P: {shape: block, size: [2, 2, 2]}\n"
            "      Q: {shape: block, size: [2, 2, 2], pose: {xyz: [0, 0, 2]}}\n"
            "      R: {shape: block, size: [2, 2, 2], pose: {xyz: [0, 0, 4]}}\n"
            "    relations:\n"
            "      - against: [Q.top, R.bottom]\n"
            "relations:\n"
            "  - against: [P.top, Q.bottom]\n"
        )
        model, again, dumped = round_trip(text)
        assert [(r.first, r.owner, r.listed_in) for r in again.relations] == [
            ("P.top", "G", None), ("Q.top", "G", "G")]
        assert again == model
        doc = yaml.safe_load(dumped)
        assert doc["relations"] == [{"against": ["P.top", "Q.bottom"]}]
        assert doc["objects"]["G"]["relations"] == [{"against": ["Q.top", "R.bottom"]}]

    def test_tolerance_is_kept_and_the_default_left_out(self):
        """An overridden tolerance is written back in file units; the default is not written."""
        _, again, dumped = round_trip("assembly: t\ntolerance: {linear: 1.0e-4, angular: 0.5}\nobjects: {}\n")
        assert yaml.safe_load(dumped)["tolerance"] == {"linear": 1.0e-4, "angular": 0.5}
        assert again.tolerance.angular == float(np.radians(0.5))
        assert "tolerance" not in dump_assembly(parse_assembly("assembly: t\nobjects: {}\n"))

    def test_tasks_are_written_as_the_user_wrote_them(self):
        """A rotation task keeps its axis, angle in degrees and point; the other forms their own."""
        _, _, dumped = round_trip(TOUR)
        tasks = yaml.safe_load(dumped)["tasks"]
        assert tasks == [
            {"establish-against": ["B2.bottom", "B1.top"]},
            {"insert": ["S1.shaft", "B3.H1"]},
            {"insert": {"shaft": "S1.shaft", "hole": "B3.H1", "depth": 10}},
            {"move": {"object": "B2", "by": {"xyz": [5, 0, 0]}}},
            {"move": {"object": "B2", "by": {"rotate": {"axis": [0, 0, 1], "angle": 90, "about": [0, 0, 10]}}}},
            {"move": {"object": "B2", "to": {"xyz": [5, 0, 10], "rpy": [0, 0, 90]}}},
            {"break": ["B2.bottom", "B1.top"]},
        ]

    def test_rotation_with_a_translation(self):
        """rotate plus xyz is kept as such."""
        text = ("assembly: t\nobjects: {A: {shape: block, size: [1, 1, 1]}}\ntasks:\n"
                "  - move: {object: A, by: {rotate: {axis: [1, 1, 0], angle: 33.3, about: [1, 2, 3]}, xyz: [0, 0, 4]}}\n")
        model, again, dumped = round_trip(text)
        assert again == model
        assert yaml.safe_load(dumped)["tasks"][0]["move"]["by"] == {
            "rotate": {"axis": [1, 1, 0], "angle": 33.3, "about": [1, 2, 3]}, "xyz": [0, 0, 4]}

    def test_a_motion_made_in_code(self):
        """A task built without a file form is written as a translation or a rotation, giving it back within tolerance."""
        model = parse_assembly("assembly: t\nobjects: {A: {shape: block, size: [1, 1, 1]}}\n")
        odd = transform_from_axis_angle_point([1, 2, 3], 0.123456789, [4, 5, 6], [0.1, 0.2, 0.3])
        tasks = (Move("A", by=odd), Move("A", by=transform_from_xyz_rpy([1, 0, 0])))
        built = AssemblyModel(model.name, model.tolerance, model.objects, (), tasks, model.body2world)
        dumped = dump_assembly(built)
        again = parse_assembly(dumped)
        written = [t["move"]["by"] for t in yaml.safe_load(dumped)["tasks"]]
        assert list(written[0]) == ["rotate", "xyz"] and written[1] == {"xyz": [1, 0, 0]}
        for a, b in zip(again.tasks, tasks, strict=True):
            assert np.allclose(a.by, b.by, rtol=0, atol=model.tolerance.linear)

    def test_features_keep_their_written_form(self):
        """at, the axis as written (not normalised) and xdir come back as the file gave them."""
        _, _, dumped = round_trip(TOUR)
        b3 = yaml.safe_load(dumped)["objects"]["B3"]["features"]
        assert b3["T1"] == {"kind": "hole", "at": [-5, -5, 10], "axis": [0, 0, 2], "radius": 1, "depth": 20,
                            "through": True}
        k2 = yaml.safe_load(dumped)["objects"]["K2"]["features"]["S1"]
        assert k2["xdir"] == [0, 1, 0] and k2["profile"] == {"rect": [2, 4]}

    def test_poses_keep_their_written_form(self):
        """A matrix stays a matrix, rpy at gimbal lock keeps its roll, an explicit zero pose stays."""
        text = ("assembly: t\nobjects:\n"
                "  A: {shape: block, size: [1, 1, 1], pose: {rpy: [10, 90, 20]}}\n"
                "  B: {shape: block, size: [1, 1, 1], pose: {matrix: [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]}}\n"
                "  C: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 0, 0]}}\n")
        model, again, dumped = round_trip(text)
        objects = yaml.safe_load(dumped)["objects"]
        assert objects["A"]["pose"] == {"rpy": [10, 90, 20]}
        assert objects["B"]["pose"] == {"matrix": [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]}
        assert objects["C"]["pose"] == {"xyz": [0, 0, 0]}
        assert again == model

    def test_a_pose_changed_in_code_is_written_from_its_matrix(self):
        """When the written form no longer gives the matrix, the matrix decides."""
        model = parse_assembly("assembly: t\nobjects:\n  A: {shape: block, size: [1, 1, 1], pose: {rpy: [0, 0, 10]}}\n")
        moved = dataclasses.replace(model.objects["A"], body2parent=transform_from_xyz_rpy([1, 0, 0]))
        built = AssemblyModel(model.name, model.tolerance, {"A": moved})
        assert yaml.safe_load(dump_assembly(built))["objects"]["A"]["pose"] == {"xyz": [1, 0, 0]}

    def test_the_format_version_comes_first(self):
        """The writer says which format it writes: ``format: 1``, before the assembly's name."""
        assert dump_assembly(parse_assembly(TOUR)).startswith("format: 1\nassembly: format tour\n")

    def test_write_assembly(self, tmp_path):
        """write_assembly puts the same text in a file."""
        model = parse_assembly(TOUR)
        path = tmp_path / "out.yaml"
        write_assembly(model, path)
        assert path.read_text(encoding="utf-8") == dump_assembly(model)

    def test_write_assembly_that_fails_keeps_the_old_file(self, tmp_path, monkeypatch):
        """A rename that fails (the last step): the old file byte for byte, the error naming the file."""
        path = tmp_path / "out.yaml"
        path.write_bytes(b"old: file\n")

        def refuse(*args, **kwargs):
            raise PermissionError(13, "Permission denied")

        monkeypatch.setattr(files.os, "replace", refuse)
        with pytest.raises(PermissionError, match="not written: Permission denied") as caught:
            write_assembly(parse_assembly(TOUR), path)
        assert caught.value.filename == str(path) and path.read_bytes() == b"old: file\n"
        assert [p.name for p in tmp_path.iterdir()] == ["out.yaml"]


MOVED = """\
assembly: moved
tolerance: {linear: 1.0e-5, angular: 0.01}
objects:
  FLOOR: {shape: block, size: [300, 300, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0.1, 0.2, 10], rpy: [0, 0, 30]}}
  B2: {shape: block, size: [10, 10, 10], pose: {matrix: [[1, 0, 0, 50], [0, 1, 0, 30], [0, 0, 1, 5], [0, 0, 0, 1]]}}
  G:
    pose: {xyz: [-60, 0, 0]}
    parts:
      P: {shape: cylinder, radius: 2, length: 10, pose: {xyz: [0, 0, 5]}}
relations:
  - against: [B2.bottom, FLOOR.top]
"""


class TestComputedNumbers:
    """What was computed is written round; what the file wrote is written as it wrote it."""

    @staticmethod
    def moved(model: AssemblyModel, **motions: np.ndarray) -> AssemblyModel:
        """``model`` with some objects moved by a world motion, their poses carrying the product's rounding noise."""
        objects = dict(model.objects)
        for name, M in motions.items():
            objects[name] = dataclasses.replace(objects[name], body2parent=M @ objects[name].body2parent)
        return dataclasses.replace(model, objects=objects)

    def test_a_moved_pose_is_written_without_noise(self):
        """A turn of 90 and of 33.3 degrees and a slide: the saved text has no 2.2e-16, no 29.999999999999996."""
        model = parse_assembly(MOVED)
        turn = transform_from_axis_angle_point([0, 0, 1], np.radians(90), [50, 30, 0])
        tilt = transform_from_axis_angle_point([1, 1, 0], np.radians(33.3), [0.1, 0.2, 0])
        slide = transform_from_xyz_rpy([0.1, 0.2, 0]) @ transform_from_xyz_rpy([0.2, 0.1, 0])
        moved = self.moved(model, B2=turn, B1=tilt, P=slide)
        assert not np.array_equal(moved.objects["B2"].body2parent[:3, :3].round(), moved.objects["B2"].body2parent[:3, :3])
        text = dump_assembly(moved)
        assert noisy_numbers(text) == []
        objects = yaml.safe_load(text)["objects"]
        assert objects["B2"]["pose"] == {"xyz": [50, 30, 5], "rpy": [0, 0, 90]}
        assert objects["G"]["parts"]["P"]["pose"] == {"xyz": [0.3, 0.3, 5]}
        assert objects["FLOOR"]["pose"] == {"xyz": [0, 0, -5]}  # not moved: as written
        again = parse_assembly(text)
        assert_same_within_tolerance(dataclasses.replace(moved, body2world={
            n: again.body2world[n] for n in moved.objects}), again)
        assert dump_assembly(again) == text  # and writing again changes nothing

    def test_the_saved_poses_give_back_the_moved_ones(self):
        """Each saved pose is within the tolerance of the pose computed."""
        model = parse_assembly(MOVED)
        turn = transform_from_axis_angle_point([0.3, -0.2, 0.9], np.radians(71.7), [5, 6, 7], [0.1, 0, 0])
        moved = self.moved(model, B1=turn, P=turn)
        again = parse_assembly(dump_assembly(moved))
        for name in ("B1", "P"):
            a, b = moved.objects[name].body2parent, again.objects[name].body2parent
            assert np.allclose(a, b, rtol=0, atol=1e-9), name

    def test_a_motion_made_in_code_is_written_without_noise(self):
        """A motion composed in code (noise in every entry) is written as its round rotation."""
        model = parse_assembly(MOVED)
        quarter = transform_from_axis_angle_point([0, 0, 1], np.radians(45), [50, 30, 0])
        built = dataclasses.replace(model, tasks=(Move("B2", by=quarter @ quarter),))
        text = dump_assembly(built)
        assert noisy_numbers(text) == []
        assert yaml.safe_load(text)["tasks"] == [
            {"move": {"object": "B2", "by": {"rotate": {"axis": [0, 0, 1], "angle": 90, "about": [50, 30, 0]}}}}]


class TestPoseToYaml:
    """Poses are written readably where that is exact, as a matrix otherwise."""

    @pytest.mark.parametrize("xyz, rpy", [([0, 0, 0], [0, 0, 0]), ([1.5, 2, 3], [0, 90, 0]), ([0, 0, 1], [30, 45, 60]),
                                          ([0, 0, 0], [180, 0, 0]), ([1, 1, 1], [0.1, 0.2, 0.3])], ids=str)
    def test_rpy_when_exact(self, xyz, rpy):
        """Degrees that reproduce the matrix bit for bit are written as xyz/rpy; zeros are left out."""
        m = transform_from_xyz_rpy(xyz, np.radians(rpy))
        out = pose_to_yaml(m)
        assert "matrix" not in out
        assert out.get("xyz", [0, 0, 0]) == xyz and out.get("rpy", [0, 0, 0]) == rpy

    def test_any_rotation_as_rpy_within_the_tolerance(self):
        """A rotation no rpy in degrees reproduces exactly is still written as rpy: it gives it back within tolerance."""
        m = transform_from(matrix_from_axis_angle(np.array([1.0, 2.0, 3.0]) / np.sqrt(14), 0.7), [1, 2, 3])
        out = pose_to_yaml(m)
        assert list(out) == ["xyz", "rpy"] and out["xyz"] == [1, 2, 3]
        assert np.allclose(transform_from_xyz_rpy(out["xyz"], np.radians(out["rpy"])), m, rtol=0, atol=1e-12)

    def test_matrix_when_rpy_is_not_close_enough(self):
        """Should rpy not give the matrix back within the tolerance, the matrix is written (rounded)."""
        m = transform_from(matrix_from_axis_angle(np.array([1.0, 2.0, 3.0]) / np.sqrt(14), 0.7), [1, 2, 3])
        out = pose_to_yaml(m, Tolerance(1e-300, 1e-300))
        assert list(out) == ["matrix"]
        assert np.allclose(np.array(out["matrix"], dtype=float), m, rtol=0, atol=1e-12)


# -- generated assemblies -----------------------------------------------------------

dims = st.one_of(st.integers(1, 20), st.floats(0.5, 20.0).map(lambda v: round(v, 3)))
degrees = st.one_of(st.sampled_from([0, 30, 45, 90, -90, 180]), st.floats(-180, 180).map(lambda v: round(v, 4)))
coords = st.floats(-100, 100).map(lambda v: round(v, 3))


def _matrix_rows(m: np.ndarray) -> list[list[float]]:
    return [[float(v) for v in row] for row in m]


@st.composite
def generated_files(draw):
    """A stack of blocks in an assembly (maybe inside another), a peg in the top block (maybe
    thinner than its hole, within a clearance of the file's or the fit's own, maybe sunk
    deeper than it is long), maybe a floor under it posed by a matrix, relations listed
    inside or at the top, tasks."""
    n = draw(st.integers(1, 4))
    sizes = [[draw(dims), draw(dims), draw(dims)] for _ in range(n)]
    parts, inner, top = {}, [], []
    x = y = 0.0
    z_top = 0.0
    for i, size in enumerate(sizes):
        if i:
            prev = sizes[i - 1]
            x += draw(st.floats(-0.4, 0.4)) * min(prev[0], size[0], prev[1], size[1])
            y += draw(st.floats(-0.4, 0.4)) * min(prev[0], size[0], prev[1], size[1])
        yaw = draw(degrees)
        spec = {"shape": "block", "size": size, "pose": {"xyz": [x, y, z_top + size[2] / 2], "rpy": [0, 0, yaw]}}
        if draw(st.booleans()):
            spec["stationary"] = True
        parts[f"P{i}"] = spec
        if i:
            rel = {"against": [f"P{i}.bottom", f"P{i - 1}.top"]}
            (inner if draw(st.booleans()) else top).append(rel)
        z_top += size[2]
    last = sizes[-1]
    radius = min(last[0], last[1]) / 4
    depth, length = draw(dims), draw(dims)
    sink = draw(st.floats(0, 1)) * depth
    file_clearance = draw(st.sampled_from([None, 0, 0.25, 1]))
    fit_clearance = draw(st.sampled_from([None, 0.5]))
    # Loose enough for the fit and for the file's clearance (an insert task is held to that).
    allowed = min(file_clearance or 0, fit_clearance if fit_clearance is not None else file_clearance or 0)
    peg_radius = radius - draw(st.floats(0, 1)) * min(allowed, radius / 2)
    parts[f"P{n - 1}"]["features"] = {
        "h": {"kind": "hole", "at": [0, 0, last[2] / 2], "axis": [0, 0, 1], "radius": radius, "depth": depth}}
    parts["PEG"] = {"shape": "cylinder", "radius": peg_radius, "length": length,
                    "pose": {"xyz": [x, y, z_top - sink + length / 2], "rpy": [0, 0, draw(degrees)]}}
    fit_spec: dict = {"shaft": "PEG.shaft", "hole": f"P{n - 1}.h"}
    if draw(st.booleans()):
        fit_spec["kind"] = "restricted"
    if fit_clearance is not None:
        fit_spec["clearance"] = fit_clearance
    fit = {"fit": fit_spec} if len(fit_spec) > 2 else {"fit": ["PEG.shaft", f"P{n - 1}.h"]}
    (inner if draw(st.booleans()) else top).append(fit)
    group = {"pose": {"xyz": [draw(coords), draw(coords), draw(coords)], "rpy": [draw(degrees) for _ in range(3)]},
             "parts": parts}
    if inner:
        group["relations"] = inner
    group2world = transform_from_xyz_rpy(group["pose"]["xyz"], np.radians(group["pose"]["rpy"]))
    objects = {"G": group}
    if draw(st.booleans()):
        outer_pose = {"xyz": [draw(coords), 0, 0], "rpy": [0, draw(degrees), 0]}
        objects = {"OUTER": {"pose": outer_pose, "parts": {"G": group}}}
        group2world = transform_from_xyz_rpy(outer_pose["xyz"], np.radians(outer_pose["rpy"])) @ group2world
    if draw(st.booleans()):
        floor2world = group2world @ transform_from_xyz_rpy([0, 0, -2.5])
        objects["FLOOR"] = {"shape": "block", "size": [500, 500, 5], "stationary": True,
                            "pose": {"matrix": _matrix_rows(floor2world)}}
        top.append({"against": ["P0.bottom", "FLOOR.top"]})
    doc = {"assembly": draw(st.sampled_from(["gen", "a generated one", "g-1"]))}
    if draw(st.booleans()):
        doc["tolerance"] = {"linear": draw(st.sampled_from([1e-6, 1e-5, 0.001])),
                            "angular": draw(st.sampled_from([1e-4, 0.01, 0.05]))}
    if file_clearance is not None:
        doc["clearance"] = file_clearance
    doc["objects"] = objects
    if top:
        doc["relations"] = top
    tasks = draw(st.lists(st.sampled_from(["by", "rotate", "to", "break", "insert", "establish", "screw"]),
                          max_size=4))
    doc["tasks"] = []
    for kind in tasks:
        if kind == "by":
            doc["tasks"].append({"move": {"object": "P0", "by": {"xyz": [draw(coords), draw(coords), 0]}}})
        elif kind == "rotate":
            axis = draw(st.sampled_from([[0, 0, 1], [1, 1, 0], [0.3, -0.2, 0.9]]))
            doc["tasks"].append({"move": {"object": "PEG", "by": {
                "rotate": {"axis": axis, "angle": draw(degrees), "about": [draw(coords), draw(coords), draw(coords)]}}}})
        elif kind == "to":
            doc["tasks"].append({"move": {"object": "PEG", "to": {"xyz": [draw(coords), 0, 0], "rpy": [0, 0, draw(degrees)]}}})
        elif kind == "break":
            doc["tasks"].append({"break": ["PEG.shaft", f"P{n - 1}.h"]})
        elif kind == "insert":
            insert = {"shaft": "PEG.shaft", "hole": f"P{n - 1}.h", "depth": draw(st.floats(0, 1)) * depth}
            moving = draw(st.sampled_from([None, "shaft", "hole"]))
            if moving is not None:
                insert["moving"] = moving
            doc["tasks"].append({"insert": insert})
        elif kind == "screw":
            screw = {"shaft": "PEG.shaft", "hole": f"P{n - 1}.h",
                     "turns": draw(st.one_of(st.integers(-5, 5), st.floats(-5, 5, allow_nan=False)))}
            moving = draw(st.sampled_from([None, "shaft", "hole"]))
            if moving is not None:
                screw["moving"] = moving
            doc["tasks"].append({"screw": screw})
        elif n > 1:
            doc["tasks"].append({"establish-against": ["P1.bottom", "P0.top"]})
    if not doc["tasks"]:
        del doc["tasks"]
    return yaml.safe_dump(doc, sort_keys=False), len(inner), len(top)


@settings(max_examples=25)
@given(generated_files())
def test_generated_assemblies_round_trip(generated):
    """load(dump(load(f))) == load(f) for generated stacks, pegs, floors, nestings and tasks;
    each relation stays in its list, and writing again is a fixed point."""
    text, n_inner, n_top = generated
    model, again, dumped = round_trip(text)
    assert again == model
    assert sum(r.listed_in == "G" for r in again.relations) == n_inner
    assert sum(r.listed_in is None for r in again.relations) == n_top
    assert len(again.tasks) == len(model.tasks)
    for name in model.objects:
        assert np.array_equal(again.body2world[name], model.body2world[name])
    assert dump_assembly(again) == dumped
