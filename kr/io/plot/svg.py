"""Drawings as SVG text, every number through the one formatter, so the same drawing gives the same bytes.

- :func:`to_svg` -- a :class:`~kr.io.plot.primitives.Drawing` as SVG: one ``<g>`` per
  group in order of first appearance (``class`` the group's kind, ``id`` its name:
  ``<g class="body" id="B1">``, ``<g class="dof" data-body="B1">``, ``<g class="contacts">``),
  each primitive an element whose ``class`` is its role (``patch``, ``label``,
  ``leader``, ``arrow``, ``axis``, ...).
- :func:`xml_text`, :func:`xml_attribute` -- text escaped for SVG.
"""

from __future__ import annotations

from kr.geometry.formatting import number_text
from kr.geometry.tolerance import SVG_PIXEL_ROUNDING
from kr.io.plot.png import DASH, GAP
from kr.io.plot.primitives import Dot, Drawing, Line, Polyline, Primitive

__all__ = ["to_svg", "xml_text", "xml_attribute"]


def _num(x: float) -> str:
    return number_text(x, SVG_PIXEL_ROUNDING)


def _svg_element(prim: Primitive) -> str:
    role = f' class={xml_attribute(prim.role)}' if prim.role else ""
    if isinstance(prim, Line):
        (x0, y0), (x1, y1) = prim.start, prim.end
        dash = f' stroke-dasharray="{_num(DASH)} {_num(GAP)}"' if prim.dashed else ""
        return (f'<line{role} x1="{_num(x0)}" y1="{_num(y0)}" x2="{_num(x1)}" y2="{_num(y1)}" '
                f'stroke="{prim.colour}" stroke-width="{_num(prim.width)}"{dash}/>')
    if isinstance(prim, Polyline):
        tag = "polygon" if prim.closed else "polyline"
        points = " ".join(f"{_num(x)},{_num(y)}" for x, y in prim.points)
        fill = f'fill="{prim.fill}"' if prim.fill is not None and prim.closed else 'fill="none"'
        return (f'<{tag}{role} points="{points}" {fill} stroke="{prim.colour}" '
                f'stroke-width="{_num(prim.width)}"/>')
    if isinstance(prim, Dot):
        (x, y) = prim.centre
        return f'<circle{role} cx="{_num(x)}" cy="{_num(y)}" r="{_num(prim.radius)}" fill="{prim.colour}"/>'
    x, y = prim.at
    return (f'<text{role} x="{_num(x)}" y="{_num(y + 7 * prim.scale)}" font-family="monospace" '
            f'font-size="{_num(10 * prim.scale)}" fill="{prim.colour}">{xml_text(prim.text)}</text>')


# What XML text and a double-quoted attribute cannot hold as is. Kept here rather than
# imported from xml.sax.saxutils, which pulls in urllib, http and ssl for two replaces.
_XML_TEXT = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\r": "&#13;"})
_XML_ATTRIBUTE = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;",
                                "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})


def xml_text(text: str) -> str:
    """``text`` as XML character data: ``&``, ``<`` and ``>`` escaped, and a carriage return
    kept as a character reference (a parser reads a bare one as a line feed)."""
    return text.translate(_XML_TEXT)


def xml_attribute(text: str) -> str:
    """``text`` as a double-quoted XML attribute value, quotes included (line breaks and
    tabs kept as character references, which an attribute would otherwise fold to blanks)."""
    return '"' + text.translate(_XML_ATTRIBUTE) + '"'


def to_svg(drawing: Drawing) -> str:
    """The drawing as SVG text: one ``<g>`` per group (a body's ``class="body"``, ``id`` its
    name; then the contacts, the relations, the feature labels, each ``--dof`` body's
    freedoms, ``class="dof"`` with ``data-body`` its name, and the legend), each element's
    ``class`` its role."""
    lines = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{drawing.width}" height="{drawing.height}" '
             f'viewBox="0 0 {drawing.width} {drawing.height}">',
             f'<rect width="{drawing.width}" height="{drawing.height}" fill="{drawing.background}"/>']
    for group in drawing.groups():
        kind, _, name = group.partition(" ")
        # A body's group has its name as id; any other named group (a --dof body's) says whose it is.
        key = "id" if kind == "body" else "data-body"
        attrs = f'class="{kind}" {key}={xml_attribute(name)}' if name else f'class="{kind}"'
        lines.append(f"<g {attrs}>")
        lines.extend("  " + _svg_element(p) for p in drawing.in_group(group))
        lines.append("</g>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"
