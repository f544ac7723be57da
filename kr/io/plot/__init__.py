"""Orthographic drawings of an assembly and its relations, written as PNG or SVG (``kr plot``).

- :func:`render` (:mod:`~kr.io.plot.render`) -- the :class:`Drawing` of a knowledge base
  in one view: the bodies, the contact patches, the relations, each ``--dof`` body's
  freedoms, labels that do not overlap with leaders to what they name, and a legend.
- :mod:`~kr.io.plot.primitives` -- :class:`Line`, :class:`Polyline`, :class:`Dot`,
  :class:`Text`, :class:`Drawing`, and the checked view and size (:func:`parse_size`,
  :func:`check_size`, :func:`view_rotation`, :data:`VIEWS`).
- :mod:`~kr.io.plot.bodies` -- bodies as drawn (:func:`block_corners`).
- :mod:`~kr.io.plot.contacts` -- an against's contact patch (:class:`Patch`).
- :mod:`~kr.io.plot.freedoms` -- a body's freedoms from ``kr dof``'s twists (:class:`Freedom`).
- :mod:`~kr.io.plot.labels` -- label placement (:class:`Label`).
- :mod:`~kr.io.plot.layout` -- the fit, the legend, hatching.
- :func:`to_png`, :func:`png_from_pixels` (:mod:`~kr.io.plot.png`), :func:`to_svg`,
  :func:`xml_text`, :func:`xml_attribute` (:mod:`~kr.io.plot.svg`) -- the writers.

Glossary: *u*, *v* -- view coordinates in world units (u right, v up); image
coordinates are pixels, x right and y down, so the world's up is the image's -y.
``scale`` -- pixels per world unit.
"""

from __future__ import annotations

from kr.io.plot.bodies import block_corners
from kr.io.plot.contacts import Patch, contact_patch
from kr.io.plot.freedoms import Freedom, freedoms_of
from kr.io.plot.labels import Label, place_labels
from kr.io.plot.png import png_from_pixels, to_png
from kr.io.plot.primitives import (
    MAX_SIZE,
    MIN_SIZE,
    VIEWS,
    Dot,
    Drawing,
    Line,
    Point,
    Polyline,
    Text,
    check_size,
    parse_size,
    view_rotation,
)
from kr.io.plot.render import DOF_COLOURS, OTHER_COLOURS, RELATION_COLOURS, label_text, moving_group, render
from kr.io.plot.svg import to_svg, xml_attribute, xml_text

__all__ = [
    "VIEWS", "RELATION_COLOURS", "OTHER_COLOURS", "DOF_COLOURS", "Point", "Line", "Polyline", "Dot", "Text",
    "Drawing", "render", "to_png", "to_svg", "png_from_pixels", "parse_size", "check_size", "view_rotation",
    "block_corners", "xml_text", "xml_attribute", "MIN_SIZE", "MAX_SIZE", "Patch", "contact_patch", "Freedom",
    "freedoms_of", "Label", "place_labels", "label_text", "moving_group",
]
