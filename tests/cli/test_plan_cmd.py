"""``kr plan``: the steps that build a product, its --json and -o documents, the exploded file ``kr run`` rebuilds it from, the tree, the interlock, bad input."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml

from kr.model.assembly import AssemblyModel, Relation
from kr.model.loader import load_assembly
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

HOOKS = str(EXAMPLES / "plan" / "hooks.yaml")
RING = str(EXAMPLES / "plan" / "ring-trapped.yaml")
ROOFED = str(EXAMPLES / "plan" / "hooks-roofed.yaml")
PIN_PLATE = str(EXAMPLES / "solve" / "pin-plate.yaml")
CASES = Path(__file__).resolve().parents[1] / "kr" / "plan" / "cases"

#: A number as the text prints a distance.
_NUMBER = r"\d+(?:\.\d+)?"

#: B stands 2 above the floor its relation says it is against.
LOOSE = """\
assembly: loose
objects:
  FLOOR: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 7]}}
relations:
  - against: [B.bottom, FLOOR.top]
"""

#: Two problems, each at its place.
BROKEN = "assembly: bad\nobjects:\n  B1: {shape: block}\n  B2: {shape: block, size: [0, 20, 20]}\n"


@pytest.fixture(scope="module")
def bolted(tmp_path_factory) -> str:
    """The bolted joint assembled: ``kr run examples/bolted-joint.yaml --save``."""
    out = tmp_path_factory.mktemp("bolted") / "bolted.yaml"
    result = run("run", str(EXAMPLES / "bolted-joint.yaml"), "--save", str(out))
    assert result.exit_code == 0, result.output
    return str(out)


@pytest.fixture(scope="module")
def gearbox(tmp_path_factory) -> str:
    """The gearbox assembled: ``kr run examples/gearbox.yaml --save``."""
    out = tmp_path_factory.mktemp("gearbox") / "gearbox.yaml"
    result = run("run", str(EXAMPLES / "gearbox.yaml"), "--save", str(out))
    assert result.exit_code == 0, result.output
    return str(out)


def relation_key(model: AssemblyModel, rel: Relation) -> tuple[object, ...]:
    """What a relation says, whichever way round a symmetric one is written (with its clearance, which
    ``kr.plan.check``, the oracle of ``--check``, leaves out: this one is kept independent of it)."""
    ends: object = frozenset((rel.first, rel.second)) if rel.kind in ("against", "attached") \
        else (rel.first, rel.second)
    return rel.kind, ends, rel.fit, rel.pitch, model.clearance_of(rel)


def assert_same_product(original: str, rebuilt: str) -> None:
    """The same objects at the same world poses (within the tolerance), and the same relations."""
    a, b = load_assembly(original), load_assembly(rebuilt)
    assert list(a.objects) == list(b.objects)
    tol = a.tolerance
    for name in a.objects:
        assert np.allclose(a.body2world[name][:3, :3], b.body2world[name][:3, :3], rtol=0, atol=tol.angular), name
        assert np.allclose(a.body2world[name][:3, 3], b.body2world[name][:3, 3], rtol=0, atol=tol.linear), name
    assert Counter(relation_key(a, r) for r in a.relations) == Counter(relation_key(b, r) for r in b.relations)


class TestText:
    """The text report: a head line, each step with what it makes and its tasks, the measure."""

    def test_hooks(self):
        result = run("plan", HOOKS)
        assert result.exit_code == 0, result.output
        lines = result.output.splitlines()
        assert lines[0] == f"{HOOKS}: 2 steps build hooks onto BOX"
        assert re.fullmatch(rf"  1\. Y comes -y, {_NUMBER} from where it waits  "
                            r"\[builds the subassembly of step 2\]", lines[1]), lines[1]
        assert lines[2:4] == ["       makes XB.bottom against YA.top", "       makes YB.bottom against XA.top"]
        assert re.fullmatch(r"       task  move: \{object: Y, by: \{xyz: \[0, -[\d.]+, 0\]\}\}", lines[4]), lines[4]
        assert re.fullmatch(rf"  2\. X \+ Y comes -z, {_NUMBER} from where it waits", lines[7]), lines[7]
        assert re.fullmatch(r"       task  move: \{object: X, with: \[Y\], by: \{xyz: \[0, 0, -[\d.]+\]\}\}",
                            lines[10]), lines[10]
        assert lines[-1] == "measure: 0 turns of the base, 6 tasks, 1 subassembly built apart, nested 1 deep"
        assert "tree:" not in lines and "written:" not in result.output

    def test_the_bolted_joint_as_worked_by_hand(self, bolted):
        """The top plate down onto the base, the bolt down through both, the nut up onto the shank."""
        result = run("plan", bolted)
        assert result.exit_code == 0, result.output
        heads = [line for line in result.output.splitlines() if re.match(r"  \d\. ", line)]
        assert [re.sub(r", [\d.]+ from where it waits$", "", h) for h in heads] == [
            "  1. TOP comes -z", "  2. BOLT comes -z", "  3. NUT comes +z"]
        assert "       makes SHANK.shaft fits NUT.H (circular)" in result.output
        assert "       task  insert: {shaft: SHANK.shaft, hole: NUT.H, depth: 20, moving: hole}" in result.output
        assert result.output.splitlines()[-1] == \
            "measure: 1 turn of the base, 6 tasks, 0 subassemblies built apart, nested 0 deep"

    def test_tree(self):
        """--tree adds the tree after the measure: X + Y built apart, then joined to the box at step 2."""
        plain = run("plan", HOOKS).output.splitlines()
        result = run("plan", HOOKS, "--tree")
        assert result.exit_code == 0, result.output
        lines = result.output.splitlines()
        assert lines[: len(plain)] == plain
        tree = lines[len(plain):]
        assert tree == ["tree:", "  BOX", "    2. + the subassembly below", "        X", "          1. + Y"]

    def test_a_tower_is_one_line(self):
        """Paper Fig. 17 stacked on B4: each step adds to the product's line; B5, placed touching nothing, is joined."""
        lines = run("plan", str(EXAMPLES / "fig17.yaml"), "--tree").output.splitlines()
        assert lines[lines.index("tree:"):] == [
            "tree:", "  B4", "    2. + B2, joining B5 (placed at step 1)", "    3. + B1", "    4. + B3"]
        assert lines[lines.index("tree:") - 1].endswith("0 subassemblies built apart, nested 0 deep")

    def test_the_base_is_one_line_naming_every_stationary_unit(self):
        lines = run("plan", str(CASES / "washer.yaml"), "--tree").output.splitlines()
        assert lines[lines.index("tree:"):] == ["tree:", "  STAND + POST + PIN", "    1. + FLAT", "    2. + WASHER"]
        data = json.loads(run("plan", str(CASES / "hooks-lamp.yaml"), "--json").stdout)
        assert data["base"] == ["BOX", "LAMP"] and data["tree"]["start"] == "BOX + LAMP"
        assert [a["step"] for a in data["tree"]["adds"]] == [2]  # no line beside it for the lamp

    def test_the_same_file_gives_the_same_plan(self):
        assert run("plan", HOOKS, "--json").output == run("plan", HOOKS, "--json").output


class TestJson:
    """``--json``: one document, every key present."""

    def test_keys_and_values(self):
        result = run("plan", HOOKS, "--json")
        assert result.exit_code == 0, result.output
        data = json.loads(result.stdout)
        assert list(data) == ["file", "assembly", "ok", "base", "steps", "measure", "tree", "cost", "exploded"]
        assert (data["file"], data["assembly"], data["ok"], data["base"], data["exploded"]) == (
            HOOKS, "hooks", True, ["BOX"], None)
        first, second = data["steps"]
        assert list(first) == ["step", "piece", "objects", "approach", "distance", "within", "makes", "tasks"]
        assert (first["step"], first["piece"], first["objects"], first["approach"], first["within"]) == (
            1, ["Y"], ["Y", "YA", "YB"], [0.0, -1.0, 0.0], 2)
        assert first["makes"] == ["XB.bottom against YA.top", "YB.bottom against XA.top"]
        assert [next(iter(t)) for t in first["tasks"]] == ["move", "establish-against", "establish-against"]
        assert first["tasks"][0]["move"]["object"] == "Y"
        assert np.isclose(-first["tasks"][0]["move"]["by"]["xyz"][1], first["distance"], atol=1e-6)
        assert (second["piece"], second["approach"], second["within"]) == (["X", "Y"], [0.0, 0.0, -1.0], None)
        assert second["tasks"][0]["move"]["with"] == ["Y"]
        assert data["measure"] == {"turns": 0, "tasks": 6, "depth": 1, "parallel": 1}
        assert data["tree"] == {"start": "BOX", "step": 0, "adds": [{"step": 2, "units": [], "joins": [
            {"start": "X", "step": 0, "adds": [{"step": 1, "units": ["Y"], "joins": []}]}]}]}
        assert set(data["cost"]) == {"sweeps", "looks", "sets"}
        assert all(isinstance(v, int) and v >= 0 for v in data["cost"].values())
        assert result.stderr == ""

    def test_exploded_names_the_file_written(self, tmp_path):
        out = tmp_path / "apart.yaml"
        data = json.loads(run("plan", HOOKS, "--json", "--exploded", str(out)).stdout)
        assert data["exploded"] == str(out) and out.exists()


class TestPlanFile:
    """``-o PLAN.yaml``: the --json document, as YAML."""

    def test_equals_the_json_document(self, tmp_path):
        out, apart = tmp_path / "plan.yaml", tmp_path / "apart.yaml"
        result = run("plan", HOOKS, "-o", str(out), "--exploded", str(apart), "--json")
        assert result.exit_code == 0, result.output
        assert yaml.safe_load(out.read_text(encoding="utf-8")) == json.loads(result.stdout)

    def test_text_says_what_was_written(self, tmp_path):
        out, apart = tmp_path / "plan.yaml", tmp_path / "apart.yaml"
        result = run("plan", HOOKS, "-o", str(out), "--exploded", str(apart))
        assert result.exit_code == 0, result.output
        assert result.output.splitlines()[-2:] == [f"written: {out} (plan)", f"written: {apart} (exploded)"]
        data = yaml.safe_load(out.read_text(encoding="utf-8"))
        assert data["exploded"] == str(apart) and data == json.loads(run("plan", HOOKS, "--json", "--exploded",
                                                                          str(apart)).stdout)


class TestExploded:
    """``--exploded OUT.yaml``: the parts laid apart with the steps as tasks; ``kr run OUT.yaml --save`` rebuilds."""

    def rebuild(self, tmp_path: Path, file: str) -> Path:
        apart, done = tmp_path / "apart.yaml", tmp_path / "done.yaml"
        planned = run("plan", file, "--exploded", str(apart))
        assert planned.exit_code == 0, planned.output
        built = run("run", str(apart), "--save", str(done))
        assert built.exit_code == 0, built.output
        return done

    @pytest.mark.parametrize("name", ["plan/hooks.yaml", "fig17.yaml", "fig05-b4.yaml", "door.yaml",
                                      "bolted-joint-nut.yaml", "piston.yaml"])
    def test_rebuilds_an_example(self, tmp_path, name):
        file = str(EXAMPLES / name)
        assert_same_product(file, str(self.rebuild(tmp_path, file)))

    @pytest.mark.parametrize("name", ["foil.yaml", "washer.yaml"])
    def test_rebuilds_a_thin_part_that_waits_further_than_one_sweep(self, tmp_path, name):
        """The thin part comes in shares kr run sweeps (tests/kr/plan/cases): a move, then the relation's task."""
        file = str(CASES / name)
        planned = run("plan", file)
        assert planned.exit_code == 0, planned.output
        assert "       task  move: {object: " in planned.output
        assert_same_product(file, str(self.rebuild(tmp_path, file)))

    def test_a_subassembly_waits_clear_of_the_stationary_bodies(self, tmp_path):
        """hooks with a lamp (x 10..20, y 19.5..23.5, z 28..38) where Y would wait beside X: no block waits in it."""
        file = str(CASES / "hooks-lamp.yaml")
        apart = tmp_path / "apart.yaml"
        assert run("plan", file, "--exploded", str(apart)).exit_code == 0
        model = load_assembly(apart)
        lamp_low, lamp_high = np.array([10, 19.5, 28]), np.array([20, 23.5, 38])
        for block, half in (("XA", 5), ("YA", 5), ("XB", (2.5, 5, 1)), ("YB", (2.5, 5, 1))):
            centre = model.body2world[block][:3, 3]
            apart_on = (centre + half <= lamp_low) | (centre - half >= lamp_high)
            assert apart_on.any(), (block, centre)  # a separating axis: the block is not in the lamp
        assert_same_product(file, str(self.rebuild(tmp_path, file)))

    def test_rebuilds_the_bolted_joint(self, tmp_path, bolted):
        assert_same_product(bolted, str(self.rebuild(tmp_path, bolted)))

    def test_rebuilds_the_gearbox(self, tmp_path, gearbox):
        assert_same_product(gearbox, str(self.rebuild(tmp_path, gearbox)))

    def test_the_parts_are_apart_and_the_tasks_are_the_steps(self, tmp_path):
        """The exploded hooks: no relation left (every one is made by a step), the plan's tasks in order."""
        apart = tmp_path / "apart.yaml"
        data = json.loads(run("plan", HOOKS, "--json", "--exploded", str(apart)).stdout)
        exploded = yaml.safe_load(apart.read_text(encoding="utf-8"))
        assert "relations" not in exploded or exploded["relations"] == []
        assert exploded["tasks"] == [task for step in data["steps"] for task in step["tasks"]]
        checked = run("check", str(apart))
        assert checked.exit_code == 0, checked.output
        assert load_assembly(apart).body2world["X"][2, 3] > 20  # waiting above the box

    def test_the_exploded_file_is_written_before_the_plan(self, tmp_path):
        """When -o cannot be written, --exploded has been (as kr run's --save before --program)."""
        apart = tmp_path / "apart.yaml"
        result = run("plan", HOOKS, "--exploded", str(apart), "-o", str(tmp_path / "missing" / "plan.yaml"))
        assert result.exit_code == 2 and apart.exists()


class TestInterlocked:
    """No sequence: exit 1, the interlocked units and what holds each, nothing written."""

    def test_text(self):
        result = run("plan", RING)
        assert result.exit_code == 1, result.output
        assert result.output.splitlines() == [
            f"{RING}: no assembly sequence: RING interlocked",
            " * RING: blocked +z by SHAFT (COLLAR2); -z by SHAFT (COLLAR1)",
            "nothing written",
        ]

    def test_json(self):
        result = run("plan", RING, "--json")
        assert result.exit_code == 1, result.output
        assert json.loads(result.stdout) == {
            "file": RING, "ok": False, "interlocked": ["RING"], "gave_up": False,
            "stuck": [{"unit": "RING", "held": [], "blocked": [
                {"way": [0.0, 0.0, 1.0], "by": [{"unit": "SHAFT", "body": "COLLAR2"}]},
                {"way": [0.0, 0.0, -1.0], "by": [{"unit": "SHAFT", "body": "COLLAR1"}]}]}],
            "clashes": []}

    def test_two_hooks_under_a_roof(self):
        """Each hook is held by the other and the box: both named, each blocked by the other's solids."""
        result = run("plan", ROOFED, "--json")
        assert result.exit_code == 1, result.output
        data = json.loads(result.stdout)
        assert data["interlocked"] == ["X", "Y"] and [s["unit"] for s in data["stuck"]] == ["X", "Y"]
        x = data["stuck"][0]
        assert {"unit": "Y", "body": "YA"} in next(b["by"] for b in x["blocked"] if b["way"] == [1.0, 0.0, 0.0])

    def test_bodies_that_interpenetrate_are_refused_before_any_search(self, tmp_path):
        """The gearbox as its file gives it, the key lying across the shaft's end: the pair named with its depth."""
        gearbox = str(EXAMPLES / "gearbox.yaml")
        apart = tmp_path / "apart.yaml"
        result = run("plan", gearbox, "--exploded", str(apart))
        assert result.exit_code == 1, result.output
        assert result.output.splitlines() == [
            f"{gearbox}: no assembly sequence: bodies interpenetrate where they are, and no fit joins them",
            " * KEY and SHAFT interpenetrate by 3",
            "nothing written",
        ]
        assert not apart.exists()
        data = json.loads(run("plan", gearbox, "--json").stdout)
        assert (data["ok"], data["stuck"], data["clashes"]) == (False, [], [{"bodies": ["KEY", "SHAFT"], "depth": 3.0}])
        assert sorted(data["interlocked"]) == ["KEY", "SHAFT"]

    def test_with_dash_stdout_holds_no_text(self):
        """-o - keeps stdout for the plan's document: when there is none, it stays empty; the refusal is on stderr."""
        result = run("plan", RING, "-o", "-")
        assert result.exit_code == 1
        assert result.stdout == ""
        assert result.stderr.splitlines() == [
            f"{RING}: no assembly sequence: RING interlocked",
            " * RING: blocked +z by SHAFT (COLLAR2); -z by SHAFT (COLLAR1)",
            "nothing written",
        ]

    def test_nothing_is_written(self, tmp_path):
        """-o and --exploded are neither made nor touched."""
        old = tmp_path / "plan.yaml"
        old.write_text("old: plan\n")
        apart = tmp_path / "apart.yaml"
        result = run("plan", RING, "-o", str(old), "--exploded", str(apart))
        assert result.exit_code == 1, result.output
        assert old.read_text() == "old: plan\n" and not apart.exists()


class TestBadInput:
    """Exit 2, each problem at its place on stderr, nothing on stdout, no traceback, nothing written."""

    @staticmethod
    def refused(*args: str) -> list[str]:
        result = run(*args)
        assert result.exit_code == 2, result.output
        assert result.stdout == "" and "Traceback" not in result.output
        return result.stderr.splitlines()

    def test_relations_that_do_not_hold(self, tmp_path):
        path = tmp_path / "loose.yaml"
        path.write_text(LOOSE)
        out = tmp_path / "plan.yaml"
        assert self.refused("plan", str(path), "-o", str(out)) == [
            f"error: {path}:6:5: B.bottom against FLOOR.top: faces are 2 apart (must touch)"]
        assert not out.exists()

    def test_an_unsolved_file_gets_the_kr_solve_advice(self):
        lines = self.refused("plan", PIN_PLATE)
        assert lines[0] == (f"error: {PIN_PLATE}:25:11: PLATE's pose is unknown (pose: solve): "
                            f"run 'kr solve {PIN_PLATE}' to place it")
        assert len(lines) == 2 and lines[1].startswith(f"error: {PIN_PLATE}:32:11: CAP's pose is unknown")

    def test_a_bad_file_is_refused_at_its_places(self, tmp_path):
        path = tmp_path / "bad.yaml"
        path.write_text(BROKEN)
        assert self.refused("plan", str(path), "--tree") == [
            f"error: {path}:3:7: missing key 'size' in object B1 (block)",
            f"error: {path}:4:29: expected the size of B2[0] to be positive, got 0"]

    def test_a_missing_file(self, tmp_path):
        missing = str(tmp_path / "no-such.yaml")
        assert self.refused("plan", missing) == [f"error: {missing}: No such file or directory"]

    @pytest.mark.parametrize("option", ["-o", "--exploded"])
    def test_into_a_missing_folder(self, tmp_path, option):
        out = tmp_path / "missing" / "out.yaml"
        assert self.refused("plan", HOOKS, option, str(out)) == [
            f"error: {out}: not written: No such file or directory (no file was made)"]

    @pytest.mark.parametrize("spelling", ["same", "dotted", "linked"])
    def test_plan_and_exploded_into_one_file(self, tmp_path, monkeypatch, spelling):
        """A usage error naming both options before any work: FILE is not even read, nothing is written."""
        monkeypatch.chdir(tmp_path)
        (tmp_path / "sub").mkdir()
        if spelling == "linked":
            (tmp_path / "link.yaml").symlink_to(tmp_path / "out.yaml")
        other = {"same": "out.yaml", "dotted": "sub/../out.yaml", "linked": "link.yaml"}[spelling]
        result = run("plan", str(tmp_path / "no-such.yaml"), "-o", "out.yaml", "--exploded", other)
        assert result.exit_code == 2, result.output
        assert result.stdout == ""
        assert result.stderr.startswith(f"error: -o out.yaml and --exploded {other} name the same file")
        assert not (tmp_path / "out.yaml").exists()

    def test_json_error_document(self, tmp_path):
        path = tmp_path / "loose.yaml"
        path.write_text(LOOSE)
        result = run("plan", str(path), "--json")
        assert result.exit_code == 2
        error = json.loads(result.stdout)["error"]
        assert (error["type"], error["file"], error["line"], error["column"]) == ("LoadError", str(path), 6, 5)
