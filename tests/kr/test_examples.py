"""Every example assembly loads, round-trips through the writer and has the counts its header says."""

from __future__ import annotations

import re

import numpy as np
import pytest

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_assembly
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from kr.motion.ranges import ranges
from tests.conftest import EXAMPLES, assert_same_within_tolerance, noisy_numbers
from tests.kr.example_answers import ANSWERS, GROUP_ORDERS, RANGE_ANSWERS, SAVED_ANSWERS, TASK_OUTCOMES

FILES = sorted(EXAMPLES.glob("*.yaml")) + sorted(EXAMPLES.glob("joints/*.yaml")) + sorted(EXAMPLES.glob("curved/*.yaml")) \
    + sorted(EXAMPLES.glob("gears/*.yaml"))
COUNTS = re.compile(r"^# Counts: objects=(\d+) relations=(\d+) tasks=(\d+)$", re.MULTILINE)
CODES = {"FREE", "TPR", "TLR", "TL", "RL", "FIX", "STATIONARY", "HEL", "TPRP", "TPRL", "RP", "UNRESOLVED"}
#: The codes with an axis through a fit's or thread's hole (the curved contacts' points are a sphere's centre
#: or on a side's line, not on a fit's axis).
FIT_AXIS_CODES = ("TLR", "RL", "HEL")


def test_the_examples_are_there():
    """The paper's figures and our mechanisms are all present."""
    names = {f.stem for f in FILES}
    wanted = {"fig05", "fig05-b4", "fig06", "fig07a", "fig07b", "fig08", "fig09", "fig10", "fig11a",
              "fig11b", "fig15", "fig17", "hinge", "drawer", "piston",
              "bolted-joint", "bolted-joint-nut", "door", "door-past-frame", "gearbox",
              "door-hinge", "slider", "arm", "ball-joint", "lead-screw", "kinds"}
    assert wanted <= names


@pytest.mark.parametrize("path", FILES, ids=[f.name for f in FILES])
def test_example_loads_with_the_counts_its_header_says(path):
    """The header's Counts line matches the loaded model."""
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# "), "an example opens with a header comment"
    found = COUNTS.search(text)
    assert found, "the header has a Counts line"
    model = load_assembly(path)
    assert (len(model.objects), len(model.relations), len(model.tasks)) == tuple(map(int, found.groups()))


@pytest.mark.parametrize("path", FILES, ids=[f.name for f in FILES])
def test_example_round_trips_through_the_writer(path):
    """load(dump(load(f))) == load(f), and dumping again gives the same text."""
    model = load_assembly(path)
    text = dump_assembly(model)
    again = parse_assembly(text, "dumped.yaml")
    assert again == model
    assert [r.listed_in for r in again.relations] == [r.listed_in for r in model.relations]
    for name in model.objects:
        assert np.array_equal(again.body2world[name], model.body2world[name])
    assert dump_assembly(again) == text


@pytest.mark.parametrize("path", [f for f in FILES if load_assembly(f).tasks], ids=lambda f: f.name)
def test_example_run_saves_without_noise_and_loads_back(path):
    """After its tasks, the state saved (tasks not done kept) has round numbers and loads back within tolerance."""
    kb = KnowledgeBase(load_assembly(path))
    left = tuple(task for task in kb.model.tasks if run_task(kb, task).status != "done")
    model = kb.to_model(left)
    text = dump_assembly(model)
    assert noisy_numbers(text) == []
    again = parse_assembly(text, "saved.yaml")
    assert_same_within_tolerance(model, again)
    assert dump_assembly(again) == text


def _header(file: str) -> str:
    return (EXAMPLES / file).read_text(encoding="utf-8").split("\nassembly:")[0]


ALL_ANSWERS = ANSWERS + SAVED_ANSWERS


@pytest.mark.parametrize("answer", ALL_ANSWERS,
                         ids=[f"{a['file']}:{'+'.join(a['bodies'])}:{a['rules']}" for a in ALL_ANSWERS])
def test_answer_names_a_real_file_and_bodies(answer):
    """Each answer is well formed and names bodies of its example."""
    model = load_assembly(EXAMPLES / answer["file"])
    assert {"file", "bodies", "rules", "code", "cv", "point", "note"} <= set(answer)
    assert set(answer) <= {"file", "bodies", "rules", "code", "cv", "point", "note", "other_points", "pitch", "roll"}
    assert "pitch" not in answer or (answer["code"] == "HEL" and answer["pitch"] > 0)
    assert ("roll" in answer) == (answer["code"] == "TPRL")
    assert answer["point"] is not None or "other_points" not in answer
    assert set(answer["bodies"]) <= set(model.objects)
    assert answer["rules"] in ("default", "paper")
    assert answer["code"] in CODES
    has_axis = answer["code"] in ("TLR", "RL", "HEL", "TPRP", "TPRL", "RP")
    assert (answer["point"] is not None) == has_axis
    assert (answer["cv"] is not None) == (answer["code"] in ("TPR", "TLR", "TL", "RL", "HEL", "TPRP", "TPRL"))
    if answer["cv"] is not None:
        assert np.isclose(np.linalg.norm(answer["cv"]), 1.0)
    assert answer["note"]


@pytest.mark.parametrize("answer", [a for a in ANSWERS if a["rules"] == "default"],
                         ids=[f"{a['file']}:{'+'.join(a['bodies'])}" for a in ANSWERS if a["rules"] == "default"])
def test_default_answer_is_in_its_examples_header(answer):
    """The answer agrees with the example's header, where the reader sees it."""
    header = _header(answer["file"])
    line = next((ln for ln in header.splitlines()
                 if re.search(rf"kr dof \S+ {' '.join(answer['bodies'])}\s+->", ln)), None)
    assert line is not None, f"{answer['file']} header names kr dof ... {' '.join(answer['bodies'])}"
    assert re.search(rf"->\s+{answer['code']}\b", line)


@pytest.mark.parametrize("answer", SAVED_ANSWERS, ids=[f"{a['file']}:{'+'.join(a['bodies'])}" for a in SAVED_ANSWERS])
def test_saved_answer_is_in_its_examples_header(answer):
    """An answer about the state after the tasks is in the header as ``kr dof saved.yaml BODIES -> CODE``."""
    assert answer["rules"] == "default"
    assert load_assembly(EXAMPLES / answer["file"]).tasks, "a saved state follows from tasks"
    header = _header(answer["file"])
    line = next((ln for ln in header.splitlines()
                 if re.search(rf"kr dof saved\.yaml {' '.join(answer['bodies'])}\s+->", ln)), None)
    assert line is not None, f"{answer['file']} header names kr dof saved.yaml {' '.join(answer['bodies'])}"
    assert re.search(rf"->\s+{answer['code']}\b", line)


@pytest.mark.parametrize("answer", [a for a in ANSWERS if a["code"] in FIT_AXIS_CODES],
                         ids=[f"{a['file']}:{'+'.join(a['bodies'])}:{a['rules']}" for a in ANSWERS
                              if a["code"] in FIT_AXIS_CODES])
def test_answer_point_is_on_a_fit_axis_of_the_example(answer):
    """An axis answer's line is the axis of one of the example's fits or threads."""
    model = load_assembly(EXAMPLES / answer["file"])
    cv = np.array(answer["cv"])
    axes = [(model.placed(r.second).origin, model.placed(r.second).axis) for r in model.relations
            if r.kind in ("fit", "thread")]
    for r in model.relations:  # a joint's axis, through its origin, in the first body's frame
        if r.kind == "joint" and r.joint is not None and r.joint.axis is not None:
            first = model.body2world[r.first]
            axes.append((first[:3, :3] @ r.joint.origin + first[:3, 3], first[:3, :3] @ r.joint.axis))
    for point in [answer["point"], *answer.get("other_points", [])]:
        on_some_axis = False
        for origin, axis in axes:
            w = np.array(point) - origin
            off = np.linalg.norm(w - np.dot(w, axis) * axis)
            if off < 1e-9 and np.linalg.norm(np.cross(axis, cv)) < 1e-9:
                on_some_axis = True
        assert on_some_axis, point


def test_every_paper_answer_has_a_default_one():
    """The paper's answers are given only beside the exact one they differ from."""
    default = {(a["file"], tuple(a["bodies"])): a for a in ANSWERS if a["rules"] == "default"}
    for a in ANSWERS:
        if a["rules"] == "paper":
            exact = default[(a["file"], tuple(a["bodies"]))]
            assert (exact["code"], exact["cv"]) != (a["code"], a["cv"])


def test_group_orders_and_task_outcomes_name_real_things():
    """The fig17 order starts at the body, grows by one at a time and covers every set once."""
    for entry in GROUP_ORDERS:
        model = load_assembly(EXAMPLES / entry["file"])
        order = entry["order"]
        assert order[0] == [entry["body"]]
        assert all(set(s) <= set(model.objects) and s[0] == entry["body"] for s in order)
        assert [len(s) for s in order] == sorted(len(s) for s in order)
        assert len({frozenset(s) for s in order}) == len(order)
    for entry in TASK_OUTCOMES:
        model = load_assembly(EXAMPLES / entry["file"])
        assert len(entry["statuses"]) == len(model.tasks)
        assert set(entry["statuses"]) <= {"done", "refused"}
        for key in ("motions", "angles", "translations"):
            if key in entry:
                assert [len(m) for m in entry[key]] == [len(m) for m in entry.get("motions", entry[key])]
                assert len(entry[key]) == len(model.tasks)


def _range_state(entry: dict) -> KnowledgeBase:
    kb = KnowledgeBase(load_assembly(EXAMPLES / entry["file"]))
    if entry["saved"]:
        left = tuple(task for task in kb.model.tasks if run_task(kb, task).status != "done")
        kb = KnowledgeBase(parse_assembly(dump_assembly(kb.to_model(left)), "saved.yaml"))
    return kb


@pytest.mark.parametrize("entry", RANGE_ANSWERS,
                         ids=[f"{e['file']}:{'+'.join(e['bodies'])}:{'saved' if e['saved'] else 'file'}"
                              for e in RANGE_ANSWERS])
def test_range_answers(entry):
    """``kr range`` of the joints' examples: each way's distance and stop as worked out in the header."""
    answer = ranges(_range_state(entry), entry["bodies"])
    got = [(f.plus.distance, f.plus.stop.kind, f.minus.distance, f.minus.stop.kind) for f in answer.freedoms]
    assert len(got) == len(entry["ways"]), entry["note"]
    for (plus, plus_stop, minus, minus_stop), want in zip(got, entry["ways"], strict=True):
        assert (plus_stop, minus_stop) == (want[1], want[3]), entry["note"]
        for distance, wanted in ((plus, want[0]), (minus, want[2])):
            assert distance == (pytest.approx(wanted, abs=1e-6) if wanted is not None else float("inf"))
    header = _header(entry["file"])
    name = "saved.yaml" if entry["saved"] else entry["file"].split("/")[-1]
    assert re.search(rf"kr range {re.escape(name)} {' '.join(entry['bodies'])}\s+->", header), entry["file"]
