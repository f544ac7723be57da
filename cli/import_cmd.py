"""``kr import``: a URDF robot as an assembly file, each link an object and each joint a ``joint`` relation."""

from __future__ import annotations

from collections import Counter
from typing import Any

import click

from cli.common import JSON_OPTION, echo_json, note_file, same_file
from kr.io.urdf.convert import DEFAULT_SCALE, Imported, counted, import_urdf
from kr.io.urdf.robot import JOINT_TYPES
from kr.model.files import write_text_atomically

__all__ = ["import_cmd"]


def _summary(file: str, imported: Imported) -> str:
    robot = imported.robot
    placeholders = len(imported.placeholders)
    held = f" ({counted(placeholders, 'placeholder')})" if placeholders else ""
    counts = Counter(joint.type for joint in imported.joints)
    types = {kind: counts[kind] for kind in JOINT_TYPES if counts[kind]}
    relations = sum(1 for joint in imported.joints if joint.kind is not None)
    by_type = ", ".join(f"{n} {kind}" for kind, n in types.items())
    joints = f"{counted(len(imported.joints), 'joint')} as {counted(relations, 'relation')} ({by_type})" \
        if imported.joints else "no joints"
    extras = sum(len(link.extras) for link in imported.links)
    objects = f"{counted(len(imported.links) + extras, 'object')}" if extras else "objects"
    each = "attached to its link" if extras == 1 else "each attached to its link"
    more = f" ({counted(extras, 'further solid')}, {each})" if extras else ""
    return (f"{file}: imported robot {robot.name!r} in {imported.unit}: {counted(len(imported.links), 'link')} as "
            f"{objects}{held}{more}, {joints}; root {robot.root} stationary")


def _document(file: str, output: str | None, imported: Imported) -> dict[str, Any]:
    return {
        "file": file,
        "robot": imported.robot.name,
        "output": output,
        "scale": imported.scale,
        "unit": imported.unit,
        "root": imported.robot.root,
        "links": [{"link": link.link, "object": link.object, "shape": link.shape, "source": link.source,
                   "placeholder": link.why, "extras": list(link.extras)} for link in imported.links],
        "joints": [{"joint": joint.joint, "type": joint.type, "kind": joint.kind, "bodies": list(joint.bodies)}
                   for joint in imported.joints],
        "notes": list(imported.notes),
        "text": imported.text if output is None else None,
    }


@click.command("import")
@click.argument("robot", type=click.Path(dir_okay=False), callback=note_file, metavar="ROBOT.urdf")
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False), metavar="OUT.yaml", callback=note_file,
              help="Write the assembly file to OUT.yaml instead of standard output.")
@click.option("--scale", type=click.FloatRange(min=0.0, min_open=True), default=DEFAULT_SCALE, show_default=True,
              metavar="S", help="Multiply URDF's lengths (metres) by S: 1000 gives millimetres, 1 keeps metres.")
@JSON_OPTION
def import_cmd(robot: str, output: str | None, scale: float, as_json: bool) -> None:
    """Import the URDF robot ROBOT.urdf as an assembly file.

    Each link becomes an object (its visual's box, cylinder or sphere, else its
    collision's, its further ones objects attached to it; a mesh or no geometry a small
    placeholder block), each joint a joint
    relation (revolute and prismatic with their limits, continuous a revolute without
    limits, planar, fixed; a floating joint none), the root link stationary, every pose
    at the joints' zeros. What was mended or stood in for is noted on stderr and in the
    file's header. The file is written whole or not at all.
    """
    if output is not None and same_file(output, robot):
        raise click.UsageError(f"-o {output} names the URDF file read: give the assembly file its own name")
    imported = import_urdf(robot, scale)
    for note in imported.notes:
        click.echo(f"note: {robot}: {note}", err=True)
    if output is not None:
        write_text_atomically(output, imported.text)
    if as_json:
        echo_json(_document(robot, output, imported))
    elif output is None:
        click.echo(imported.text, nl=False)
    else:
        click.echo(_summary(robot, imported))
        click.echo(f"written: {output}")
