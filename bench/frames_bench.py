"""Benchmark of the frame system against plain nested dicts, measured in the same run.

Builds N instance frames (default 100,000) under a 5-level ``ako`` chain
(``level0`` <- ... <- ``level4`` <- instances) and times, each also on plain nested
dicts doing the same job:

- creation: ``net.instance(name, ako=("level4",), slots={"own": {"value": [i]}})``
  against ``d[name] = {"ako": ("level4",), "own": (i,)}`` plus the inverse list;
- bulk creation: the same frames in one bulk load (``with net.bulk() as load:``);
- one large slot: 100,000 values put into one frame's slot (a tuple would be copied
  and searched on every put), against appending to a list behind a set;
- own get: ``net.get(name, "own")`` against ``d[name]["own"]``;
- inherited get: ``net.get(name, "top")`` (a value on ``level0``) against walking the
  dicts' ako chain up to the first frame that has the slot;
- frames of a kind: ``net.frames_of_kind("level0")`` against a breadth-first walk of the
  dicts' inverse lists.

Run by hand from the repository root (installed, or with ``PYTHONPATH=.``):
``python bench/frames_bench.py [N]``. Prints seconds and the ratio
frames / dicts for each; the aims are own get <= 5x and inherited get <= 20x.
"""

from __future__ import annotations

import sys

from bench.timing import best_of
from frames import Network

LEVELS = 5


def _frames_build(n: int, bulk: bool = False) -> Network:
    net = Network()
    net.generic("level0", slots={"top": {"value": ["from the top"]}})
    for level in range(1, LEVELS):
        net.generic(f"level{level}", ako=(f"level{level - 1}",))
    if bulk:
        with net.bulk() as load:
            for i in range(n):
                load.instance(f"i{i}", ako=("level4",), slots={"own": {"value": [i]}})
    else:
        for i in range(n):
            net.instance(f"i{i}", ako=("level4",), slots={"own": {"value": [i]}})
    return net


def _frames_slot(n: int) -> Network:
    net = Network()
    net.generic("kind", slots={"many": {}})
    net.instance("x", ako=("kind",))
    for i in range(n):
        net.put("x", "many", i)
    return net


def _dicts_slot(n: int) -> list[int]:
    values: list[int] = []
    seen: set[int] = set()
    for i in range(n):
        if i not in seen:
            seen.add(i)
            values.append(i)
    return values


def _dicts_build(n: int) -> dict[str, dict]:
    d: dict[str, dict] = {"level0": {"ako": (), "instance": [], "top": ("from the top",)}}
    for level in range(1, LEVELS):
        d[f"level{level}"] = {"ako": (f"level{level - 1}",), "instance": []}
        d[f"level{level - 1}"]["instance"].append(f"level{level}")
    for i in range(n):
        d[f"i{i}"] = {"ako": ("level4",), "instance": [], "own": (i,)}
        d["level4"]["instance"].append(f"i{i}")
    return d


def _dict_inherited(d: dict[str, dict], name: str, slot: str) -> tuple:
    frame = d[name]
    while slot not in frame:
        frame = d[frame["ako"][0]]
    return frame[slot]


def _dict_kind(d: dict[str, dict], kind: str) -> tuple:
    seen: dict[str, None] = {}
    todo = [kind]
    while todo:
        nxt = []
        for name in todo:
            for child in d[name]["instance"]:
                if child not in seen:
                    seen[child] = None
                    nxt.append(child)
        todo = nxt
    return tuple(seen)


def main(n: int = 100_000) -> None:
    """Run every measurement and print a table of seconds and ratios."""
    names = [f"i{i}" for i in range(n)]
    rows = []

    t_net = best_of(lambda: _frames_build(n), repeat=1)
    t_dict = best_of(lambda: _dicts_build(n), repeat=1)
    rows.append(("creation", t_net, t_dict))
    rows.append(("bulk creation", best_of(lambda: _frames_build(n, bulk=True), repeat=1), t_dict))
    rows.append(("one large slot", best_of(lambda: _frames_slot(n), repeat=1), best_of(lambda: _dicts_slot(n), 1)))

    net = _frames_build(n)
    d = _dicts_build(n)
    get = net.get

    def own_net() -> None:
        for name in names:
            get(name, "own")

    def own_dict() -> None:
        for name in names:
            d[name]["own"]

    rows.append(("own get", best_of(own_net), best_of(own_dict)))

    def inh_net() -> None:
        for name in names:
            get(name, "top")

    def inh_dict() -> None:
        for name in names:
            _dict_inherited(d, name, "top")

    rows.append(("inherited get", best_of(inh_net), best_of(inh_dict)))
    assert get(names[-1], "top") == _dict_inherited(d, names[-1], "top")  # noqa: S101 -- a bench self-check

    rows.append(
        ("frames of a kind", best_of(lambda: net.frames_of_kind("level0")), best_of(lambda: _dict_kind(d, "level0")))
    )

    print(f"frames benchmark: {n:,} instances under a {LEVELS}-level ako chain")
    print(f"{'operation':<18}{'frames s':>12}{'dicts s':>12}{'ratio':>8}")
    for label, a, b in rows:
        print(f"{label:<18}{a:>12.4f}{b:>12.4f}{a / b:>8.1f}")
    own, inherited = rows[3], rows[4]
    print(f"inherited get / one plain dict lookup: {inherited[1] / own[2]:.1f} (aim <= 20)")
    print(f"own get / one plain dict lookup:       {own[1] / own[2]:.1f} (aim <= 5)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100_000)
