"""``kr plot``: an orthographic picture of the assembly and its relations, as PNG or SVG."""

from __future__ import annotations

from pathlib import Path

import click

from cli.common import FILE_ARGUMENT, RULES_OPTION, open_kb
from kr.io.plot import VIEWS, parse_size, render, to_png, to_svg
from kr.model.files import write_bytes_atomically, write_text_atomically

__all__ = ["plot"]

_SUFFIXES = (".png", ".svg")


@click.command()
@FILE_ARGUMENT
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False), metavar="OUT.png|OUT.svg",
              help="Where to write the picture (default: FILE's stem + .png here); .svg writes SVG.")
@click.option("--view", type=click.Choice(list(VIEWS)), default="iso", show_default=True,
              help="top: down z; front: along +y; side: along -x; iso: from (1, -1, 1).")
@click.option("--size", "size", default="800x600", show_default=True, metavar="WxH",
              help="The image's width and height in pixels.")
@click.option("--labels/--no-labels", default=True, show_default=True,
              help="Label each body with its name and DOF code, and each feature a relation names.")
@click.option("--feature-labels/--no-feature-labels", default=True, show_default=True,
              help="With --labels, label the features relations name too.")
@click.option("--dof", "dof", multiple=True, metavar="BODY",
              help="Draw BODY's freedoms (as kr dof BODY): slides as arrows from its centre, turns as their "
                   "axes; repeatable.")
@RULES_OPTION
def plot(file: str, output: str | None, view: str, size: str, labels: bool, feature_labels: bool,
         dof: tuple[str, ...], rules: str) -> None:
    """Draw FILE's assembly and its relations; print the path written.

    Blocks are drawn as their 12 edges, cylinders as their end circles and silhouette
    lines, spheres as their outline, stationary bodies darker and hatched. Each against
    shows its contact patch (where the faces overlap, filled; a line contact as a thick
    line, a point contact as a dot). Each relation is a segment between its two
    features' origins (attached: the two bodies' origins), coloured by kind (see the
    legend). Each body is labelled with its name and the code of what it can do alone
    (as kr dof, simplified with --rules) and, when it cannot move alone, the first group
    of its cooperative order (kr groups) that can, with that group's code; labels never
    overlap and each has a leader to what it names. --dof BODY draws what BODY can do.
    """
    out = Path(output) if output is not None else Path(Path(file).stem + ".png")
    if out.suffix.lower() not in _SUFFIXES:
        raise click.BadParameter(f"expected OUT ending in .png or .svg, got {str(out)!r}",
                                 param_hint="'-o' / '--output'")
    try:
        pixels = parse_size(size)
    except ValueError as err:
        raise click.BadParameter(str(err), param_hint="'--size'") from err
    drawing = render(open_kb(file, rules), view, pixels, labels, dof, feature_labels)
    if out.suffix.lower() == ".svg":
        write_text_atomically(out, to_svg(drawing))
    else:
        write_bytes_atomically(out, to_png(drawing))
    click.echo(str(out))
