"""Assemblies: parts before contact analysis (meshes, planar polygons,
voxel puzzles), from files or built in Python."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Iterable, Mapping, Optional, Union

from ._contacts import ContactSet
from ._errors import InputError
from ._numbers import (PYTHON_SOURCE, Number, Wrapper, choice, forward, fraction, fractions, index, require,
                       sequence, texts)
from . import _interlock as _native


@dataclass(frozen=True)
class Mesh:
    """A polyhedral part: exact 3-D vertices and polygon faces (vertex indices
    from 0, counter-clockwise seen from outside)."""
    name: str
    vertices: Any
    faces: Any


@dataclass(frozen=True)
class Voxels:
    """A voxel puzzle: ``labels[x][y][z]`` is 0 (empty) or the label of the
    part owning the unit cube [x, x+1] x [y, y+1] x [z, z+1]; ``names``
    maps labels to part names."""
    labels: list
    names: dict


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
    vertices = [fractions(v, f"{place}/vertices/{i}") for i, v in enumerate(sequence(mesh.vertices, place + "/vertices"))]
    for i, vertex in enumerate(vertices):
        if len(vertex) != 3:
            raise InputError.at(PYTHON_SOURCE, f"{place}/vertices/{i}", f"{len(vertex)} coordinates (3 needed)")
    faces, used = [], {}
    for f, face in enumerate(sequence(mesh.faces, place + "/faces")):
        face = sequence(face, f"{place}/faces/{f}")
        if len(face) < 3:
            raise InputError.at(PYTHON_SOURCE, f"{place}/faces/{f}", f"face with {len(face)} vertices (at least 3 needed)")
        renumbered = []
        for k, vertex in enumerate(face):
            where = f"{place}/faces/{f}/{k}"
            vertex = index(vertex, where)
            if not 0 <= vertex < len(vertices):
                raise InputError.at(PYTHON_SOURCE, where, f"vertex index {vertex} out of range ({len(vertices)} vertices)")
            renumbered.append(used.setdefault(vertex, len(used)))
        faces.append(renumbered)
    if not faces:
        raise InputError.at(PYTHON_SOURCE, place + "/faces", "no faces")
    # Only the vertices the faces use, in the order they first use them (as the file readers keep them).
    kept = sorted(used, key=used.get)
    return mesh.name, [vertices[i] for i in kept], faces


def _voxel_cells(labels: Any) -> tuple:
    """(shape, labels in .puz order: x fastest, then y, then z)."""
    grid = [[sequence(row, f"/voxels/{x}/{y}", PYTHON_SOURCE)
             for y, row in enumerate(sequence(plane, f"/voxels/{x}", PYTHON_SOURCE))]
            for x, plane in enumerate(sequence(labels, "/voxels", PYTHON_SOURCE))]
    shape = (len(grid), len(grid[0]) if grid else 0, len(grid[0][0]) if grid and grid[0] else 0)
    if 0 in shape:
        raise InputError.at(PYTHON_SOURCE, "/voxels", f"an empty grid (shape {shape})")
    for x, plane in enumerate(grid):
        if len(plane) != shape[1]:
            raise InputError.at(PYTHON_SOURCE, f"/voxels/{x}", f"{len(plane)} rows ({shape[1]} in /voxels/0)")
        for y, row in enumerate(plane):
            if len(row) != shape[2]:
                raise InputError.at(PYTHON_SOURCE, f"/voxels/{x}/{y}", f"{len(row)} cells ({shape[2]} in /voxels/0/0)")
    cells = []
    for z in range(shape[2]):
        for y in range(shape[1]):
            for x in range(shape[0]):
                label = index(grid[x][y][z], f"/voxels/{x}/{y}/{z}")
                if label < 0:
                    raise InputError.at(PYTHON_SOURCE, f"/voxels/{x}/{y}/{z}", f"negative label {label} (0 is empty)")
                cells.append(label)
    return shape, cells


def _voxel_names(labels: list, names: Optional[Mapping[int, str]]) -> dict:
    """label -> part name, labels increasing; str(label) unless ``names`` says."""
    chosen = {}
    for label in labels:
        name = str(label) if names is None or label not in names else names[label]
        if not isinstance(name, str) or not name:
            raise InputError.at(PYTHON_SOURCE, f"/names/{label}", "a part name is a nonempty string")
        chosen[label] = name
    if len(set(chosen.values())) != len(chosen):
        raise InputError.at(PYTHON_SOURCE, "/names", "two labels with the same part name")
    return chosen


class Assembly(Wrapper):
    """Parts before contact analysis: meshes, planar polygons or a voxel
    puzzle, with the groups and the ground (``fixed``) the input asks for.
    Made by ``read_assembly``, ``Assembly.from_meshes``,
    ``Assembly.from_polygons`` or ``Assembly.from_voxels``."""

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
                    "parts": [{"name": name, "polygon": [texts(p, f"/parts/{i}/polygon/{k}")
                                                         for k, p in enumerate(sequence(points, f"/parts/{i}/polygon"))]}
                              for i, (name, points) in enumerate(polygons.items())],
                    "groups": [list(group) for group in groups], "fixed": list(fixed)}
        return cls._wrap(_native.parse_assembly_json(json.dumps(document), source))

    @classmethod
    def from_voxels(cls, labels: Any, names: Optional[Mapping[int, str]] = None, groups: Iterable[Iterable[str]] = (),
                    fixed: Iterable[str] = (), source: str = PYTHON_SOURCE) -> "Assembly":
        """A voxel puzzle: ``labels[x][y][z]`` (nested lists or a numpy int
        array of shape (X, Y, Z)) is 0 for an empty cell, else the label
        (an int > 0) of the part owning the unit cube [x, x+1] x [y, y+1] x
        [z, z+1]. Parts are named ``str(label)`` unless ``names`` maps the
        label to a name, and ordered by label: the same puzzle as the .puz
        file "X Y Z" with these labels. Errors are placed as
        ``/voxels/X/Y/Z``, ``/names/LABEL``, ``/groups/...``, ``/fixed/K``."""
        shape, cells = _voxel_cells(labels)
        chosen = _voxel_names(sorted(set(cells) - {0}), names)
        if not chosen:
            raise InputError.at(PYTHON_SOURCE, "/voxels", "no part: every cell is 0")
        return _voxel_assembly(shape, chosen, cells, groups, fixed, source)

    kind = forward("kind", doc='"meshes", "polygons" or "voxels"')
    ambient = forward("ambient", doc="2 or 3")
    parts = forward("parts", list)
    groups = forward("groups", lambda groups: [list(group) for group in groups])
    fixed = forward("fixed", list)
    notes = forward("notes", list)
    source = forward("source")
    tolerance = forward("tolerance", list, "What snapping to read_assembly's tolerance did (a summary line first).")

    @property
    def meshes(self) -> list:
        """Mesh parts, exact (empty unless kind is "meshes")."""
        return [Mesh(name, vertices, faces) for name, vertices, faces in self._native.meshes()]

    @property
    def polygons(self) -> dict:
        """name -> points (empty unless kind is "polygons")."""
        return {name: points for name, points in self._native.polygons()}

    @property
    def voxels(self) -> Optional[Voxels]:
        """The voxel puzzle (None unless kind is "voxels"): labels 1, 2, ...
        are the parts in order."""
        grid = self._native.voxels()
        if grid is None:
            return None
        (nx, ny, nz, ids, cells) = grid
        labels = [[[cells[x + nx * (y + ny * z)] for z in range(nz)] for y in range(ny)] for x in range(nx)]
        return Voxels(labels, {k + 1: name for k, name in enumerate(ids)})

    def __reduce__(self):
        if self.kind == "meshes":
            return (_assembly_from_meshes, (self.meshes, self.groups, self.fixed, self.source))
        if self.kind == "polygons":
            return (_assembly_from_polygons, (self.polygons, self.groups, self.fixed, self.source))
        return (_assembly_from_voxels, (self.voxels, self.groups, self.fixed, self.source))

    def __repr__(self) -> str:
        return f"Assembly({self.kind}, {len(self.parts)} parts, source {self.source!r})"


def _voxel_assembly(shape: tuple, names: dict, cells: list, groups, fixed, source: str) -> Assembly:
    groups, fixed = _check_names(list(names.values()), groups, fixed)
    number = {label: k + 1 for k, label in enumerate(names)}
    return Assembly._wrap(_native.voxel_assembly(*shape, list(names.values()), [number.get(c, 0) for c in cells],
                                                 groups, fixed, source))


def _assembly_from_meshes(meshes, groups, fixed, source):
    return Assembly.from_meshes(meshes, groups, fixed, source)


def _assembly_from_polygons(polygons, groups, fixed, source):
    return Assembly.from_polygons(polygons, groups, fixed, source)


def _assembly_from_voxels(voxels, groups, fixed, source):
    return Assembly.from_voxels(voxels.labels, voxels.names, groups, fixed, source)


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
    require(assembly, Assembly, "assembly")
    return ContactSet._wrap(_native.find_contacts(assembly._native, choice(bound, ("outer", "inner"), "bound")))
