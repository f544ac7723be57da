"""Poses given, rough (``rough: true``) and unknown (``pose: solve``): loading, refusals, the lenient load, writing."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.errors import LoadError
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.model.assembly import POSE_STATES, AssemblyModel, ObjectModel
from kr.model.loader import load_assembly, parse_assembly
from kr.model.pose_states import marking_refusal
from kr.model.relations import VERBS, RelationMiss, relation_misses
from kr.model.writer import dump_assembly
from tests.conftest import EXAMPLES
from tests.kr.model.test_writer import generated_files

#: A floor, a block to be placed on it, and a rough guess of a block to go on that one.
STATES = """\
assembly: states
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [10, 10, 10], pose: solve}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [3, 0, 17], rpy: [0, 0, 10], rough: true}}
  B3: {shape: block, size: [10, 10, 10], pose: {xyz: [40, 0, 5], rough: false}}
  B4: {shape: block, size: [10, 10, 10], pose: {matrix: [[1, 0, 0, -40], [0, 1, 0, 0], [0, 0, 1, 6], [0, 0, 0, 1]], rough: true}}
relations:
  - against: [B1.bottom, FLOOR.top]
  - against: [B2.bottom, B1.top]
  - against: [B3.bottom, FLOOR.top]
  - against: [B4.bottom, FLOOR.top]
"""

HEAD = "assembly: t\nobjects:\n"
BLOCK = "shape: block, size: [10, 10, 10]"

#: Files that mark a pose where none may be marked, or mark it wrongly; each refusal is in REFUSED.
REFUSALS = {
    "stationary-solve": HEAD + f"  F: {{{BLOCK}, stationary: true, pose: solve}}\n",
    "stationary-rough": HEAD + f"  F: {{{BLOCK}, stationary: true, pose: {{xyz: [1, 0, 0], rough: true}}}}\n",
    "part-of-stationary": HEAD + "  S:\n    stationary: true\n    parts:\n"
                          f"      P: {{{BLOCK}, pose: solve}}\n      Q: {{{BLOCK}, pose: {{xyz: [0, 0, 10]}}}}\n"
                          "    relations:\n      - against: [Q.bottom, P.top]\n",
    "holds-stationary": HEAD + "  G:\n    pose: solve\n    parts:\n"
                        f"      P: {{{BLOCK}, stationary: true}}\n      Q: {{{BLOCK}, pose: {{xyz: [0, 0, 10]}}}}\n",
    "part-of-rigid": HEAD + "  G:\n    parts:\n"
                     f"      P: {{{BLOCK}}}\n      Q: {{{BLOCK}, pose: {{xyz: [0, 0, 10], rough: true}}}}\n",
    "part-of-rigid-stated": HEAD + "  G:\n    rigid: true\n    parts:\n"
                            f"      P: {{{BLOCK}}}\n      Q: {{{BLOCK}, pose: solve}}\n"
                            "    relations:\n      - against: [Q.bottom, P.top]\n",
    "mechanism": HEAD + "  G:\n    pose: solve\n    parts:\n"
                 f"      P: {{{BLOCK}}}\n      Q: {{{BLOCK}, pose: {{xyz: [0, 0, 10]}}}}\n"
                 "    relations:\n      - against: [Q.bottom, P.top]\n",
    "mechanism-stated": HEAD + "  G:\n    rigid: false\n    pose: {rough: true}\n    parts:\n"
                        f"      P: {{{BLOCK}}}\n",
    "other-scalar": HEAD + f"  A: {{{BLOCK}, pose: fixed}}\n  B: {{{BLOCK}, pose: 3}}\n  C: {{{BLOCK}, pose: Solve}}\n",
    "pose-nothing": HEAD + f"  A: {{{BLOCK}, pose: }}\n",
    "rough-not-a-flag": HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0, 0], rough: yes please}}}}\n"
                        f"  B: {{{BLOCK}, pose: {{rough: 1}}}}\n",
    "rough-with-bad-pose": HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0], rough: true}}}}\n",
    "task-to-solve": HEAD + f"  A: {{{BLOCK}}}\ntasks:\n  - move: {{object: A, to: solve}}\n"
                     "  - move: {object: A, to: {xyz: [1, 0, 0], rough: true}}\n",
}

REFUSED = {
    "stationary-solve": [
        "f.yaml:3:65: 'pose: solve' on F: a stationary object's pose must be given",
    ],
    "stationary-rough": [
        "f.yaml:3:89: 'rough: true' on F: a stationary object's pose must be given",
    ],
    "part-of-stationary": [
        "f.yaml:6:51: 'pose: solve' on P: a stationary object's pose must be given "
        "(P is a part of the stationary assembly S)",
    ],
    "holds-stationary": [
        "f.yaml:4:11: 'pose: solve' on G: a stationary object's pose must be given (G holds the stationary object P)",
    ],
    "part-of-rigid": [
        "f.yaml:6:76: 'rough: true' on Q: Q is a part of the rigid assembly G, so its pose relative to the "
        "assembly is fixed; mark the assembly instead",
    ],
    "part-of-rigid-stated": [
        "f.yaml:7:51: 'pose: solve' on Q: Q is a part of the rigid assembly G, so its pose relative to the "
        "assembly is fixed; mark the assembly instead",
    ],
    "mechanism": [
        "f.yaml:4:11: 'pose: solve' on G: G is an assembly that is not rigid, whose parts move on their own; "
        "mark its parts instead",
    ],
    "mechanism-stated": [
        "f.yaml:5:19: 'rough: true' on G: G is an assembly that is not rigid, whose parts move on their own; "
        "mark its parts instead",
    ],
    "other-scalar": [
        "f.yaml:3:47: expected the pose of A to be a pose mapping or 'solve', got the string 'fixed'",
        "f.yaml:4:47: expected the pose of B to be a pose mapping or 'solve', got 3",
        "f.yaml:5:47: expected the pose of C to be a pose mapping or 'solve', got the string 'Solve'",
    ],
    "pose-nothing": [
        "f.yaml:3:47: expected the pose of A to be a pose mapping or 'solve', got nothing",
    ],
    "rough-not-a-flag": [
        "f.yaml:3:71: expected rough of the pose of A to be true or false, got the string 'yes please'",
        "f.yaml:4:55: expected rough of the pose of B to be true or false, got 1",
    ],
    "rough-with-bad-pose": [
        "f.yaml:3:53: expected the pose of A xyz to be a list of 3 numbers, got a list of 2 items",
    ],
    "task-to-solve": [
        "f.yaml:5:27: expected the destination ('to') to be a mapping, got the string 'solve'",
        "f.yaml:6:44: unknown key 'rough' in the destination ('to') (allowed: xyz, rpy, matrix)",
    ],
}


def problems(text: str, **options) -> list[str]:
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "f.yaml", **options)
    return [str(p) for p in info.value.problems]


class TestStates:
    """The three pose states as the loader reads them."""

    def test_each_state_in_the_model(self):
        """solve: unknown, the identity placeholder, nothing written; rough: its pose and form; rough false: given."""
        model = parse_assembly(STATES, "s.yaml")
        states = {name: obj.pose_state for name, obj in model.objects.items()}
        assert states == {"FLOOR": "given", "B1": "unknown", "B2": "rough", "B3": "given", "B4": "rough"}
        b1, b2 = model.objects["B1"], model.objects["B2"]
        assert np.array_equal(b1.body2parent, np.eye(4)) and b1.pose_written is None
        assert np.array_equal(model.body2world["B1"], np.eye(4))
        assert np.allclose(b2.body2parent, transform_from_xyz_rpy([3, 0, 17], np.radians([0, 0, 10])))
        assert b2.pose_written == {"xyz": (3.0, 0.0, 17.0), "rpy": (0.0, 0.0, 10.0)}
        assert model.objects["B3"].pose_written == {"xyz": (40.0, 0.0, 5.0)}
        assert model.objects["B4"].body2parent[0, 3] == -40

    def test_unsolved_lists_rough_and_unknown_in_file_order(self):
        assert parse_assembly(STATES).unsolved == ("B1", "B2", "B4")
        assert parse_assembly((EXAMPLES / "fig05.yaml").read_text()).unsolved == ()

    def test_pose_marks_are_kept(self):
        """Each object keeps where its pose was written (for the knowledge base's refusal); None without one."""
        model = parse_assembly(STATES, "s.yaml")
        assert (model.objects["B1"].pose_mark.line, model.objects["B1"].pose_mark.column) == (4, 48)
        assert model.objects["B2"].pose_mark.line == 5
        assert parse_assembly(HEAD + f"  A: {{{BLOCK}}}\n").objects["A"].pose_mark is None

    def test_the_states_are_the_constant(self):
        assert POSE_STATES == ("given", "rough", "unknown")
        with pytest.raises(ValueError, match="expected a pose state among"):
            ObjectModel("A", "block", np.eye(4), pose_state="guessed")

    def test_states_compare(self):
        """A rough pose is not the given pose it starts from: the models differ."""
        rough = parse_assembly(HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0, 0], rough: true}}}}\n")
        given_ = parse_assembly(HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0, 0]}}}}\n")
        assert rough != given_
        assert parse_assembly(HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0, 0], rough: false}}}}\n") == given_

    def test_a_rigid_assembly_may_be_marked_and_its_parts_follow(self):
        """The parts of an unknown rigid assembly keep their poses in it; the assembly alone is unsolved."""
        text = (HEAD + "  G:\n    pose: solve\n    parts:\n"
                f"      P: {{{BLOCK}}}\n      Q: {{{BLOCK}, pose: {{xyz: [0, 0, 10]}}}}\n"
                f"  F: {{{BLOCK}, stationary: true, pose: {{xyz: [50, 0, 0]}}}}\n"
                "relations:\n  - against: [P.bottom, F.top]\n")
        model = parse_assembly(text)
        assert model.unsolved == ("G",)
        assert model.objects["G"].rigid
        assert model.body2world["Q"][2, 3] == 10


class TestRefusals:
    """A marking where none may be, or a wrong one, is refused at its place."""

    @pytest.mark.parametrize("case", list(REFUSALS), ids=list(REFUSALS))
    def test_refused_at_its_place(self, case):
        assert problems(REFUSALS[case]) == REFUSED[case]
        assert problems(REFUSALS[case], relations_must_hold=False) == REFUSED[case]

    def test_every_case_has_an_expectation(self):
        assert set(REFUSALS) == set(REFUSED)

    def test_the_pose_keys_name_rough(self):
        """An unknown key in an object's pose lists rough among the allowed."""
        assert problems(HEAD + f"  A: {{{BLOCK}, pose: {{xyz: [1, 0, 0], guess: true}}}}\n") == [
            "f.yaml:3:64: unknown key 'guess' in the pose of A (allowed: xyz, rpy, matrix, rough)"]

    def test_other_problems_are_reported_beside(self):
        """A refused marking does not hide the other problems of the file, which stay in file order."""
        text = HEAD + f"  F: {{{BLOCK}, stationary: true, pose: solve}}\n  A: {{shape: block}}\n"
        assert problems(text) == ["f.yaml:3:65: 'pose: solve' on F: a stationary object's pose must be given",
                                  "f.yaml:4:6: missing key 'size' in object A (block)"]

    def test_marking_refusal_is_public(self):
        """The loader's reasons, asked of a loaded model: which objects may be marked, and why not."""
        model = load_assembly(EXAMPLES / "hinge.yaml")
        assert marking_refusal(model.objects, "FRAME", "pose: solve") == (
            "'pose: solve' on FRAME: a stationary object's pose must be given")
        assert marking_refusal(model.objects, "HINGE", "rough: true").startswith(
            "'rough: true' on HINGE: HINGE is an assembly that is not rigid")
        markable = [n for n in model.objects if marking_refusal(model.objects, n, "pose: solve") is None]
        assert markable == ["LEAF1", "LEAF2", "PIN"]


class TestRelationsOfUnplacedObjects:
    """Relations naming an object whose pose is rough or unknown need not hold yet."""

    def test_not_checked(self):
        """B2's rough pose is not on B1 (whose pose is unknown), and nothing is refused."""
        model = parse_assembly(STATES)
        assert [str(r) for r in model.relations] == [
            "B1.bottom against FLOOR.top", "B2.bottom against B1.top", "B3.bottom against FLOOR.top",
            "B4.bottom against FLOOR.top"]
        assert relation_misses(model, model.relations[1])  # it does not hold, and was kept

    def test_relations_between_given_poses_are_checked_still(self):
        text = STATES.replace("[40, 0, 5]", "[40, 0, 6]")
        assert problems(text) == ["f.yaml:11:5: B3.bottom against FLOOR.top: faces are 1 apart (must touch)"]

    def test_the_parts_of_an_unknown_assembly_are_not_checked(self):
        text = (HEAD + "  G:\n    pose: {xyz: [3, 3, 3], rough: true}\n    parts:\n"
                f"      P: {{{BLOCK}}}\n"
                f"  F: {{{BLOCK}, stationary: true, pose: {{xyz: [50, 0, 0]}}}}\n"
                "relations:\n  - against: [P.bottom, F.top]\n")
        assert parse_assembly(text).unsolved == ("G",)

    def test_sizes_that_can_never_fit_are_refused_still(self):
        """No pose makes a shaft fit a hole too small for it: refused even when the shaft's pose is unknown."""
        text = (HEAD + "  H:\n    shape: block\n    size: [10, 10, 10]\n    stationary: true\n    features:\n"
                "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 5}\n"
                "  S: {shape: cylinder, radius: 2.5, length: 10, pose: solve}\n"
                "relations:\n  - fit: [S.shaft, H.h]\n")
        expected = ["f.yaml:11:5: S.shaft fits H.h: the shaft's radius 2.5 exceeds the hole's 2 by 0.5"]
        assert problems(text) == expected
        assert problems(text.replace("pose: solve", "pose: {xyz: [9, 9, 9]}"), relations_must_hold=False) == expected


#: Two blocks on a floor, the second nudged off the first, and a peg beside its hole.
NUDGED = """\
assembly: nudged
clearance: 0.5
objects:
  FLOOR:
    shape: block
    size: [100, 100, 10]
    pose: {xyz: [0, 0, -5]}
    stationary: true
    features:
      h: {kind: hole, at: [30, 0, 5], axis: [0, 0, 1], radius: 2, depth: 5}
  B1: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 15.5], rpy: [0, 0, 3]}}
  PEG: {shape: cylinder, radius: 1.8, length: 10, pose: {xyz: [31, 0, 3]}}
relations:
  - against: [B1.bottom, FLOOR.top]
  - against: [B2.bottom, B1.top]
  - fit: [PEG.shaft, FLOOR.h]
"""


class TestLenientLoad:
    """``relations_must_hold=False``: a relation that does not hold is kept; every other check stays."""

    def test_strict_refuses_each_miss_as_a_relation_miss(self):
        with pytest.raises(LoadError) as info:
            parse_assembly(NUDGED, "n.yaml")
        assert [str(p) for p in info.value.problems] == [
            "n.yaml:16:5: B2.bottom against B1.top: faces are 0.5 apart (must touch)",
            "n.yaml:17:5: PEG.shaft fits FLOOR.h: axes are 1 apart",
        ]
        assert all(isinstance(p, RelationMiss) for p in info.value.problems)

    def test_lenient_keeps_them(self):
        model = parse_assembly(NUDGED, "n.yaml", relations_must_hold=False)
        assert [str(r) for r in model.relations] == [
            "B1.bottom against FLOOR.top", "B2.bottom against B1.top", "PEG.shaft fits FLOOR.h (circular)"]
        assert model.unsolved == ()
        assert [relation_misses(model, r) for r in model.relations] == [
            [], ["faces are 0.5 apart (must touch)"], ["axes are 1 apart"]]

    def test_other_checks_stay(self):
        """A second relation between the same features is refused leniently too; so is an unknown key."""
        again = NUDGED + "  - fit: [PEG.shaft, FLOOR.h]\n"
        assert problems(again, relations_must_hold=False) == [
            "f.yaml:18:5: PEG.shaft fits FLOOR.h (circular): a second relation between PEG.shaft and FLOOR.h "
            "(first stated at line 17, column 5)"]
        assert problems(NUDGED.replace("stationary: true", "stationary: true\n    colour: red"),
                        relations_must_hold=False) == [
            "f.yaml:9:5: unknown key 'colour' in object FLOOR (block) "
            "(allowed: shape, size, pose, stationary, features)"]

    @pytest.mark.parametrize("change, miss", [
        (("radius: 1.8", "radius: 2.2"), "the shaft's radius 2.2 exceeds the hole's 2 by 0.2"),
        (("clearance: 0.5", "clearance: 0.1"), "the hole's radius 2 exceeds the shaft's 1.8 by 0.2, "
                                               "more than the clearance 0.1 allows"),
    ], ids=["too-large", "too-loose"])
    def test_sizes_that_fit_in_no_pose_are_no_relation_miss(self, change, miss):
        """A shaft too large for its hole, or too loose in it, fails in every pose: refused leniently too,
        and strictly not as a RelationMiss (moving the bodies cannot mend it)."""
        text = NUDGED.replace(*change)
        with pytest.raises(LoadError) as info:
            parse_assembly(text, "n.yaml")
        peg = [p for p in info.value.problems if "PEG" in p.message]
        assert len(peg) == 1 and not isinstance(peg[0], RelationMiss)
        assert peg[0].message == f"PEG.shaft fits FLOOR.h: axes are 1 apart, {miss}"
        assert problems(text, relations_must_hold=False) == [f"f.yaml:17:5: PEG.shaft fits FLOOR.h: {miss}"]

    def test_load_assembly_takes_the_keyword(self, tmp_path):
        path = tmp_path / "n.yaml"
        path.write_text(NUDGED)
        with pytest.raises(LoadError):
            load_assembly(path)
        assert len(load_assembly(path, relations_must_hold=False).relations) == 3


class TestRelationMisses:
    """relation_misses asks a relation exactly as the loader does."""

    def test_the_loaders_own_words(self):
        """What the strict loader says of each miss is the relation and relation_misses' words."""
        model = parse_assembly(NUDGED, "n.yaml", relations_must_hold=False)
        with pytest.raises(LoadError) as info:
            parse_assembly(NUDGED, "n.yaml")
        assert [p.message for p in info.value.problems] == [
            f"{r.first} {VERBS[r.kind]} {r.second}: " + ", ".join(relation_misses(model, r))
            for r in model.relations if relation_misses(model, r)]

    @pytest.mark.parametrize("clearances, holds", [
        (("", ""), False),                         # the shaft 0.2 thinner than its hole: clearance 0 refuses
        (("clearance: 0.3\n", ""), True),          # the file's
        (("", ", clearance: 0.3"), True),          # the fit's own
        (("clearance: 0.3\n", ", clearance: 0.1"), False),  # the fit's own, before the file's
    ], ids=["none", "the-files", "the-fits", "the-fits-first"])
    def test_the_fits_own_clearance_or_else_the_files(self, clearances, holds):
        file_clearance, own = clearances
        text = (f"assembly: t\n{file_clearance}objects:\n"
                "  H:\n    shape: block\n    size: [10, 10, 10]\n    features:\n"
                "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 5}\n"
                "  S: {shape: cylinder, radius: 1.8, length: 10, pose: {xyz: [0, 0, 9]}}\n"
                f"relations:\n  - fit: {{shaft: S.shaft, hole: H.h{own}}}\n")
        if holds:
            model = parse_assembly(text)
            assert relation_misses(model, model.relations[0]) == []
        else:
            with pytest.raises(LoadError, match="more than the clearance"):
                parse_assembly(text)

    def test_in_moved_poses(self):
        """Asked of a model whose bodies moved (the solver's question), with the file's tolerance."""
        model = parse_assembly(NUDGED, relations_must_hold=False)
        moved = {**model.body2world, "B2": transform_from_xyz_rpy([0, 0, 15])}
        assert relation_misses(dataclasses.replace(model, body2world=moved), model.relations[1]) == []
        wide = parse_assembly(NUDGED.replace("clearance: 0.5", "clearance: 0.5\ntolerance: {linear: 0.6, angular: 5}"),
                              relations_must_hold=False)
        assert relation_misses(wide, wide.relations[1]) == []

    def test_attached_always_holds(self):
        model = parse_assembly(HEAD + f"  A: {{{BLOCK}}}\n  B: {{{BLOCK}, pose: solve}}\n"
                               "relations:\n  - attached: [A, B]\n")
        assert relation_misses(model, model.relations[0]) == []

    @pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.name)
    def test_every_relation_of_every_example_holds(self, path):
        model = load_assembly(path)
        assert all(relation_misses(model, r) == [] for r in model.relations)


# -- writing ---------------------------------------------------------------------------


def mark_poses(text: str, marks: dict[str, str | tuple[str, list[float]]]) -> str:
    """``text`` with each object of ``marks`` marked: ``"solve"``, ``"rough"`` (its pose kept), or
    ``("rough", [dx, dy, dz])`` (its pose moved by that much, so that its relations may not hold);
    ``("given", [dx, dy, dz])`` moves a pose and leaves it given."""
    data = yaml.safe_load(text)
    stack = [data["objects"]]
    while stack:
        table = stack.pop()
        for name, spec in table.items():
            stack.append(spec.get("parts", {}))
            if name not in marks:
                continue
            mark = marks[name]
            if mark == "solve":
                spec["pose"] = "solve"
                continue
            pose = copy.deepcopy(spec.get("pose", {}))
            if isinstance(mark, tuple):
                if "matrix" in pose:
                    for i in range(3):
                        pose["matrix"][i][3] += mark[1][i]
                else:
                    pose["xyz"] = [v + d for v, d in zip(pose.get("xyz", [0, 0, 0]), mark[1], strict=True)]
            if mark == "rough" or mark[0] == "rough":
                pose["rough"] = True
            spec["pose"] = pose
    return yaml.safe_dump(data, sort_keys=False)


def markable(model: AssemblyModel) -> list[str]:
    """The objects of ``model`` whose pose may be marked, in file order."""
    return [n for n in model.objects if marking_refusal(model.objects, n, "pose: solve") is None]


def assert_round_trip(text: str) -> AssemblyModel:
    """``text`` loads leniently, and what the writer makes of it loads back equal, a fixed point of the writer."""
    model = parse_assembly(text, "in.yaml", relations_must_hold=False)
    dumped = dump_assembly(model)
    again = parse_assembly(dumped, "out.yaml", relations_must_hold=False)
    assert again == model
    assert again.unsolved == model.unsolved
    for name in model.objects:
        assert np.array_equal(again.body2world[name], model.body2world[name]), name
    assert dump_assembly(again) == dumped
    return again


class TestWriter:
    """``pose: solve`` and ``rough: true`` are written back as read."""

    def test_the_states_are_written(self):
        dumped = dump_assembly(parse_assembly(STATES))
        objects = yaml.safe_load(dumped)["objects"]
        assert objects["B1"]["pose"] == "solve"
        assert objects["B2"]["pose"] == {"xyz": [3, 0, 17], "rpy": [0, 0, 10], "rough": True}
        assert objects["B3"]["pose"] == {"xyz": [40, 0, 5]}
        assert objects["B4"]["pose"]["rough"] is True and "matrix" in objects["B4"]["pose"]
        assert "  B1: {shape: block, size: [10, 10, 10], pose: solve}\n" in dumped
        assert_round_trip(STATES)

    def test_a_rough_identity_is_written_as_rough_alone(self):
        dumped = dump_assembly(parse_assembly(HEAD + f"  A: {{{BLOCK}, pose: {{rough: true}}}}\n"))
        assert yaml.safe_load(dumped)["objects"]["A"]["pose"] == {"rough": True}

    @pytest.mark.parametrize("state", ["solve", "rough", "nudged"])
    @pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.name)
    def test_every_example_with_every_markable_pose_marked(self, path, state):
        """Each example with all the objects that may be marked marked so (rough ones moved, or not)."""
        text = path.read_text()
        names = markable(load_assembly(path))
        mark: str | tuple[str, list[float]] = {"solve": "solve", "rough": "rough"}.get(state, ("rough", [0.5, -1, 2]))
        marked = mark_poses(text, dict.fromkeys(names, mark))
        again = assert_round_trip(marked)
        assert list(again.unsolved) == [n for n in again.objects if n in names]
        assert_round_trip(text)


@settings(max_examples=25)
@given(generated_files(), st.data())
def test_any_subset_marked_loads_leniently_and_round_trips(generated, data):
    """Generated assemblies with any subset of the objects that may be marked marked unknown or rough
    (a rough one maybe moved off its relations), and maybe a given body nudged off too: each loads
    leniently, lists its unsolved objects in file order, and dumps and loads back equal."""
    text = generated[0]
    names = markable(parse_assembly(text))
    chosen = data.draw(st.lists(st.sampled_from(names), unique=True)) if names else []
    shift = st.lists(st.floats(-2, 2).map(lambda v: round(v, 3)), min_size=3, max_size=3)
    marks = {n: data.draw(st.one_of(st.just("solve"), st.just("rough"), st.tuples(st.just("rough"), shift)))
             for n in chosen}
    rest = [n for n in names if n not in chosen]
    if rest and data.draw(st.booleans()):
        marks[data.draw(st.sampled_from(rest))] = ("given", data.draw(shift))
    marked = mark_poses(text, marks)
    model = assert_round_trip(marked)
    assert set(model.unsolved) == set(chosen)
    assert list(model.unsolved) == [n for n in model.objects if n in chosen]

