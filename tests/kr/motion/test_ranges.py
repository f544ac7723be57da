"""The range of motion (kr.motion.ranges): each freedom of the examples, worked out by hand, and the laws
(moving by a range keeps every relation and collides with nothing; a little past it does not; the freedoms
span the allowed space; an assembly moved anywhere has the same ranges)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.twists import intersect
from kr.errors import UnknownBodyError
from kr.geometry.collision import SOLID_KINDS, penetration, solid_from_object
from kr.kb.domain import group_members, relation_kind
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.motion import range_sweep
from kr.motion.drivers import run_task
from kr.motion.freedoms import ROTATE, SCREW, TRANSLATE
from kr.motion.range_limits import outside_relations
from kr.motion.range_sweep import moving_set, slide_search
from kr.motion.ranges import (
    COLLISION,
    FACE_EDGE,
    FIT_END,
    SAMPLED,
    UNBOUNDED,
    WHOLE_TURN,
    Freedom,
    RangeAnswer,
    Way,
    ranges,
)
from tests.conftest import EXAMPLES


def kb_after(name: str, tasks: int = 0) -> KnowledgeBase:
    """The example ``name`` with its first ``tasks`` tasks carried out."""
    kb = KnowledgeBase.load(EXAMPLES / name)
    for i, task in enumerate(kb.model.tasks[:tasks]):
        outcome = run_task(kb, task, i)
        assert outcome.status == "done", outcome.reason
    return kb


def way(answer: RangeAnswer, kind: str, direction: tuple[float, float, float], sign: int) -> Way:
    """The way ``sign`` of the freedom of ``kind`` along ``direction``."""
    (freedom,) = [f for f in answer.freedoms if f.kind == kind and np.allclose(f.motion.direction, direction)]
    return freedom.plus if sign > 0 else freedom.minus


X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


def jamb_angle() -> float:
    """The door's swing from shut (its leaf along +x) to the jamb's corner (-6, -10), examples/door-past-frame.yaml:
    the leaf's front face, 2 from the axis, passes through it when 6 sin a - 10 cos a = -2."""
    return 180.0 - math.degrees(math.atan2(10.0, 6.0)) - math.degrees(math.asin(2.0 / math.sqrt(136.0)))


def hinge_angle() -> float:
    """LEAF2 (x -5..35, y -5..5 from the pin, examples/hinge.yaml) swung until its side face y = 5 meets the frame's
    corner (-10, 20) from the pin: 10 sin a + 20 cos a = 5, the far root."""
    return 180.0 - math.degrees(math.atan2(20.0, 10.0)) - math.degrees(math.asin(5.0 / math.sqrt(500.0)))


#: (file, tasks run first, bodies, code, [(kind, direction, sign, distance, stop kind, stop names)]).
#: Distances worked out by hand from the files' geometry (each file's header has the poses); a stop's names are
#: the solids of a collision, the relations of the others; an unbounded way has distance inf.
CASES = [
    ("fig07a.yaml", 0, ("B1",), "TPR", [
        # B1 x -15..15, y -10..10 between B2 (x -40..40) and B3 (x -25..35), both y -20..20.
        (TRANSLATE, X, +1, 50.0, FACE_EDGE, {"against:B3.bottom:B1.top"}),
        (TRANSLATE, X, -1, 40.0, FACE_EDGE, {"against:B3.bottom:B1.top"}),
        (TRANSLATE, Y, +1, 30.0, FACE_EDGE, {"against:B2.top:B1.bottom", "against:B3.bottom:B1.top"}),
        (TRANSLATE, Y, -1, 30.0, FACE_EDGE, {"against:B2.top:B1.bottom", "against:B3.bottom:B1.top"}),
        (ROTATE, Z, +1, math.inf, UNBOUNDED, set()),
        (ROTATE, Z, -1, math.inf, UNBOUNDED, set()),
    ]),
    ("fig06.yaml", 0, ("B1",), "TL", [
        # A block on a floor next to a wall: both faces it touches end 30 either way along y.
        (TRANSLATE, Y, +1, 30.0, FACE_EDGE, {"against:B2.top:B1.bottom", "against:B3.right:B1.left"}),
        (TRANSLATE, Y, -1, 30.0, FACE_EDGE, {"against:B2.top:B1.bottom", "against:B3.right:B1.left"}),
    ]),
    ("drawer.yaml", 0, ("DRAWER",), "TL", [
        # The drawer's front (x 60) meets the cabinet's back (x 100); its holes (mouths x 60, rods' tips x 0)
        # come off both rods at once 60 the other way.
        (TRANSLATE, X, +1, 40.0, COLLISION, {"BACK"}),
        (TRANSLATE, X, -1, 60.0, FIT_END, {"fit:ROD1.shaft:DRAWER.H1", "fit:ROD2.shaft:DRAWER.H2"}),
    ]),
    ("door.yaml", 4, ("DOOR",), "RL", [
        # Swung open -90: back to the stop is +90; on to the jamb, 111.09 from shut, is 21.09 more.
        (ROTATE, Z, +1, 90.0, COLLISION, {"STOP"}),
        (ROTATE, Z, -1, jamb_angle() - 90.0, COLLISION, {"JAMB"}),
    ]),
    ("door-past-frame.yaml", 0, ("DOOR",), "RL", [
        # Shut, the leaf's back touches the stop's front (no relation): not at all one way, 111.09 the other.
        (ROTATE, Z, +1, 0.0, COLLISION, {"STOP"}),
        (ROTATE, Z, -1, jamb_angle(), COLLISION, {"JAMB"}),
    ]),
    ("hinge.yaml", 0, ("LEAF2",), "RL", [
        (ROTATE, Z, +1, hinge_angle(), COLLISION, {"FRAME"}),
        (ROTATE, Z, -1, hinge_angle(), COLLISION, {"FRAME"}),
    ]),
    ("gearbox.yaml", 4, ("SHAFT",), "TLR", [
        # In both bearings only: its tip (x -45) leaves BRG1's mouth (x -35) 10 one way; 40 the other, its right
        # end (x 75) leaves BRG2 (x 35..45) by its inner face.
        (TRANSLATE, X, +1, 10.0, FIT_END, {"fit:SHAFT.shaft:BRG1.H"}),
        (TRANSLATE, X, -1, 40.0, FIT_END, {"fit:SHAFT.shaft:BRG2.H"}),
        (ROTATE, X, +1, math.inf, UNBOUNDED, set()),
        (ROTATE, X, -1, math.inf, UNBOUNDED, set()),
    ]),
    ("gearbox.yaml", 7, ("SHAFT", "KEY", "GEAR"), "TLR", [
        # Assembled: the key's left end (x 53) meets BRG2's outer face (x 45) before the gear (x 55) would.
        (TRANSLATE, X, +1, 10.0, FIT_END, {"fit:SHAFT.shaft:BRG1.H"}),
        (TRANSLATE, X, -1, 8.0, COLLISION, {"BRG2"}),
        (ROTATE, X, +1, math.inf, UNBOUNDED, set()),
        (ROTATE, X, -1, math.inf, UNBOUNDED, set()),
    ]),
    ("gearbox.yaml", 7, ("SHAFT",), "TL", [
        # The shaft alone on its key: the keyway's bottom comes to the key's tip (depth 22 of 25), or the gear's
        # bore comes off the shaft's end (depth 20).
        (TRANSLATE, X, +1, 3.0, FIT_END, {"fit:KEY.S:SHAFT.K"}),
        (TRANSLATE, X, -1, 20.0, FIT_END, {"fit:SHAFT.S2:GEAR.H"}),
    ]),
    ("bolt.yaml", 0, ("BOLT",), "HEL", [
        # Pitch 1.5: up 10 its tip (z -15) leaves the nut's mouth (z -5), 6.67 turns; down 30 its top (z 25)
        # leaves the plate's far mouth (z -5), 20 turns.
        (SCREW, Z, +1, 10.0 / 1.5 * 360.0, FIT_END, {"thread:BOLT.shaft:NUT.thread"}),
        (SCREW, Z, -1, 30.0 / 1.5 * 360.0, FIT_END, {"fit:BOLT.shaft:PLATE.H"}),
    ]),
    ("bolted-joint-nut.yaml", 0, ("NUT",), "HEL", [
        # 3.125 below the base, 2.5 turns of pitch 1.25; 16.875 on the shank below it, 13.5 turns.
        (SCREW, Z, +1, 900.0, COLLISION, {"BASE"}),
        (SCREW, Z, -1, 4860.0, FIT_END, {"thread:SHANK.shaft:NUT.thread"}),
    ]),
]


def _names(w: Way) -> set[str]:
    return {x for s in w.stops for x in (s.solids if s.kind == COLLISION else (s.relation,)) if x is not None}


def _case_id(case: tuple) -> str:
    return f"{case[0]}:{case[1]}:{'+'.join(case[2])}"


@pytest.mark.parametrize("case", CASES, ids=[_case_id(c) for c in CASES])
def test_hand_worked_ranges(case):
    """Each way goes as far as the file's geometry says, to the tolerance, and names what stops it."""
    name, tasks, bodies, code, expected = case
    kb = kb_after(name, tasks)
    tol = kb.model.tolerance
    answer = ranges(kb, bodies)
    assert answer.constraint.code == code
    assert 2 * len(answer.freedoms) == len(expected)
    for kind, direction, sign, distance, stop, names in expected:
        w = way(answer, kind, direction, sign)
        assert w.stop.kind == stop, (kind, direction, sign, w)
        assert _names(w) == names, (kind, direction, sign, w)
        if math.isinf(distance):
            assert math.isinf(w.distance) and w.stop.bound is not None
        elif kind == TRANSLATE:
            assert w.distance == pytest.approx(distance, abs=tol.linear)
        else:
            assert w.distance == pytest.approx(distance, abs=math.degrees(tol.angular))


def test_a_screw_advances_by_its_pitch():
    """A screw way's advance is its turns times the pitch."""
    answer = ranges(kb_after("bolt.yaml"), ["BOLT"])
    (screw,) = answer.freedoms
    assert screw.plus.advance == pytest.approx(10.0, abs=1e-6)
    assert screw.minus.advance == pytest.approx(30.0, abs=1e-6)


def test_a_whole_turn_clear_is_unbounded_both_ways():
    """A turn that clears a whole turn is unbounded both ways, by a whole turn."""
    answer = ranges(kb_after("fig07a.yaml"), "B1")
    turn = answer.freedoms[-1]
    assert turn.kind == ROTATE and turn.motion.point == (0.0, 0.0, 10.0)
    assert turn.plus.stop.bound == turn.minus.stop.bound == WHOLE_TURN


def test_nothing_to_range_without_freedom():
    """FIX and STATIONARY have no freedom, hence no ways."""
    assert ranges(kb_after("bolt.yaml"), ["NUT"]).freedoms == ()
    stationary = ranges(kb_after("drawer.yaml"), ["ROD1"])
    assert stationary.constraint.code == "STATIONARY" and stationary.freedoms == ()


def test_a_free_body_slides_and_turns_unbounded():
    """Nothing near, nothing related: three slides and three turns about the centre, each unbounded."""
    kb = KnowledgeBase(parse_assembly(LONE, "<lone>"))
    answer = ranges(kb, ["A"])
    assert [f.kind for f in answer.freedoms] == [TRANSLATE] * 3 + [ROTATE] * 3
    assert all(f.motion.point == (5.0, 6.0, 7.0) for f in answer.freedoms[3:])
    assert all(math.isinf(f.plus.distance) and math.isinf(f.minus.distance) for f in answer.freedoms)


def test_an_unknown_body_is_refused_as_kr_dof_refuses_it():
    """The error names the file and the objects, as ``kr dof`` does."""
    with pytest.raises(UnknownBodyError, match=r"drawer.yaml: unknown object 'NOPE' \(objects: CABINET"):
        ranges(kb_after("drawer.yaml"), ["NOPE"])


def test_attached_bodies_and_parts_come_along():
    """The door's parts move with it: its members are the assembly and its three solids."""
    answer = ranges(kb_after("door-past-frame.yaml"), ["LEAF"])
    assert answer.members == ("DOOR", "K1", "K2", "LEAF")


LONE = """\
assembly: lone
objects:
  A: {shape: block, size: [2, 2, 2], pose: {xyz: [5, 6, 7]}}
"""


# ---------------------------------------------------------------------- the laws


class _Undo(Exception):
    """Raised to roll a trial pose back."""


def problems_after(kb: KnowledgeBase, members: frozenset[str], M: np.ndarray) -> list[str]:
    """What is wrong with ``members`` moved by ``M``: relations with bodies outside that miss, and solids that
    interpenetrate a body outside (not a fit partner) deeper than they did, as the drivers judge a pose."""
    tol = kb.model.tolerance
    movers = [n for n in members if kb.model.objects[n].shape in SOLID_KINDS]
    others = [n for n in kb.model.objects if n not in members and kb.model.objects[n].shape in SOLID_KINDS]
    fitted = {frozenset(kb.net.get(r, "bodies")) for m in movers for r in kb.relations_of(m)
              if relation_kind(kb.net, r) in ("fit", "thread")}
    pairs = [(m, o) for m in movers for o in others if frozenset((m, o)) not in fitted]

    def solid(name: str):
        return solid_from_object(kb.model.objects[name], kb.pose(name))

    before = {(m, o): penetration(solid(m), solid(o), tol) for m, o in pairs}
    found: list[str] = []
    try:
        with kb.net.transaction():
            for name in members:
                kb.net.set(name, "pose", [tuple(tuple(float(x) for x in row) for row in M @ kb.pose(name))])
            for rel in {r for m in movers for r in kb.relations_of(m)}:
                a, b = kb.net.get(rel, "bodies")
                if (a in members) != (b in members):
                    found += [f"{rel}: {miss}" for miss in kb.relation_misses(rel)]
            for m, o in pairs:
                depth = penetration(solid(m), solid(o), tol)
                if depth > max(before[(m, o)], 0.0) + tol.linear:
                    found.append(f"{m} in {o} by {depth}")
            raise _Undo
    except _Undo:
        pass
    return found


def _margins(kb: KnowledgeBase, f: Freedom) -> float:
    """A little, scaled by the tolerance: a length for a slide, an angle (radians) for a turn or screw."""
    tol = kb.model.tolerance
    return 100.0 * (tol.linear if f.kind == TRANSLATE else tol.angular)


def assert_laws(kb: KnowledgeBase, answer: RangeAnswer) -> None:
    """Moving by each way's range (a margin short, and on the way there) keeps every relation and collides with
    nothing; a margin past it, something breaks or collides; an unbounded way goes far (or a whole turn)."""
    members = group_members(kb.net, answer.bodies)
    for f in answer.freedoms:
        margin = _margins(kb, f)
        for sign, w in ((1.0, f.plus), (-1.0, f.minus)):
            amount = w.distance if f.kind == TRANSLATE else math.radians(w.distance)
            if math.isinf(amount):
                far = 2.0 * math.pi if f.kind == ROTATE else 1.0e4 if f.kind == TRANSLATE else 0.0
                assert problems_after(kb, members, f.motion.transform(sign * far)) == [], (f, sign)
                continue
            for share in (0.25, 0.5, 0.75):
                assert problems_after(kb, members, f.motion.transform(sign * share * amount)) == [], (f, sign)
            if amount > margin:
                inside = problems_after(kb, members, f.motion.transform(sign * (amount - margin)))
                assert inside == [], (f, sign, w, inside)
            assert problems_after(kb, members, f.motion.transform(sign * (amount + margin))) != [], (f, sign, w)


@pytest.mark.parametrize("case", CASES, ids=[_case_id(c) for c in CASES])
def test_moving_by_the_range_holds_and_past_it_does_not(case):
    """The laws on every hand-worked case."""
    name, tasks, bodies, _, _ = case
    kb = kb_after(name, tasks)
    assert_laws(kb, ranges(kb, bodies))


EXAMPLE_BODIES = [("fig05.yaml", ("B2",)), ("fig07b.yaml", ("B1",)), ("fig08.yaml", ("B1", "B2")),
                  ("fig09.yaml", ("B1",)), ("fig10.yaml", ("B1",)), ("fig11a.yaml", ("B1",)),
                  ("fig17.yaml", ("B1",)), ("keyed.yaml", ("BAR",)), ("piston.yaml", ("ROD",)),
                  ("hinge.yaml", ("LEAF2", "PIN")), ("bolt.yaml", ("BOLT", "NUT"))]


@pytest.mark.parametrize("name,bodies", EXAMPLE_BODIES, ids=[f"{n}:{'+'.join(b)}" for n, b in EXAMPLE_BODIES])
def test_the_laws_on_more_examples(name, bodies):
    """The laws, and the freedoms span exactly the allowed space, on the other examples."""
    kb = kb_after(name)
    answer = ranges(kb, bodies)
    assert_laws(kb, answer)
    assert_spans(answer, kb)


def assert_spans(answer: RangeAnswer, kb: KnowledgeBase) -> None:
    """The freedoms' twists span the exact reference's allowed space: the same dimension, each inside it."""
    tol = kb.model.tolerance
    twists = np.array([f.motion.twist() for f in answer.freedoms]).reshape(-1, 6)
    assert len(twists) == len(answer.twists)
    if len(twists):
        rows = twists / np.linalg.norm(twists, axis=1, keepdims=True)
        both = intersect([np.linalg.qr(rows.T)[0].T, answer.twists], tol, about=answer.centre)
        assert len(both) == len(answer.twists)


#: A floor, a block on it, and two stationary walls placed by the strategy: the block slides in the plane
#: until a wall or the floor's edge stops it.
SCENE = """\
assembly: scene
objects:
  FLOOR: {{shape: block, size: [200, 120, 10], pose: {{xyz: [{ox}, {oy}, {oz0}]}}, stationary: true}}
  B: {{shape: block, size: [{bx}, {by}, 10], pose: {{xyz: [{x}, {y}, {oz5}], rpy: [0, 0, {yaw}]}}}}
  W1: {{shape: block, size: [10, 60, 30], pose: {{xyz: [{w1}, {oy}, {oz15}], rpy: [0, 0, {w1yaw}]}}, stationary: true}}
  W2: {{shape: block, size: [80, 10, 30], pose: {{xyz: [{ox}, {w2}, {oz15}]}}, stationary: true}}
relations:
  - against: [B.bottom, FLOOR.top]
"""

ANGLES = st.sampled_from([0.0, 15.0, 30.0, 45.0, 60.0, 90.0])


def scene(bx: float, by: float, x: float, y: float, yaw: float, w1: float, w1yaw: float, w2: float,
          offset: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> KnowledgeBase | None:
    """The scene's knowledge base, None when the block starts inside a wall."""
    ox, oy, oz = offset
    text = SCENE.format(bx=bx, by=by, x=x + ox, y=y + oy, yaw=yaw, w1=w1 + ox, w1yaw=w1yaw, w2=w2 + oy, ox=ox,
                        oy=oy, oz0=oz - 5.0, oz5=oz + 5.0, oz15=oz + 15.0)
    kb = KnowledgeBase(parse_assembly(text, "<scene>"))
    block = solid_from_object(kb.model.objects["B"], kb.pose("B"))
    for wall in ("W1", "W2"):
        if penetration(block, solid_from_object(kb.model.objects[wall], kb.pose(wall))) > -1.0e-3:
            return None
    return kb


SIZES = st.sampled_from([4.0, 10.0, 16.0])


@settings(max_examples=25, deadline=None)
@given(bx=SIZES, by=SIZES, x=st.integers(-40, 40), y=st.integers(-20, 20), yaw=ANGLES,
       w1=st.sampled_from([-70.0, 60.0]), w1yaw=ANGLES, w2=st.sampled_from([-45.0, 40.0]))
def test_the_laws_on_a_block_among_walls(bx, by, x, y, yaw, w1, w1yaw, w2):
    """A block on a floor among stationary walls: its slides end where it meets a wall or leaves the floor,
    and its turn where a corner meets a wall, as the laws say."""
    kb = scene(bx, by, float(x), float(y), yaw, w1, w1yaw, w2)
    if kb is None:
        return
    answer = ranges(kb, ["B"])
    assert answer.constraint.code == "TPR"
    assert_laws(kb, answer)


@settings(max_examples=15, deadline=None)
@given(bx=SIZES, by=SIZES, x=st.integers(-40, 40), y=st.integers(-20, 20), yaw=ANGLES,
       w1=st.sampled_from([-70.0, 60.0]), w1yaw=ANGLES, w2=st.sampled_from([-45.0, 40.0]),
       offset=st.tuples(*[st.sampled_from([-700.0, 0.0, 0.5, 1234.25])] * 3))
def test_an_assembly_moved_anywhere_has_the_same_ranges(bx, by, x, y, yaw, w1, w1yaw, w2, offset):
    """Translating the whole scene changes no distance and no stop."""
    here = scene(bx, by, float(x), float(y), yaw, w1, w1yaw, w2)
    there = scene(bx, by, float(x), float(y), yaw, w1, w1yaw, w2, offset)
    if here is None or there is None:
        return
    a, b = ranges(here, ["B"]), ranges(there, ["B"])
    for f, g in zip(a.freedoms, b.freedoms, strict=True):
        assert f.motion.direction == g.motion.direction
        for u, v in ((f.plus, g.plus), (f.minus, g.minus)):
            assert [s.kind for s in u.stops] == [s.kind for s in v.stops]
            assert [s.solids for s in u.stops] == [s.solids for s in v.stops]
            if math.isinf(u.distance):
                assert math.isinf(v.distance)
            else:
                assert v.distance == pytest.approx(u.distance, abs=1.0e-5)


CLASH = """\
assembly: clash
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  W: {shape: block, size: [10, 40, 30], pose: {xyz: [9, 0, 15]}, stationary: true}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
relations:
  - against: [B.bottom, FLOOR.top]
"""


def test_bodies_in_each_other_where_they_start_may_not_go_deeper():
    """B starts 1 into the wall W, as the drivers allow it may leave or slide along it, never go deeper: not at
    all into it, nor turning; 105 (the floor's edge) along it or away from it."""
    kb = KnowledgeBase(parse_assembly(CLASH, "<clash>"))
    answer = ranges(kb, ["B"])
    tol = kb.model.tolerance
    into = way(answer, TRANSLATE, X, +1)
    assert into.stop.kind == COLLISION and into.stop.solids == ("W",) and into.distance <= tol.linear
    for direction, sign in ((X, -1), (Y, +1), (Y, -1)):
        w = way(answer, TRANSLATE, direction, sign)
        assert w.stop.kind == FACE_EDGE and w.distance == pytest.approx(105.0, abs=tol.linear)
    turn = way(answer, ROTATE, Z, +1)
    assert turn.stop.solids == ("W",) and turn.distance <= math.degrees(tol.angular)


def test_a_relation_followed_by_its_check_ends_where_its_closed_form_says():
    """The search used for relations without a closed form finds fig07a's face edge at 50 (where the check starts
    to miss, within the tolerance of the edge), naming the against."""
    kb = kb_after("fig07a.yaml")
    members = frozenset({"B1"})
    relations = outside_relations(kb, members)
    found = slide_search(moving_set(kb, members, relations), relations, np.array([1.0, 0.0, 0.0]), 100.0)
    assert found is not None
    distance, broken = found
    assert distance == pytest.approx(50.0, abs=2.0 * kb.model.tolerance.linear)
    assert [r.name for r in broken] == ["against:B3.bottom:B1.top"]
    assert slide_search(moving_set(kb, members, relations), relations, np.array([1.0, 0.0, 0.0]), 49.0) is None


def test_a_turn_needing_more_poses_than_the_drivers_test_is_searched_as_far_as_they_go(monkeypatch):
    """With the drivers' bound at 4 poses, B1's free turn is searched 4 steps and said so: at least that far."""
    monkeypatch.setattr(range_sweep, "MAX_SWEEP_SAMPLES", 4)
    turn = ranges(kb_after("fig07a.yaml"), ["B1"]).freedoms[-1]
    # B1's corners are sqrt(15^2 + 10^2) from its axis; its step is half its smallest half-extent, 5.
    step = 5.0 / math.hypot(15.0, 10.0)
    assert turn.plus.stop.bound == SAMPLED and turn.plus.distance == pytest.approx(math.degrees(4 * step))
