"""A URDF file read as a small tree of XML elements, each with the place it starts at.

URDF is plain XML without a DTD. It is parsed with :mod:`xml.parsers.expat` directly:
expat gives each element's line and column, and it is what Python's other XML readers
are built on, without their imports (``xml.sax`` pulls in ``urllib``, ``http`` and
``ssl``; issue 13 keeps those out of start-up). A document type declaration is refused
before anything in it is read, so no entity is ever declared or expanded (a file built
to explode, "billion laughs", never gets the chance); an entity reference is then an
error of expat's own. A file larger than :data:`MAX_BYTES` is refused unread, and one of
more than :data:`MAX_ELEMENTS` elements when the next one starts (each is kept, with its place).

- :class:`Place` -- ``FILE:LINE:COL`` as data (a :class:`kr.errors.Problem`'s mark).
- :class:`Element` -- a tag, its attributes, its child elements and its place.
- :func:`read_xml` -- a file's root element, or a :class:`kr.errors.LoadError` at its place.
- :data:`MAX_BYTES`, :data:`MAX_ELEMENTS` -- the largest file read, the most elements kept.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat

from kr.errors import LoadError, Problem

__all__ = ["Place", "Element", "read_xml", "parse_xml", "MAX_BYTES", "MAX_ELEMENTS"]

#: The largest URDF read, in bytes: a robot of thousands of links is far smaller.
MAX_BYTES = 16 * 1024 * 1024
#: The most elements a URDF may hold: a link or a joint takes about ten, so 20,000 of them fit; each
#: element is kept in memory with its place (a file of 16 MiB of ``<a/>`` would hold four million).
MAX_ELEMENTS = 200_000


@dataclass(frozen=True, slots=True)
class Place:
    """Where something is in a file: ``line`` and ``column`` count from 1."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass(slots=True)
class Element:
    """One XML element: ``tag``, ``attributes`` as written, ``children`` (elements only) and its ``place``."""

    tag: str
    attributes: dict[str, str]
    place: Place
    children: list[Element] = field(default_factory=list)

    def all(self, tag: str) -> list[Element]:
        """The child elements called ``tag``, in file order."""
        return [child for child in self.children if child.tag == tag]

    def first(self, tag: str) -> Element | None:
        """The first child element called ``tag``, or None."""
        return next((child for child in self.children if child.tag == tag), None)

    def label(self) -> str:
        """The element as a message names it: ``<joint name="elbow">``, or ``<origin>``."""
        name = self.attributes.get("name")
        return f"<{self.tag}>" if name is None else f"<{self.tag} name={_quoted(name)}>"


def _quoted(text: str) -> str:
    shown = text if len(text) <= 60 else f"{text[:60]}…' ({len(text)} characters)"
    return f'"{shown}"'


class _Refused(Exception):
    """Raised from a handler to stop expat at a construct refused (the handler knows the place)."""

    def __init__(self, place: Place, message: str) -> None:
        super().__init__(message)
        self.place, self.message = place, message


def read_xml(path: str | os.PathLike[str]) -> Element:
    """The root element of the XML file ``path``.

    Raises :class:`kr.errors.LoadError` for a file larger than :data:`MAX_BYTES`, one
    that is not well-formed XML (at expat's line and column), one with a document type
    declaration or more than :data:`MAX_ELEMENTS` elements; :class:`OSError` when it
    cannot be read.
    """
    file = str(path)
    with Path(path).open("rb") as handle:
        data = handle.read(MAX_BYTES + 1)
    if len(data) > MAX_BYTES:
        raise LoadError([Problem(file, f"expected a URDF file of at most {MAX_BYTES} bytes, got a larger one")])
    return parse_xml(data, file)


def parse_xml(data: bytes, file: str = "<string>") -> Element:
    """The root element of the XML document ``data`` (see :func:`read_xml`)."""
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[Element] = []
    roots: list[Element] = []
    count = [0]

    def here() -> Place:
        return Place(file, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)

    def start(tag: str, attributes: dict[str, str]) -> None:
        count[0] += 1
        if count[0] > MAX_ELEMENTS:
            raise _Refused(here(), f"expected at most {MAX_ELEMENTS} XML elements in a URDF, got more")
        element = Element(tag, dict(attributes), here())
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(tag: str) -> None:
        stack.pop()

    def doctype(name: str, *_: object) -> None:
        # expat reports the declaration past its name; its place is where '<!DOCTYPE' starts
        start = data.rfind(b"<!DOCTYPE", 0, max(parser.CurrentByteIndex, 0) + 1)
        place = here() if start < 0 else Place(file, data.count(b"\n", 0, start) + 1,
                                                start - data.rfind(b"\n", 0, start))
        raise _Refused(place, f"expected a URDF without a document type declaration (<!DOCTYPE {name} ...>): "
                              "kr reads no DTD and expands no entity")

    def entity(name: str, *_: object) -> None:  # only reachable inside a DOCTYPE, refused first; kept as a guard
        raise _Refused(here(), f"expected no entity declarations, got <!ENTITY {name} ...>")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    try:
        parser.Parse(data, True)
    except _Refused as refused:
        raise LoadError([Problem(refused.place, refused.message)]) from None
    except expat.ExpatError as err:
        place = Place(file, err.lineno, err.offset + 1)
        raise LoadError([Problem(place, f"expected well-formed XML, got {expat.errors.messages[err.code]}")]) from None
    if not roots:  # expat reports a document without an element itself; kept for the type checker
        raise LoadError([Problem(Place(file, 1, 1), "expected an XML element, got none")])
    return roots[0]
