"""Maximally covered cells: the covering sets of convex polytopes in a
bounded domain of R^d that are maximal under inclusion (``interlock cells``)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

from ._numbers import PYTHON_SOURCE, Wrapper, fields, forward, require, sequence, text, texts
from . import _interlock as _native


@dataclass(frozen=True)
class Halfspace:
    """The closed set { x : a . x <= b } (``a`` a tuple of d Fractions)."""
    a: tuple
    b: Any


@dataclass(frozen=True)
class Cell:
    """A maximal covering set: the names of the polytopes that contain
    ``point`` (exact, in the domain), and no other polytope does."""
    cover: list
    point: tuple


@dataclass(frozen=True)
class Cells:
    cells: list
    stats: dict


def _halfspace_json(halfspace: Any, place: str) -> dict:
    given = fields(halfspace, ("a", "b"))
    if "a" in given:
        given["a"] = texts(given["a"], place + "/a")
    if "b" in given:
        given["b"] = text(given["b"], place + "/b")
    return given


def _halfspaces_json(halfspaces: Any, place: str) -> list:
    return [_halfspace_json(h, f"{place}/{k}") for k, h in enumerate(sequence(halfspaces, place))]


def _halfspaces(rows: list) -> list:
    return [Halfspace(a, b) for a, b in rows]


class Polytopes(Wrapper):
    """Convex polytopes (each a list of halfspaces) and a bounded convex
    domain in R^d: what ``covered_cells`` searches. Made by
    ``read_polytopes`` (an interlock-polytopes/1 file) or from Python::

        Polytopes(domain=[((1, 0), 1), ((-1, 0), 1), ((0, 1), 1), ((0, -1), 1)],
                  polytopes={"corner": [((1, 1), "1/2")]})

    A halfspace is a Halfspace, an (a, b) pair or a dict {"a", "b"}: the set
    a . x <= b, exact numbers. ``polytopes`` maps names to halfspace lists,
    or is a list of them (named P0, P1, ...). d is the length of the
    domain's first ``a``. Checked as the file is, errors placed as JSON
    pointers into the equivalent document (file ``<python>``)."""

    def __init__(self, domain: Iterable[Any], polytopes: Union[Mapping[str, Any], Sequence[Any]],
                 dimension: Optional[int] = None, source: str = PYTHON_SOURCE):
        rows = _halfspaces_json(domain, "/domain")
        named = polytopes.items() if isinstance(polytopes, Mapping) else [(None, p) for p in polytopes]
        entries = []
        for i, (name, halfspaces) in enumerate(named):
            entry = {"halfspaces": _halfspaces_json(halfspaces, f"/polytopes/{i}/halfspaces")}
            if name is not None:
                entry["name"] = name
            entries.append(entry)
        if dimension is None:
            dimension = len(rows[0].get("a", [])) if rows else 0
        document = {"format": "interlock-polytopes/1", "dimension": dimension, "domain": rows, "polytopes": entries}
        self._native = _native.parse_polytopes(json.dumps(document), source)
        self._source = source

    dimension = forward("dimension")
    names = forward("names", list)

    @property
    def domain(self) -> list:
        return _halfspaces(self._native.domain())

    @property
    def polytopes(self) -> dict:
        """name -> halfspaces."""
        return {name: _halfspaces(rows) for name, rows in zip(self._native.names, self._native.polytopes())}

    def __reduce__(self):
        return (Polytopes, (self.domain, self.polytopes, self.dimension, "<pickle>"))

    def __repr__(self) -> str:
        return f"Polytopes({len(self.names)} polytopes, dimension {self.dimension})"


def read_polytopes(path: Any) -> Polytopes:
    """An interlock-polytopes/1 file."""
    out = Polytopes._wrap(_native.read_polytopes(str(path)))
    out._source = str(path)
    return out


def covered_cells(polytopes: Polytopes, check_certificates: bool = False) -> Cells:
    """Every maximal covering set (sorted by cover indices), each with a
    point of the domain in exactly those polytopes, as ``interlock cells``;
    none iff the domain is empty. ``check_certificates`` re-verifies every
    LP answer. Exact; releases the GIL."""
    require(polytopes, Polytopes, "polytopes")
    raw = _native.covered_cells(polytopes._native, check_certificates, polytopes._source)
    names = polytopes.names
    return Cells([Cell([names[r] for r in cover], point) for cover, point in raw["cells"]], raw["stats"])
