"""Hypothesis strategies for random valid assemblies, as files with their poses (the solver's and the planner's tests).

- :func:`towers` -- blocks piled on a stationary floor, random sizes and turns, each
  against the one below and some pinned into it (a shaft in a hole), some pins on the
  axis of the pin below.
- :func:`plate_stacks` -- plates on a stationary base, each on two pins standing in
  blind holes of the level below and passing through two holes of the plate: a closed
  loop per level.
- :func:`grids` -- a few blocks side by side on a stationary floor, each against the
  floor and its neighbours, some pinned into the floor.
- :func:`assemblies` -- any of the three.

Each draws a :class:`Generated`: the file's text with every pose given (every relation
holds in it) and the objects whose DOF answers the relations fix outright, so that the
solved answers must be the generated ones (:attr:`Generated.exact`); any other body's
answer may move with the motions its relations leave free (a block on an unpinned one may
end anywhere on it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import yaml
from hypothesis import strategies as st

#: The pins: radius, and the blind holes they stand in (depth, and how deep their tip sits).
PIN_RADIUS = 1.0
HOLE_DEPTH = 3.0


@dataclass(frozen=True)
class Generated:
    """A generated assembly: ``text`` (every pose given) and ``exact``, the bodies whose answers are fixed."""

    text: str
    exact: frozenset[str]


def _file(name: str, objects: dict, relations: list) -> str:
    return yaml.safe_dump({"assembly": name, "objects": objects, "relations": relations},
                          sort_keys=False, default_flow_style=None)


def _rotate(yaw_deg: float, u: float, v: float) -> tuple[float, float]:
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    return c * u - s * v, s * u + c * v


def _floor(size: float) -> dict:
    return {"shape": "block", "size": [size, size, 10], "pose": {"xyz": [0, 0, -5]}, "stationary": True,
            "features": {}}


def _hole(at, depth: float = HOLE_DEPTH, through: bool = False) -> dict:
    hole = {"kind": "hole", "at": [float(x) for x in at], "axis": [0, 0, 1], "radius": PIN_RADIUS, "depth": depth}
    if through:
        hole["through"] = True
    return hole


yaws = st.integers(-6, 6).map(lambda k: 15 * k)


@st.composite
def towers(draw) -> Generated:
    """``n`` blocks on a floor, each on the one below; a pinned block's pin goes into a hole of the one below."""
    n = draw(st.integers(1, 4))
    objects = {"FLOOR": _floor(200)}
    relations: list = []
    # The body below: name, centre (x, y), top z, yaw, half sizes, and its pin's place in its frame (if pinned).
    below = ("FLOOR", (0.0, 0.0), 0.0, 0, (100.0, 100.0), None)
    exact: set[str] = set()
    for i in range(1, n + 1):
        name, (cx, cy), top, yaw_below, (hx, hy), pin_below = below
        sx, sy, sz = draw(st.integers(6, 20)), draw(st.integers(6, 20)), draw(st.integers(4, 12))
        yaw = draw(yaws)
        pinned = draw(st.booleans())
        coaxial = pin_below is not None and draw(st.booleans())
        # Where the block meets the one below, in the frame of the one below (inside its top face by 1.5)
        # and in its own (inside its bottom face by 1.5).
        if coaxial:
            u, v = pin_below
        else:
            u = draw(st.integers(-int(hx - 1.5), int(hx - 1.5)))
            v = draw(st.integers(-int(hy - 1.5), int(hy - 1.5)))
        a = draw(st.integers(-int(sx / 2 - 1.5), int(sx / 2 - 1.5)))
        b = draw(st.integers(-int(sy / 2 - 1.5), int(sy / 2 - 1.5)))
        du, dv = _rotate(yaw_below, u, v)
        da, db = _rotate(yaw, a, b)
        centre = (cx + du - da, cy + dv - db)
        block = f"B{i}"
        objects[block] = {"shape": "block", "size": [sx, sy, sz],
                          "pose": {"xyz": [centre[0], centre[1], top + sz / 2], "rpy": [0, 0, yaw]}}
        relations.append({"against": [f"{block}.bottom", f"{name}.top"]})
        if pinned:
            objects[block]["features"] = {"S": {"kind": "shaft", "at": [a, b, -sz / 2], "axis": [0, 0, -1],
                                                "radius": PIN_RADIUS, "length": 2}}
            objects[name].setdefault("features", {})[f"H{i}"] = _hole([u, v, (10 if name == "FLOOR" else
                                                                             objects[name]["size"][2]) / 2])
            relations.append({"fit": [f"{block}.S", f"{name}.H{i}"]})
            if name == "FLOOR" or (name in exact and coaxial):
                exact.add(block)
        below = (block, centre, top + sz, yaw, (sx / 2, sy / 2), (a, b) if pinned else None)
    return Generated(_file("tower", objects, relations), frozenset(exact | {"FLOOR"}))


@st.composite
def plate_stacks(draw) -> Generated:
    """1 to 3 plates on a base, each on two pins in blind holes of the level below and through two holes of its own."""
    levels = draw(st.integers(1, 3))
    objects = {"BASE": {"shape": "block", "size": [60, 60, 10], "pose": {"xyz": [0, 0, -5]}, "stationary": True,
                        "features": {}}}
    relations: list = []
    lower, centre, top, yaw_lower = "BASE", (0.0, 0.0), 0.0, 0
    for k in range(1, levels + 1):
        w, d, t = draw(st.integers(30, 50)), draw(st.integers(30, 50)), 4
        yaw = draw(yaws)
        off = _rotate(yaw_lower, draw(st.integers(-3, 3)), draw(st.integers(-3, 3)))
        plate_centre = (centre[0] + off[0], centre[1] + off[1])
        pins = draw(st.lists(st.tuples(st.integers(-5, 5), st.integers(-5, 5)), min_size=2, max_size=2, unique=True)
                    .filter(lambda p: math.dist(p[0], p[1]) >= 4))
        plate = f"P{k}"
        objects[plate] = {"shape": "block", "size": [w, d, t],
                          "pose": {"xyz": [plate_centre[0], plate_centre[1], top + t / 2], "rpy": [0, 0, yaw]},
                          "features": {}}
        relations.append({"against": [f"{plate}.bottom", f"{lower}.top"]})
        for j, (a, b) in enumerate(pins, start=1):
            da, db = _rotate(yaw, a, b)
            world = (plate_centre[0] + da, plate_centre[1] + db)
            # The same point in the frame of the level below (turned by yaw_lower about its centre).
            lu, lv = _rotate(-yaw_lower, world[0] - centre[0], world[1] - centre[1])
            lower_top = objects[lower]["size"][2] / 2
            pin = f"Q{k}_{j}"
            objects[lower]["features"][f"U{k}_{j}"] = _hole([lu, lv, lower_top])
            objects[plate]["features"][f"T{j}"] = _hole([a, b, t / 2], depth=t, through=True)
            objects[pin] = {"shape": "cylinder", "radius": PIN_RADIUS, "length": 6,
                            "pose": {"xyz": [world[0], world[1], top - (HOLE_DEPTH - 0.5) + 3]}}
            relations.append({"fit": [f"{pin}.shaft", f"{lower}.U{k}_{j}"]})
            relations.append({"fit": [f"{pin}.shaft", f"{plate}.T{j}"]})
        lower, centre, top, yaw_lower = plate, plate_centre, top + t, yaw
    return Generated(_file("plates", objects, relations), frozenset(objects))


@st.composite
def grids(draw) -> Generated:
    """``rows`` x ``columns`` blocks of one size on a floor, each against its right and back neighbours; some pinned."""
    rows, columns = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    s, h = draw(st.integers(6, 12)), draw(st.integers(4, 10))
    objects = {"FLOOR": _floor(100)}
    relations: list = []
    exact = {"FLOOR"}
    for i in range(columns):
        for j in range(rows):
            block = f"B{i}_{j}"
            objects[block] = {"shape": "block", "size": [s, s, h], "pose": {"xyz": [s * i, s * j, h / 2]}}
            relations.append({"against": [f"{block}.bottom", "FLOOR.top"]})
            if draw(st.booleans()):
                objects[block]["features"] = {"S": {"kind": "shaft", "at": [0, 0, -h / 2], "axis": [0, 0, -1],
                                                    "radius": PIN_RADIUS, "length": 2}}
                objects["FLOOR"]["features"][f"H{i}_{j}"] = _hole([s * i, s * j, 5])
                relations.append({"fit": [f"{block}.S", f"FLOOR.H{i}_{j}"]})
                exact.add(block)
            if i + 1 < columns:
                relations.append({"against": [f"{block}.right", f"B{i + 1}_{j}.left"]})
            if j + 1 < rows:
                relations.append({"against": [f"{block}.back", f"B{i}_{j + 1}.front"]})
    return Generated(_file("grid", objects, relations), frozenset(exact))


def assemblies() -> st.SearchStrategy[Generated]:
    """A tower, a stack of pinned plates or a grid piece."""
    return st.one_of(towers(), plate_stacks(), grids())

