"""The story ``kr demo`` tells: the knowledge base at work on the paper's Fig. 5, no file needed.

- :data:`FIG5` -- the built-in assembly: a floor B3 (stationary, with a hole), a block B2
  on it, a wall block B1 to its left, a block B4 behind B2 not touching it yet, a peg.
- :data:`DRAWER` -- a drawer on two parallel rods: where the paper's rules go wrong.
- :func:`demo_story` -- the narration, one line at a time, every answer computed.
"""

from __future__ import annotations

from collections.abc import Iterator

from kr.geometry.formatting import vector_text
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.tasks import EstablishAgainst, Insert, Move, Task
from kr.motion.drivers import run_task

__all__ = ["FIG5", "DRAWER", "demo_story"]

FIG5 = """\
assembly: figure-5
objects:
  B3:
    shape: block
    size: [100, 60, 10]
    pose: {xyz: [0, 0, -5]}
    stationary: true
    features:
      H1: {kind: hole, at: [30, 0, 5], axis: [0, 0, 1], radius: 3, depth: 8}
  B2: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B1: {shape: block, size: [10, 60, 40], pose: {xyz: [-15, 0, 25]}}
  B4: {shape: block, size: [40, 10, 40], pose: {xyz: [10, 35, 25]}}
  PEG: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [30, 0, 40]}}
relations:
  - against: [B1.right, B2.left]
  - against: [B2.bottom, B3.top]
"""

DRAWER = """\
assembly: drawer
objects:
  CABINET:
    shape: block
    size: [100, 60, 10]
    stationary: true
    features:
      H1: {kind: hole, at: [-30, -30, 0], axis: [0, -1, 0], radius: 2, depth: 60, through: true}
      H2: {kind: hole, at: [30, -30, 0], axis: [0, -1, 0], radius: 2, depth: 60, through: true}
  DRAWER:
    shape: block
    size: [80, 40, 4]
    pose: {xyz: [0, -50, 0]}
    features:
      R1: {kind: shaft, at: [-30, 45, 0], axis: [0, 1, 0], radius: 2, length: 40}
      R2: {kind: shaft, at: [30, 45, 0], axis: [0, 1, 0], radius: 2, length: 40}
relations:
  - fit: [DRAWER.R1, CABINET.H1]
  - fit: [DRAWER.R2, CABINET.H2]
"""


def demo_story() -> Iterator[str]:
    """The narration of ``kr demo``, each answer computed by the knowledge base as it goes."""
    kb = KnowledgeBase(parse_assembly(FIG5, "<figure-5>"))
    net = kb.net
    yield "kr demo: the knowledge base of paper Fig. 5, step by step."
    yield ""
    yield "1. Load the assembly. B3 is a stationary floor, B2 a block standing on it, B1 a wall"
    yield "   block against B2's left face, B4 a block behind B2 (not touching it yet), PEG a peg."
    yield f"   The semantic network holds {len(net)} frames; the relations are frames too:"
    for rel in kb.relations():
        yield f"     {rel}  (a kind of {net.linearisation(rel)[1]})"
    yield "   Adding a relation frame fired its demon, which put a constraint frame on each body:"
    for name in net.get("B2", "constraints"):
        yield f"     B2.constraints: {name}  ({net.get1(name, 'code')}, from {net.get1(name, 'relation')})"
    yield ""
    yield "2. What can B2 still do? Ask its dof slot. Nothing is stored there yet:"
    yield f"     B2.dof comes from: {_source(kb, 'B2')}"
    yield f"   The demon runs the rule set '{kb.rules}' over B2's constraints in world coordinates:"
    for line in kb.dof("B2").simplification.explain():
        yield f"     {line}"
    yield f"     B2.dof = {_slot_text(kb.dof_slot('B2'))}: it can only slide in and out of the page."
    yield f"   and keeps the answer: B2.dof now comes from: {_source(kb, 'B2')}"
    yield ""
    yield "3. A task-level command: 'establish B4.front against B2.back'. The driver computes the"
    yield "   least motion that makes the relation hold, checks it against every relation, does it:"
    yield from _task(kb, EstablishAgainst("B4.front", "B2.back"))
    yield "   The new relation's constraint frames dropped B2's kept answer:"
    yield f"     B2.dof comes from: {_source(kb, 'B2')}"
    yield f"     B2.dof = {_slot_text(kb.dof_slot('B2'))}: it cannot move by itself any more."
    yield "   But moving together with one neighbour, relations inside the pair are ignored:"
    for partner in ("B4", "B1", "B3"):
        pair = kb.dof(("B2", partner))
        yield f"     B2 with {partner}: {pair.result}"
    yield ""
    yield "4. The cooperative order (paper 8.2): every connected set containing B2, fewest bodies"
    yield "   first, stationary bodies excluded:"
    for bodies in kb.cooperative_order("B2"):
        yield f"     ({', '.join(bodies)}) -> {kb.dof(bodies).result}"
    yield "   So 'move B2 by (0, 5, 0)' is done by B2 and B4 together:"
    yield from _task(kb, Move("B2", by=transform_from_xyz_rpy([0, 5, 0])))
    yield ""
    yield "5. 'insert PEG.shaft into B3.H1': line the axes up, push in to the hole's depth:"
    yield from _task(kb, Insert("PEG.shaft", "B3.H1"))
    yield f"   PEG: {kb.dof('PEG').result}"
    yield "   And a command that would break a relation is refused, changing nothing:"
    before = net.to_data()
    yield from _task(kb, Move("PEG", by=transform_from_xyz_rpy([5, 0, 0])))
    yield f"   (the knowledge base is exactly as before: {net.to_data() == before})"
    yield ""
    yield "6. Where the paper's nine rules go wrong: a drawer on two parallel rods whose axes"
    yield "   are offset. The paper's rule 4 (TLR & parallel TLR -> TLR) looks at directions only."
    drawer = KnowledgeBase(parse_assembly(DRAWER, "<drawer>"))
    paper = drawer.dof("DRAWER", "paper").result
    exact = drawer.dof("DRAWER").result
    yield f"   paper rule set:   DRAWER: {paper}  (it would let the drawer spin about a rod)"
    yield f"   default rule set: DRAWER: {exact}  (axis positions used: it only slides)"
    yield ""
    yield "Next: kr check examples/fig05.yaml; kr dof examples/fig05-b4.yaml B2 --explain;"
    yield "kr groups examples/fig17.yaml B1; kr run examples/fig15.yaml; kr rules list; kr --help."


def _source(kb: KnowledgeBase, body: str) -> str:
    source = kb.net.source(body, "dof")
    if source.kind == "own":
        return "its own value (kept by the if-needed demon)"
    return f"the if-needed demon of {source.frame}" if source.kind == "if_needed" else source.kind


def _slot_text(value: dict) -> str:
    cv = value.get("cv")
    return value["code"] + (f" cv={vector_text(cv)}" if cv is not None else "")


def _task(kb: KnowledgeBase, task: Task) -> Iterator[str]:
    outcome = run_task(kb, task)
    if outcome.status == "refused":
        yield f"     refused: {outcome.reason}"
        return
    for motion in outcome.motions:
        yield f"     done: {', '.join(motion.bodies)} moved: {motion.describe(kb.model.tolerance)}"
    if not outcome.motions:
        yield "     done: no motion needed"
