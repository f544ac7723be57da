"""The tasks of an assembly file (or one task typed by a user), read into typed tasks.

- :class:`TaskReader` -- reads a ``tasks:`` list (:meth:`~TaskReader.tasks`) or one
  task (:meth:`~TaskReader.task`) into :mod:`kr.model.tasks` classes: the operation's
  form, the features' kinds, an insert's profiles (within the file's clearance), depth
  and moving side, a screw's features, turns and moving side, a move's motion or
  destination and the objects moving with it (``with``). Problems go to the
  :class:`~kr.model.readers.Reader`.

An insert's profiles and depth are judged by :mod:`kr.geometry.relation_check`
(:func:`~kr.geometry.relation_check.profile_misses`,
:func:`~kr.geometry.relation_check.depth_range`), as every fit is.

A ``break`` may name a pair that no relation of the file joins and no earlier task
makes: the file may have been saved after a later task broke it. Its names must still
exist, and the task is refused when run if no relation joins them. Likewise a ``screw``
needs a thread between its two features only when it is run (an earlier task may break
or make relations): it is refused then, saying so, when they are not threaded.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from kr.geometry.curved import pair_of, surface_text
from kr.geometry.features import Feature
from kr.geometry.formatting import number_text
from kr.geometry.relation_check import depth_range, profile_misses
from kr.model.numbers import GAP, LENGTH, TURNS
from kr.model.readers import Reader, got, got_keys
from kr.model.references import References
from kr.model.relations import fit_kind_problem
from kr.model.tasks import INSERT_SIDES, TASK_OPS, Break, EstablishAgainst, Insert, Move, Screw, Task
from marked_yaml.excerpt import excerpt
from marked_yaml.reader import mark_of

__all__ = ["TaskReader"]


class TaskReader:
    """Reads tasks naming the objects and features of ``refs``.

    ``known`` are the pairs (features, or objects) that relations join or joined: the
    file's relations, those that did not hold, and those earlier tasks make.
    ``clearance`` is the file's: the one the fit an insert makes is held to.
    """

    def __init__(self, reader: Reader, refs: References, known: Iterable[frozenset[str]] = (),
                 clearance: float = 0.0) -> None:
        self.reader = reader
        self.refs = refs
        self.known = set(known)
        self.clearance = clearance

    def tasks(self, value: Any, mark: Any) -> tuple[Task, ...]:
        """The ``tasks:`` list, in order; a relation an earlier task makes may be broken by a later one."""
        if not isinstance(value, list):
            self.reader.problem(mark, f"expected tasks to be a list, got {got(value)}")
            return ()
        out = []
        for i, item in enumerate(value):
            task = self.task(item, mark_of(value, i))
            if task is not None:
                out.append(task)
                if isinstance(task, EstablishAgainst):
                    self.known.add(frozenset((task.first, task.second)))
                elif isinstance(task, Insert):
                    self.known.add(frozenset((task.shaft, task.hole)))
        return tuple(out)

    def task(self, item: Any, mark: Any) -> Task | None:
        """One task: a mapping with one key, the operation."""
        if not isinstance(item, dict) or len(item) != 1 or next(iter(item)) not in TASK_OPS:
            self.reader.problem(mark, f"expected a task: a mapping with one key among {', '.join(TASK_OPS)}, "
                                      f"got {got(item) if not isinstance(item, dict) else got_keys(item)}")
            return None
        op = next(iter(item))
        value, vmark = item[op], mark_of(item, op)
        if vmark is None:
            vmark = mark
        if op == "establish-against":
            return self.establish_against(value, vmark, mark)
        if op == "insert":
            return self.insert(value, vmark, mark)
        if op == "move":
            return self.move(value, vmark, mark)
        if op == "screw":
            return self.screw(value, vmark, mark)
        return self.break_(value, vmark, mark)

    def establish_against(self, value: Any, vmark: Any, mark: Any) -> EstablishAgainst | None:
        pair = self.reader.pair(value, vmark, "establish-against")
        if pair is None:
            return None
        a = self.refs.feature(pair[0], mark_of(value, 0), ("face", "hole"), "the first feature")
        b = self.refs.feature(pair[1], mark_of(value, 1), ("face", "hole"), "the second feature")
        if a is None or b is None or not self.distinct(a.object, b.object, vmark):
            return None
        if pair_of(a, b) is None:  # a hole only for a sphere seated in its mouth, as the relation
            self.reader.problem(vmark, f"expected a contact kr knows, got {surface_text(a)} against {surface_text(b)}")
            return None
        return EstablishAgainst(a.ref, b.ref, mark=mark)

    def insert(self, value: Any, vmark: Any, mark: Any) -> Insert | None:
        reader = self.reader
        depth = None
        depth_mark = None
        moving = "shaft"
        pitch = None
        kind = None
        kind_mark = None
        if isinstance(value, list):
            if reader.pair(value, vmark, "insert") is None:
                return None
            s_val, h_val, marks = value[0], value[1], (mark_of(value, 0), mark_of(value, 1))
        else:
            spec = reader.mapping(value, vmark, "insert", ("shaft", "hole", "depth", "moving", "pitch", "kind"),
                                  ("shaft", "hole"))
            if spec is None or "shaft" not in spec or "hole" not in spec:
                return None
            s_val, h_val, marks = spec["shaft"], spec["hole"], (mark_of(spec, "shaft"), mark_of(spec, "hole"))
            if "depth" in spec:
                depth_mark = mark_of(spec, "depth")
                depth = reader.number(spec["depth"], depth_mark, "the insertion depth", GAP)
                if depth is None:
                    return None
            side = self.moving_side(spec, vmark)
            if side is None:
                return None
            moving = side
            if "pitch" in spec:
                pitch = reader.number(spec["pitch"], mark_of(spec, "pitch"), "the thread's pitch", LENGTH)
                if pitch is None:
                    return None
            if "kind" in spec:
                kind, kind_mark = spec["kind"], mark_of(spec, "kind")
                if pitch is not None:
                    reader.problem(kind_mark, "expected a fit kind or a pitch, not both: a thread has no fit kind")
                    return None
        shaft = self.refs.feature(s_val, marks[0], ("shaft",), "the shaft")
        hole = self.refs.feature(h_val, marks[1], ("hole",), "the hole")
        if shaft is None or hole is None or not self.distinct(shaft.object, hole.object, vmark):
            return None
        if pitch is not None and hole.profile == "rect":
            reader.problem(mark_of(value, "pitch") or vmark,
                           f"insert {shaft.ref} into {hole.ref}: a thread needs circular profiles, got a key")
            return None
        problem = None if kind is None else fit_kind_problem(kind, hole.profile == "rect")
        if problem is not None:
            reader.problem(kind_mark, problem)
            return None
        mismatch = profile_misses(shaft, hole, reader.tol, self.clearance)
        if mismatch:
            reader.problem(vmark, f"insert {shaft.ref} into {hole.ref}: " + ", ".join(mismatch))
            return None
        if depth is not None:
            _, most = depth_range(shaft, hole)
            if depth > most + reader.tol.linear:
                reader.problem(depth_mark, f"expected an insertion depth of at most {number_text(most)} "
                                           f"({_deepest(shaft, hole)}), got {number_text(depth)}")
                return None
        return Insert(shaft.ref, hole.ref, depth, moving, pitch, kind, mark=mark)

    def screw(self, value: Any, vmark: Any, mark: Any) -> Screw | None:
        """``screw: {shaft, hole, turns, moving}``: the features, a number of turns (any sign), the side that turns."""
        reader = self.reader
        spec = reader.mapping(value, vmark, "screw", ("shaft", "hole", "turns", "moving"), ("shaft", "hole", "turns"))
        if spec is None or not all(key in spec for key in ("shaft", "hole", "turns")):
            return None
        turns = reader.number(spec["turns"], mark_of(spec, "turns") or vmark, "the turns", TURNS)
        moving = self.moving_side(spec, vmark)
        shaft = self.refs.feature(spec["shaft"], mark_of(spec, "shaft"), ("shaft",), "the shaft")
        hole = self.refs.feature(spec["hole"], mark_of(spec, "hole"), ("hole",), "the hole")
        if turns is None or moving is None or shaft is None or hole is None \
                or not self.distinct(shaft.object, hole.object, vmark):
            return None
        return Screw(shaft.ref, hole.ref, turns, moving, mark=mark)

    def moving_side(self, spec: dict[str, Any], vmark: Any) -> str | None:
        """An insert's or screw's ``moving:`` (default ``shaft``); None, with a problem, when it is neither side."""
        moving = spec.get("moving", "shaft")
        if not isinstance(moving, str) or moving not in INSERT_SIDES:
            sides = " or ".join(repr(side) for side in INSERT_SIDES)
            self.reader.problem(mark_of(spec, "moving") or vmark,
                                f"expected moving to be {sides} (the side that goes onto the other), got {got(moving)}")
            return None
        return moving

    def move(self, value: Any, vmark: Any, mark: Any) -> Move | None:
        reader = self.reader
        spec = reader.mapping(value, vmark, "move", ("object", "with", "by", "to"), ("object",))
        if spec is None or "object" not in spec:
            return None
        obj = self.refs.object(spec["object"], mark_of(spec, "object"))
        with_ = self.moving_with(spec["with"], mark_of(spec, "with") or vmark, obj) if "with" in spec else ()
        if ("by" in spec) == ("to" in spec):
            reader.problem(vmark, "expected exactly one of 'by' and 'to' in move, got "
                                  f"{'both' if 'by' in spec else 'neither'}")
            return None
        if "to" in spec:
            to = reader.pose(spec["to"], mark_of(spec, "to"), "the destination ('to')")
            if obj is None or to is None or with_ is None:
                return None
            return Move(obj, to=to.matrix, written=to.written, with_=with_, mark=mark)
        by = reader.motion(spec["by"], mark_of(spec, "by"))
        if obj is None or by is None or with_ is None:
            return None
        return Move(obj, by=by.matrix, written=by.written, with_=with_, mark=mark)

    def moving_with(self, value: Any, mark: Any, obj: str | None) -> tuple[str, ...] | None:
        """A move's ``with:``: distinct known objects, none the one moved; None, with a problem, otherwise."""
        if not isinstance(value, list):
            self.reader.problem(mark, f"expected 'with' to be a list of object names, got {got(value)}")
            return None
        names: list[str] = []
        good = True
        for i, item in enumerate(value):
            item_mark = mark_of(value, i) or mark
            name = self.refs.object(item, item_mark)
            if name is None:
                good = False
            elif name == obj:
                self.reader.problem(item_mark, f"expected 'with' to name objects other than the one moved, got {name}")
                good = False
            elif name in names:
                self.reader.problem(item_mark, f"expected the objects in 'with' to be distinct, got {name} twice")
                good = False
            else:
                names.append(name)
        return tuple(names) if good else None

    def break_(self, value: Any, vmark: Any, mark: Any) -> Break | None:
        reader = self.reader
        pair = reader.pair(value, vmark, "break")
        if pair is None:
            return None
        first, second = pair
        if not isinstance(first, str) or not isinstance(second, str):
            reader.problem(vmark, f"expected break to name two features or two objects, got {excerpt(pair)}")
            return None
        if frozenset(pair) not in self.known:
            # Not a relation of the file nor made by an earlier task: the names must exist.
            if first.split(".")[0] == second.split(".")[0]:
                reader.problem(vmark, f"break {first}, {second}: expected the features (or objects) of a relation, "
                                      f"which joins two different objects")
                return None
            if "." in first and "." in second:
                kinds = ("face", "hole", "shaft")
                refs: list[Any] = [self.refs.feature(v, mark_of(value, i), kinds, "a feature")
                                   for i, v in enumerate(pair)]
            else:
                refs = [self.refs.object(v, mark_of(value, i)) for i, v in enumerate(pair)]
            if None in refs:
                return None
        return Break(first, second, mark=mark)

    def distinct(self, a: str, b: str, mark: Any) -> bool:
        if a == b:
            self.reader.problem(mark, f"expected features of two different objects, got {a} twice")
            return False
        return True


def _deepest(shaft: Feature, hole: Feature) -> str:
    """Why an insert can go no deeper: the blind hole's bottom, or the shaft's end at a through hole's far mouth."""
    if not hole.through:
        return f"the depth of the blind hole {hole.ref}"
    length = math.inf if shaft.length is None else shaft.length
    return (f"the through hole's depth {number_text(hole.depth or 0.0)} plus the shaft's length "
            f"{number_text(length)}: there its end leaves the far mouth")
