"""interlock for Python: exact infinitesimal assembly partitioning.

>>> import interlock
>>> c = interlock.read_contacts("examples/contacts/square_in_frame_2d.json")
>>> r = interlock.partition(c, motion="rigid")
>>> r.result, r.subset, r.twist
('separable', ['A'], (Fraction(-1, 1), Fraction(1, 1), Fraction(1, 1)))

Exact numbers. Every number the library returns is a ``fractions.Fraction``.
Every number it takes may be a ``Fraction``, an ``int``, a string that
interlock's files accept ("1/3", "-2", "0.1" is exactly 1/10, "1.25e-3"), or
a ``float``, taken as the exact value of its binary double (0.1 becomes
3602879701896397/36028797018963968, not 1/10: write "0.1" or Fraction(1, 10)
to mean a tenth). numpy integer and float scalars count as int and float.

Errors. Bad input of any kind raises ``InputError`` (a ValueError) with
``file``, ``place`` and ``problem``. Long calls release the GIL. Results
are dataclasses and, like ContactSet and Assembly, can be pickled.
"""

from __future__ import annotations

import json
import numbers
import operator
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

from ._errors import InputError
from . import _interlock as _native

__version__: str = _native.__version__

__all__ = [
    "Assembly", "Contact", "ContactSet", "InputError", "Mesh", "Partition", "PointPlane", "Separation",
    "UnionContact", "Verification", "MOTIONS", "METHODS", "find_contacts", "fraction", "partition", "read_assembly",
    "read_contacts", "solve", "twist_components", "verify", "write_contacts", "__version__",
]

Number = Union[Fraction, int, str, float]
MOTIONS = ("translation", "rigid")
METHODS = ("auto", "mcc", "sides", "subsets")
PYTHON_SOURCE = "<python>"


def fraction(value: Number, place: str = "") -> Fraction:
    """The exact value of ``value`` (see the module's docstring) as a Fraction;
    InputError (with ``place``) for anything that is not a finite number."""
    if isinstance(value, bool):
        raise InputError.at("", place, f"a boolean is not a number: {value!r}")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, numbers.Integral):
        return Fraction(operator.index(value))
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, (float, numbers.Real)):
        number = float(value)
        if number != number or number in (float("inf"), float("-inf")):
            raise InputError.at("", place, f"not a finite number: {value!r}")
        return Fraction(number)
    if isinstance(value, str):
        try:
            return _native.parse_rational(value)
        except ValueError as error:
            raise InputError.at("", place, str(error)) from None
    raise InputError.at("", place, f"not a number: {value!r} ({type(value).__name__})")


def _sequence(values: Any, place: str) -> list:
    # numpy arrays (and any other sequences) become lists of Python objects.
    if hasattr(values, "tolist"):
        values = values.tolist()
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise InputError.at("", place, f"expected a sequence, got {values!r}")
    return list(values)


def _fractions(values: Any, place: str) -> tuple:
    return tuple(fraction(value, f"{place}/{index}") for index, value in enumerate(_sequence(values, place)))


def _decimal(integer: int) -> str:
    # str() refuses more than sys.get_int_max_str_digits() digits; exact values may have more.
    if integer.bit_length() < 4096:
        return str(integer)
    digits, rest = [], abs(integer)
    while rest:
        rest, chunk = divmod(rest, 10**18)
        digits.append(str(chunk).zfill(18))
    return ("-" if integer < 0 else "") + "".join(reversed(digits)).lstrip("0")


def _text(value: Number, place: str) -> str:
    # Strings go to the C++ reader as written, so that its messages name them.
    if isinstance(value, str):
        return value
    number = fraction(value, place)
    if number.denominator == 1:
        return _decimal(number.numerator)
    return f"{_decimal(number.numerator)}/{_decimal(number.denominator)}"


def _texts(values: Any, place: str) -> list:
    return [_text(value, f"{place}/{index}") for index, value in enumerate(_sequence(values, place))]


def _require(value: Any, kind: type, name: str) -> Any:
    if not isinstance(value, kind):
        raise TypeError(f"{name} must be an interlock.{kind.__name__}, not {type(value).__name__}")
    return value


def _choice(value: str, allowed: Sequence[str], option: str) -> str:
    if value not in allowed:
        raise InputError.at("", option, f"unknown {option} {value!r} (one of {', '.join(allowed)})")
    return value


# ---------------------------------------------------------------------------
# Contacts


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


def _fields(value: Any, names: tuple) -> dict:
    # Dicts keep their keys, so that the reader names unknown or missing ones.
    if isinstance(value, Mapping):
        return dict(value)
    if isinstance(value, tuple) and not hasattr(value, names[0]):
        return dict(zip(names, value))
    return {name: getattr(value, name) for name in names}


def _plane_json(fields: dict, place: str) -> dict:
    for key in ("point", "normal"):
        if key in fields:
            fields[key] = _texts(fields[key], f"{place}/{key}")
    for key in ("moving", "fixed"):
        if key in fields:
            fields[key] = _part_key(fields[key], f"{place}/{key}")
    return fields


def _contact_json(contact: Any, place: str) -> dict:
    return _plane_json(_fields(contact, ("moving", "fixed", "point", "normal")), place)


def _union_json(contact: Any, place: str) -> dict:
    fields = _plane_json(_fields(contact, ("moving", "fixed", "any_of")), place)
    if "any_of" in fields:
        fields["any_of"] = [[_plane_json(_fields(plane, ("point", "normal")), f"{place}/any_of/{a}/{p}")
                             for p, plane in enumerate(_sequence(alternative, f"{place}/any_of/{a}"))]
                            for a, alternative in enumerate(_sequence(fields["any_of"], f"{place}/any_of"))]
    return fields


class ContactSet:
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
    def _wrap(cls, native: Any) -> "ContactSet":
        out = cls.__new__(cls)
        out._native = native
        return out

    @classmethod
    def from_json(cls, text: str, source: str = "<string>") -> "ContactSet":
        """An interlock-contacts/1 document given as text."""
        return cls._wrap(_native.parse_contacts(text, source))

    @property
    def ambient(self) -> int:
        return self._native.ambient

    @property
    def parts(self) -> list:
        return list(self._native.parts)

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
    _native.write_contacts(_require(contacts, ContactSet, "contacts")._native, str(path))


# ---------------------------------------------------------------------------
# Assemblies


@dataclass(frozen=True)
class Mesh:
    """A polyhedral part: exact 3-D vertices and polygon faces (vertex indices
    from 0, counter-clockwise seen from outside)."""
    name: str
    vertices: Any
    faces: Any


def _check_names(names: list, groups: Iterable[Iterable[str]], fixed: Iterable[str]) -> tuple:
    known = set(names)
    groups = [list(group) for group in groups]
    fixed = list(fixed)
    for g, group in enumerate(groups):
        for k, name in enumerate(group):
            if name not in known:
                raise InputError.at(PYTHON_SOURCE, f"/groups/{g}/{k}", f"unknown part {name!r}")
    for k, name in enumerate(fixed):
        if name not in known:
            raise InputError.at(PYTHON_SOURCE, f"/fixed/{k}", f"unknown part {name!r}")
    return groups, fixed


def _mesh_input(mesh: Mesh, place: str) -> tuple:
    vertices = [_fractions(v, f"{place}/vertices/{i}") for i, v in enumerate(_sequence(mesh.vertices, place + "/vertices"))]
    for i, vertex in enumerate(vertices):
        if len(vertex) != 3:
            raise InputError.at(PYTHON_SOURCE, f"{place}/vertices/{i}", f"{len(vertex)} coordinates (3 needed)")
    faces, used = [], {}
    for f, face in enumerate(_sequence(mesh.faces, place + "/faces")):
        face = _sequence(face, f"{place}/faces/{f}")
        if len(face) < 3:
            raise InputError.at(PYTHON_SOURCE, f"{place}/faces/{f}", f"face with {len(face)} vertices (at least 3 needed)")
        renumbered = []
        for k, index in enumerate(face):
            where = f"{place}/faces/{f}/{k}"
            if isinstance(index, bool) or not isinstance(index, numbers.Integral):
                raise InputError.at(PYTHON_SOURCE, where, f"a vertex index is an integer, not {index!r}")
            index = operator.index(index)
            if not 0 <= index < len(vertices):
                raise InputError.at(PYTHON_SOURCE, where, f"vertex index {index} out of range ({len(vertices)} vertices)")
            renumbered.append(used.setdefault(index, len(used)))
        faces.append(renumbered)
    if not faces:
        raise InputError.at(PYTHON_SOURCE, place + "/faces", "no faces")
    # Only the vertices the faces use, in the order they first use them (as the file readers keep them).
    kept = sorted(used, key=used.get)
    return mesh.name, [vertices[i] for i in kept], faces


class Assembly:
    """Parts before contact analysis: meshes, planar polygons or a voxel
    puzzle, with the groups and the ground (``fixed``) the input asks for.
    Made by ``read_assembly``, ``Assembly.from_meshes`` or
    ``Assembly.from_polygons``."""

    @classmethod
    def _wrap(cls, native: Any) -> "Assembly":
        out = cls.__new__(cls)
        out._native = native
        return out

    @classmethod
    def from_meshes(cls, meshes: Union[Mapping[str, tuple], Iterable[Mesh]], groups: Iterable[Iterable[str]] = (),
                    fixed: Iterable[str] = (), source: str = PYTHON_SOURCE) -> "Assembly":
        """Polyhedral parts from vertex and face arrays: ``meshes`` maps names
        to (vertices, faces), or is a list of Mesh. Vertices are rows of 3
        exact numbers (lists or numpy arrays of ints, Fractions, strings or
        floats); faces are lists of vertex indices. Errors are placed as
        ``/parts/I/vertices/J/K``, ``/parts/I/faces/J/K``, ``/groups/...``."""
        if isinstance(meshes, Mapping):
            meshes = [Mesh(name, *value) for name, value in meshes.items()]
        inputs = [_mesh_input(mesh if isinstance(mesh, Mesh) else Mesh(*mesh), f"/parts/{i}")
                  for i, mesh in enumerate(meshes)]
        names = [name for name, _, _ in inputs]
        for i, name in enumerate(names):
            if not isinstance(name, str) or not name:
                raise InputError.at(PYTHON_SOURCE, f"/parts/{i}/name", "a part name is a nonempty string")
            if names.index(name) != i:
                raise InputError.at(PYTHON_SOURCE, f"/parts/{i}/name", f"duplicate part name {name!r}")
        if len(names) < 2:
            raise InputError.at(PYTHON_SOURCE, "/parts", f"{len(names)} parts (at least 2 needed)")
        groups, fixed = _check_names(names, groups, fixed)
        return cls._wrap(_native.mesh_assembly(inputs, groups, fixed, source))

    @classmethod
    def from_polygons(cls, polygons: Mapping[str, Any], groups: Iterable[Iterable[str]] = (),
                      fixed: Iterable[str] = (), source: str = PYTHON_SOURCE) -> "Assembly":
        """Planar parts: ``polygons`` maps names to simple polygons (rows of 2
        exact numbers). Checked as an interlock-polygons/1 file is (simple,
        made counter-clockwise, names), errors placed as in that document."""
        document = {"format": "interlock-polygons/1",
                    "parts": [{"name": name, "polygon": [_texts(p, f"/parts/{i}/polygon/{k}")
                                                         for k, p in enumerate(_sequence(points, f"/parts/{i}/polygon"))]}
                              for i, (name, points) in enumerate(polygons.items())],
                    "groups": [list(group) for group in groups], "fixed": list(fixed)}
        return cls._wrap(_native.parse_assembly_json(json.dumps(document), source))

    @property
    def kind(self) -> str:
        """"meshes", "polygons" or "voxels"."""
        return self._native.kind

    @property
    def ambient(self) -> int:
        return self._native.ambient

    @property
    def parts(self) -> list:
        return list(self._native.parts)

    @property
    def groups(self) -> list:
        return [list(group) for group in self._native.groups]

    @property
    def fixed(self) -> list:
        return list(self._native.fixed)

    @property
    def notes(self) -> list:
        return list(self._native.notes)

    @property
    def source(self) -> str:
        return self._native.source

    @property
    def tolerance(self) -> list:
        """What snapping to ``read_assembly``'s tolerance did (a summary line first)."""
        return list(self._native.tolerance)

    @property
    def meshes(self) -> list:
        """Mesh parts, exact (empty unless kind is "meshes")."""
        return [Mesh(name, vertices, faces) for name, vertices, faces in self._native.meshes()]

    @property
    def polygons(self) -> dict:
        """name -> points (empty unless kind is "polygons")."""
        return {name: points for name, points in self._native.polygons()}

    def __reduce__(self):
        # Voxel puzzles are read again from their file; meshes and polygons travel exactly.
        if self.kind == "meshes":
            return (_assembly_from_meshes, (self.meshes, self.groups, self.fixed, self.source))
        if self.kind == "polygons":
            return (_assembly_from_polygons, (self.polygons, self.groups, self.fixed, self.source))
        return (read_assembly, (self.source,))

    def __repr__(self) -> str:
        return f"Assembly({self.kind}, {len(self.parts)} parts, source {self.source!r})"


def _assembly_from_meshes(meshes, groups, fixed, source):
    return Assembly.from_meshes(meshes, groups, fixed, source)


def _assembly_from_polygons(polygons, groups, fixed, source):
    return Assembly.from_polygons(polygons, groups, fixed, source)


def read_assembly(path: Any, tolerance: Optional[Number] = None) -> Assembly:
    """Anything ``interlock solve`` reads: a directory of meshes (OFF, OBJ,
    STL, PLY), a mesh file, an interlock-assembly/1 manifest, a COMPAS
    assembly, interlock-polygons/1, or a voxel puzzle (.puz). ``tolerance``
    (> 0) snaps float meshes to common planes first."""
    distance = None if tolerance is None else fraction(tolerance, "tolerance")
    return Assembly._wrap(_native.read_assembly(str(path), distance))


def find_contacts(assembly: Assembly, bound: str = "outer") -> ContactSet:
    """The exact contacts between the parts. ``bound`` ("outer" or "inner")
    chooses, for rigid motion, how segment contacts with several separating
    planes are bounded; ``solve`` uses both."""
    _require(assembly, Assembly, "assembly")
    return ContactSet._wrap(_native.find_contacts(assembly._native, _choice(bound, ("outer", "inner"), "bound")))


# ---------------------------------------------------------------------------
# Deciding


@dataclass(frozen=True)
class Separation:
    subset: list
    twist: tuple


@dataclass
class Partition:
    """The answer. ``result`` is "separable", "interlocked" or "undecided"
    (solve, rigid motion only); when separable, ``subset`` (part names) moves
    with the exact ``twist`` (a primitive integer vector of Fractions, D
    components named by ``twist_components``) while the rest stays."""
    result: str
    subset: list
    twist: tuple
    motion: str
    method: str
    bound: str
    separations: list
    stats: dict
    contacts: Optional[ContactSet] = None
    tried_subset: list = field(default_factory=list)
    tried_twist: tuple = ()
    inner: Optional[ContactSet] = None
    violated_contacts: list = field(default_factory=list)
    violated_unions: list = field(default_factory=list)
    segment_contacts: list = field(default_factory=list)
    contact_seconds: float = 0.0
    partition_seconds: float = 0.0

    @property
    def separable(self) -> bool:
        return self.result == "separable"


@dataclass(frozen=True)
class Verification:
    """``valid``: no contact violated and a nonzero twist; ``violated`` and
    ``violated_unions`` index ``contacts.contacts`` and ``.union_contacts``."""
    valid: bool
    violated: list
    violated_unions: list = field(default_factory=list)
    zero_twist: bool = False
    contacts_checked: int = 0


def _indices(names: Iterable[str], parts: list, option: str) -> list:
    if isinstance(names, str):
        names = [names]
    out = []
    for k, name in enumerate(names):
        if name not in parts:
            raise InputError.at("", f"{option}/{k}", f"unknown part {name!r}")
        out.append(parts.index(name))
    return out


def _options(parts: list, method: str, fixed: Iterable[str], groups: Iterable[Iterable[str]]) -> tuple:
    _choice(method, METHODS, "method")
    glued = [_indices(group, parts, f"groups/{g}") for g, group in enumerate(groups)]
    stationary = _indices(fixed, parts, "fixed")
    if stationary:
        glued.append(stationary)
    return glued, stationary


def _answer(raw: dict, motion: str) -> Partition:
    raw["separations"] = [Separation(list(s), t) for s, t in raw["separations"]]
    for key in ("contacts", "inner"):
        if raw.get(key) is not None:
            raw[key] = ContactSet._wrap(raw[key])
    return Partition(motion=motion, **raw)


def partition(contacts: ContactSet, motion: str = "translation", method: str = "auto", fixed: Iterable[str] = (),
              groups: Iterable[Iterable[str]] = (), all: bool = False, check_certificates: bool = False,
              threads: int = 0) -> Partition:
    """Is there a nonempty proper subset that can move by an infinitesimal
    ``motion`` ("translation" or "rigid") without colliding with the rest?
    ``fixed`` parts are glued into the ground (the reported subset is the
    side without them); each of ``groups`` moves as one body; ``method`` as
    the CLI's --method; ``all`` reports every movable subset found
    (``separations``). Exact; releases the GIL."""
    _require(contacts, ContactSet, "contacts")
    _choice(motion, MOTIONS, "motion")
    glued, stationary = _options(contacts.parts, method, fixed, groups)
    raw = _native.partition(contacts._native, motion, method, all, glued, stationary, check_certificates, threads)
    return _answer(raw, motion)


def solve(assembly: Assembly, motion: str = "translation", method: str = "auto", fixed: Iterable[str] = (),
          groups: Iterable[Iterable[str]] = (), all: bool = False, check_certificates: bool = False,
          threads: int = 0) -> Partition:
    """find_contacts, then partition, as ``interlock solve``: the assembly's
    own groups and ground are used (``fixed`` replaces the ground); under
    rigid motion both bounds of segment contacts are tried, and the result
    may be "undecided" (then ``tried_subset``, ``tried_twist``, ``inner``,
    ``violated_contacts``, ``violated_unions`` and ``segment_contacts`` say
    why). ``contacts`` holds the contacts that decided."""
    _require(assembly, Assembly, "assembly")
    _choice(motion, MOTIONS, "motion")
    glued, stationary = _options(assembly.parts, method, fixed, groups)
    raw = _native.solve(assembly._native, motion, method, all, glued, stationary, check_certificates, threads)
    return _answer(raw, motion)


def verify(contacts: ContactSet, motion: str, subset: Iterable[str], twist: Iterable[Number]) -> Verification:
    """Does ``subset`` (part names), moved with ``twist`` while the rest
    stays, violate no contact to first order? Exact."""
    _require(contacts, ContactSet, "contacts")
    _choice(motion, MOTIONS, "motion")
    subset = [subset] if isinstance(subset, str) else list(subset)
    _indices(subset, contacts.parts, "subset")
    values = _fractions(twist, "twist")
    expected = len(twist_components(contacts.ambient, motion))
    if len(values) != expected:
        raise InputError.at("", "twist", f"{len(values)} components given, {expected} expected")
    return Verification(**_native.verify(contacts._native, motion, subset, list(values)))


def twist_components(ambient: int, motion: str) -> list:
    """Names of the twist's components: ["vx", "vy", "vz", "wx", "wy", "wz"] for spatial rigid motion, ..."""
    return list(_native.twist_components(ambient, _choice(motion, MOTIONS, "motion")))
