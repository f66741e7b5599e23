"""Contacts: what ``partition`` decides on, from files or built in Python."""

from __future__ import annotations

import json
import numbers
import operator
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

from ._errors import InputError
from ._numbers import PYTHON_SOURCE, Wrapper, fields, forward, require, sequence, texts
from . import _interlock as _native


@dataclass(frozen=True)
class PointPlane:
    """One point-plane constraint: normal . velocity(point) >= 0."""
    point: tuple
    normal: tuple


@dataclass(frozen=True)
class Contact:
    """A regular contact: ``normal`` points from ``fixed`` into ``moving``
    (part names); the twist of moving relative to fixed must satisfy
    normal . velocity(point) >= 0."""
    moving: str
    fixed: str
    point: tuple
    normal: tuple


@dataclass(frozen=True)
class UnionContact:
    """A degenerate contact: at least one alternative (a list of
    PointPlanes, all of which must hold) must hold."""
    moving: str
    fixed: str
    any_of: tuple


def _part_key(part: Any, place: str) -> Any:
    if isinstance(part, str):
        return part
    if isinstance(part, numbers.Integral) and not isinstance(part, bool):
        return operator.index(part)
    raise InputError.at(PYTHON_SOURCE, place, f"a part is a name or an index, not {part!r}")


def _plane_json(plane: dict, place: str) -> dict:
    for key in ("point", "normal"):
        if key in plane:
            plane[key] = texts(plane[key], f"{place}/{key}")
    for key in ("moving", "fixed"):
        if key in plane:
            plane[key] = _part_key(plane[key], f"{place}/{key}")
    return plane


def _contact_json(contact: Any, place: str) -> dict:
    return _plane_json(fields(contact, ("moving", "fixed", "point", "normal")), place)


def _union_json(contact: Any, place: str) -> dict:
    union = _plane_json(fields(contact, ("moving", "fixed", "any_of")), place)
    if "any_of" in union:
        union["any_of"] = [[_plane_json(fields(plane, ("point", "normal")), f"{place}/any_of/{a}/{p}")
                            for p, plane in enumerate(sequence(alternative, f"{place}/any_of/{a}"))]
                           for a, alternative in enumerate(sequence(union["any_of"], f"{place}/any_of"))]
    return union


class ContactSet(Wrapper):
    """Named parts and the point-plane and union contacts between them: what
    ``partition`` decides on. Made by ``read_contacts``, ``find_contacts`` or
    from Python::

        ContactSet(["peg", "block"], [Contact("peg", "block", (1, -1, 0), (-1, 0, 0)), ...])

    Contacts may be Contact/UnionContact objects or dicts with the keys of an
    interlock-contacts/1 file (docs/formats.md); parts are named or indexed;
    the ambient dimension (2 or 3) is the length of the points. The input is
    checked exactly as a file is, errors placed as JSON pointers into that
    equivalent document (file ``<python>``)."""

    def __init__(self, parts: Sequence[str], contacts: Iterable[Any] = (), union_contacts: Iterable[Any] = (),
                 description: str = "", source: str = PYTHON_SOURCE):
        document = {"format": "interlock-contacts/1", "description": description, "parts": list(parts),
                    "contacts": [_contact_json(c, f"/contacts/{i}") for i, c in enumerate(contacts)],
                    "union_contacts": [_union_json(u, f"/union_contacts/{i}") for i, u in enumerate(union_contacts)]}
        self._native = _native.parse_contacts(json.dumps(document), source)

    @classmethod
    def from_json(cls, text: str, source: str = "<string>") -> "ContactSet":
        """An interlock-contacts/1 document given as text."""
        return cls._wrap(_native.parse_contacts(text, source))

    ambient = forward("ambient", doc="2 or 3")
    parts = forward("parts", list)

    @property
    def contacts(self) -> list:
        names = self._native.parts
        return [Contact(names[m], names[f], p, n) for m, f, p, n in self._native.contacts()]

    @property
    def union_contacts(self) -> list:
        names = self._native.parts
        return [UnionContact(names[m], names[f], tuple(tuple(PointPlane(p, n) for p, n in alt) for alt in alts))
                for m, f, alts in self._native.union_contacts()]

    @property
    def counts(self) -> dict:
        """What the contact analysis counted (``find_contacts`` only)."""
        return dict(self._native.counts())

    @property
    def notes(self) -> list:
        return list(self._native.notes())

    def to_json(self, description: str = "") -> str:
        """The contacts as an interlock-contacts/1 document that reads back exactly."""
        return self._native.to_json(description)

    def __reduce__(self):
        return (ContactSet.from_json, (self.to_json(), "<pickle>"))

    def __eq__(self, other: object) -> bool:
        # The same contacts (the analysis' explanation aside).
        if not isinstance(other, ContactSet):
            return NotImplemented
        return (self.ambient, self.parts, self.contacts, self.union_contacts) == (
            other.ambient, other.parts, other.contacts, other.union_contacts)

    __hash__ = None

    def __repr__(self) -> str:
        return (f"ContactSet({len(self._native.parts)} parts, {len(self._native.contacts())} contacts, "
                f"{len(self._native.union_contacts())} union contacts, ambient {self.ambient})")


def read_contacts(path: Any) -> ContactSet:
    """An interlock-contacts/1 file."""
    return ContactSet._wrap(_native.read_contacts(str(path)))


def write_contacts(contacts: ContactSet, path: Any) -> None:
    """Writes an interlock-contacts/1 file that read_contacts reads back exactly."""
    _native.write_contacts(require(contacts, ContactSet, "contacts")._native, str(path))
