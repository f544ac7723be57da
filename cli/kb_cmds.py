"""Knowledge-base queries: ``kr check``, ``kr show``, ``kr query``, ``kr find``.

They read an assembly file into frames and ask the frame system: what is there, where a
slot's value comes from, which frames match. ``kr check`` alone also takes a file whose
poses are not all given (``pose: solve``, ``rough: true``): it checks the file, says which
objects need solving, and builds no frames.
"""

from __future__ import annotations

from collections import Counter
from typing import IO, Any

import click

import marked_yaml
from cli.app import BadInput
from cli.common import FILE_ARGUMENT, JSON_OPTION, echo_json, files_given, open_kb, show_value
from cli.problems import solve_hint
from frames import AKO, INSTANCE
from frames.errors import UnknownFrameError
from kr.errors import LoadError, Problem
from kr.kb.build import collector_paused
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly
from kr.model.references import some_names

__all__ = ["check", "show", "query", "find", "check_frame", "kind_chain", "slot_rows", "parse_where",
           "echo_frames", "echo_frame", "find_frames"]


def _summary(model: AssemblyModel, kb: KnowledgeBase | None) -> dict[str, Any]:
    """The ``kr check --json`` document: counts keyed by identifiers (shape and relation
    kinds, fit kinds apart), never by display labels; ``frames`` None without a knowledge base."""
    shapes = Counter(o.shape for o in model.objects.values())
    kinds = Counter(r.kind for r in model.relations)
    fits = Counter(r.fit for r in model.relations if r.kind == "fit" and r.fit is not None)
    return {
        "assembly": model.name,
        "file": model.file,
        "objects": {"total": len(model.objects), **dict(sorted(shapes.items()))},
        "features": sum(len(o.features) for o in model.objects.values()),
        "relations": {"total": len(model.relations), **dict(sorted(kinds.items()))},
        "fits": dict(sorted(fits.items())),
        "assemblies": [n for n, o in model.objects.items() if o.is_assembly],
        "stationary": [n for n, o in model.objects.items() if o.stationary],
        "tasks": len(model.tasks),
        "unsolved": list(model.unsolved),
        "frames": None if kb is None else len(kb.net),
    }


def _counts(total: int, parts: list[tuple[str, int]]) -> str:
    """``4 (1 against, 2 fit (circular))``: the total, then each kind for reading."""
    rest = ", ".join(f"{n} {label}" for label, n in parts)
    return f"{total}" + (f" ({rest})" if rest else "")


class _HintedInput(BadInput):
    """Bad input whose ``error:`` lines end with one line of advice (``hint: ...``)."""

    def __init__(self, err: BaseException, hint: str, as_json: bool, files: tuple[str, ...]) -> None:
        super().__init__(err, as_json, files)
        self.hint = hint

    def show(self, file: IO[Any] | None = None) -> None:
        super().show(file)
        click.echo(self.hint, err=file is None, file=file)


def _checked(file: str, as_json: bool) -> tuple[AssemblyModel, KnowledgeBase | None]:
    """The model of ``file``, and its knowledge base when every pose is given (None otherwise).

    A file refused only for relations that moving the bodies could mend gets the hint
    that ``kr solve`` does.
    """
    with collector_paused():
        try:
            model = load_assembly(file)
        except LoadError as err:
            hint = solve_hint(err, file)
            if hint is None:
                raise
            clashes = _clashes(load_assembly(file, relations_must_hold=False))
            if clashes:
                raise _HintedInput(LoadError([*err.problems, *clashes]), _CLASH_HINT.format(file=file), as_json,
                                   files_given(click.get_current_context())) from err
            raise _HintedInput(err, hint, as_json, files_given(click.get_current_context())) from err
        if model.unsolved:
            clashes = _clashes(model)
            if clashes:
                raise _HintedInput(LoadError(clashes), _CLASH_HINT.format(file=file), as_json,
                                   files_given(click.get_current_context()))
            return model, None
        return model, KnowledgeBase(model)


_CLASH_HINT = "hint: no poses make these relations all hold together ('kr solve {file}' says more)"


def _clashes(model: AssemblyModel) -> list[Problem]:
    """The relations of ``model`` that no poses make hold together, as problems at their places."""
    from kr.solve.report import clash_problems
    from kr.solve.solver import solve

    return clash_problems(solve(model))


def _verdict(file: str, data: dict[str, Any]) -> str:
    """The first line of ``kr check``: valid, and whether objects await ``kr solve``."""
    head = f"{file}: assembly {data['assembly']!r} is valid; "
    unsolved = data["unsolved"]
    if not unsolved:
        return head + "every relation holds in the poses given."
    need, them = ("object needs", "it") if len(unsolved) == 1 else ("objects need", "them")
    return head + f"{len(unsolved)} {need} solving ({some_names(unsolved)}): run 'kr solve {file}' to place {them}."


@click.command()
@FILE_ARGUMENT
@JSON_OPTION
def check(file: str, as_json: bool) -> None:
    """Load and validate FILE: a summary, or every error with its place (exit 2).

    A file with poses to solve (pose: solve, rough: true) is checked too: the summary
    names the objects that 'kr solve FILE' places.
    """
    model, kb = _checked(file, as_json)
    data = _summary(model, kb)
    if as_json:
        echo_json(data)
        return
    objects, relations = data["objects"], data["relations"]
    kinds = [(k, n) for k, n in relations.items() if k not in ("total", "fit")]
    kinds += [(f"fit ({fit})", n) for fit, n in data["fits"].items()]
    frames = "not built until the poses are solved" if data["frames"] is None \
        else f"{data['frames']} in the semantic network"
    click.echo(_verdict(file, data))
    click.echo(f"  objects:    {_counts(objects['total'], [(k, n) for k, n in objects.items() if k != 'total'])}")
    click.echo(f"  features:   {data['features']}")
    click.echo(f"  relations:  {_counts(relations['total'], sorted(kinds))}")
    click.echo(f"  assemblies: {', '.join(data['assemblies']) or 'none'}")
    click.echo(f"  stationary: {', '.join(data['stationary']) or 'none'}")
    click.echo(f"  tasks:      {data['tasks']}")
    click.echo(f"  frames:     {frames}")


def kind_chain(kb: KnowledgeBase, frame: str) -> str:
    """The frame's kinds in inheritance order: ``block < primitive < physical-object < thing``."""
    return " < ".join(kb.net.linearisation(frame)[1:])


def check_frame(kb: KnowledgeBase, frame: str) -> None:
    """Raise :class:`UnknownFrameError` (naming similar frames) unless ``frame`` exists."""
    if frame not in kb.net:
        near = sorted(n for n in kb.net if n.split(".")[0] == frame.split(".")[0] and not kb.net.is_generic(n))
        hint = f" (frames starting so: {', '.join(near[:8])})" if near else " (kr show FILE lists them)"
        raise UnknownFrameError(f"{kb.model.file}: no frame {frame!r}{hint}")


def slot_rows(kb: KnowledgeBase, frame: str) -> list[dict[str, Any]]:
    """Each slot of ``frame``: its values, where they come from, the demons that apply."""
    net = kb.net
    rows = []
    for slot in net.slots(frame):
        if slot == INSTANCE and not net.is_generic(frame):
            continue
        source = net.source(frame, slot)
        info = net.slot_info(frame, slot) if slot not in (AKO, INSTANCE) else None
        values = net.get(frame, slot)
        demons: dict[str, Any] = {}
        if info is not None:
            for event in ("if_added", "if_removed", "require"):
                if getattr(info, event):
                    demons[event] = list(getattr(info, event))
            if info.found is not None and info.found[0] == "if_needed":
                demons["if_needed"] = info.found[2][0]
        where = source.kind if source.frame in (None, frame) else f"{source.kind} from {source.frame}"
        if source.kind == "if_needed":
            where = f"computed by if-needed demon {demons.get('if_needed')!r} of {source.frame}"
        rows.append({"slot": slot, "values": list(values), "source": source.kind, "from": source.frame,
                     "where": where, "demons": demons})
    return rows


@click.command()
@FILE_ARGUMENT
@click.argument("frame", required=False)
@JSON_OPTION
def show(file: str, frame: str | None, as_json: bool) -> None:
    """Every frame with its kind; or, with FRAME, each slot: value, source, demons."""
    kb = open_kb(file)
    net = kb.net
    if frame is None:
        if as_json:
            names = [n for n in net if not net.is_generic(n)]
            echo_json({"frames": [{"name": n, "ako": list(net.linearisation(n)[1:])} for n in names]})
        else:
            echo_frames(kb)
        return
    check_frame(kb, frame)
    if as_json:
        echo_json({"frame": frame, "generic": net.is_generic(frame), "ako": list(net.linearisation(frame)[1:]),
                   "slots": slot_rows(kb, frame)})
        return
    echo_frame(kb, frame)


def echo_frames(kb: KnowledgeBase) -> None:
    """Print every instance frame with its kinds, one a line."""
    names = [n for n in kb.net if not kb.net.is_generic(n)]
    width = max(len(n) for n in names)
    for name in names:
        click.echo(f"{name:<{width}}  {kind_chain(kb, name)}")


def echo_frame(kb: KnowledgeBase, frame: str) -> None:
    """Print one frame's slots: values, where they come from, demons."""
    net = kb.net
    click.echo(f"{frame}  ({'generic' if net.is_generic(frame) else 'instance'}; {kind_chain(kb, frame)})")
    for row in slot_rows(kb, frame):
        values = row["values"]
        text = ", ".join(show_value(v) for v in values) if values else "-"
        click.echo(f"  {row['slot']}: {text}")
        click.echo(f"      {row['where']}")
        for event, names in row["demons"].items():
            if event != "if_needed":
                click.echo(f"      {event}: {', '.join(names)}")


@click.command()
@FILE_ARGUMENT
@click.argument("frame")
@click.argument("slot")
@JSON_OPTION
def query(file: str, frame: str, slot: str, as_json: bool) -> None:
    """One slot's values, running if-needed demons (a body's dof, say)."""
    kb = open_kb(file)
    check_frame(kb, frame)
    source = kb.net.source(frame, slot)  # before get: an if-needed value is cached by it
    values = kb.net.get(frame, slot)
    if as_json:
        echo_json({"frame": frame, "slot": slot, "values": list(values), "source": source.kind,
                   "from": source.frame})
        return
    for value in values:
        click.echo(show_value(value))


def _tuples(value: object) -> object:
    """Lists as tuples all the way down, as the frames store them."""
    if isinstance(value, list):
        return tuple(_tuples(v) for v in value)
    if isinstance(value, dict):
        return {k: _tuples(v) for k, v in value.items()}
    return value


def parse_where(spec: str) -> tuple[str, object]:
    """``SLOT=VALUE`` as (slot, value), the value read as YAML (``true``, ``3``, ``[0, 0, 1]``).

    Read by the same bounded reader as the files, so a value nested 5,000 deep is text, not a
    RecursionError; a value that is not YAML at all is taken as the text it is.
    """
    slot, sep, text = spec.partition("=")
    if not sep or not slot:
        raise click.BadParameter(f"expected SLOT=VALUE, got {spec!r}", param_hint="--where")
    try:
        value = marked_yaml.load_yaml(text, "--where") if text else ""
    except marked_yaml.SourceError:
        value = text
    return slot, _tuples(value)


@click.command()
@FILE_ARGUMENT
@click.option("--ako", "kind", metavar="KIND", help="Only frames of this kind (through ako, transitively).")
@click.option("--where", "conditions", multiple=True, metavar="SLOT=VALUE",
              help="Only frames whose SLOT has VALUE (read as YAML: true, 3, B1). Repeatable.")
@click.option("--generic", is_flag=True, help="Include generic frames (kinds).")
@JSON_OPTION
def find(file: str, kind: str | None, conditions: tuple[str, ...], generic: bool, as_json: bool) -> None:
    """Frames that match every condition given (no condition: every instance)."""
    kb = open_kb(file)
    found = find_frames(kb, kind, conditions, generic)
    if as_json:
        echo_json({"frames": found})
        return
    for name in found:
        click.echo(name)


def find_frames(kb: KnowledgeBase, kind: str | None, conditions: tuple[str, ...] | list[str],
                generic: bool = False) -> list[str]:
    """The frames of ``kind`` (any, if None) whose slots hold every ``SLOT=VALUE`` given."""
    net = kb.net
    wanted = [parse_where(c) for c in conditions]
    if kind is not None:
        check_frame(kb, kind)
    names = net.frames_of_kind(kind) if kind is not None else tuple(net)
    return [name for name in names
            if (generic or not net.is_generic(name))
            and all(slot in net.slots(name) and value in net.get(name, slot) for slot, value in wanted)]
