"""Covered cells on polytopes (interlock cells), from files and built in Python."""

from fractions import Fraction

import pytest

import interlock
from interlock import Halfspace, Polytopes
from conftest import ROOT, cli_json
from test_errors import raises

SQUARES = ROOT / "examples/polytopes/three_squares.json"
BOX = [((1, 0), 4), ((-1, 0), 0), ((0, 1), 4), ((0, -1), 0)]


def square(low, high):
    return [((1, 0), high), ((-1, 0), -low if isinstance(low, int) else f"-{low}"), ((0, 1), high),
            ((0, -1), -low if isinstance(low, int) else f"-{low}")]


def test_cells_of_a_file_are_the_clis():
    polytopes = interlock.read_polytopes(SQUARES)
    assert (polytopes.dimension, polytopes.names) == (2, ["P1", "P2", "P3"])
    cells = interlock.covered_cells(polytopes)
    cli = cli_json("cells", SQUARES)
    assert [(c.cover, c.point) for c in cells.cells] == [
        (c["cover"], tuple(Fraction(x) for x in c["point"])) for c in cli["cells"]]
    assert cells.stats["lps"] == cli["stats"]["lps"]
    assert interlock.covered_cells(polytopes, check_certificates=True) == cells


def test_polytopes_built_in_python_are_the_files():
    built = Polytopes(BOX, {"P1": square(0, 2), "P2": square(1, 3), "P3": square("7/2", 4)})
    read = interlock.read_polytopes(SQUARES)
    assert built.domain == read.domain and built.polytopes == read.polytopes
    assert built.domain[0] == Halfspace((Fraction(1), Fraction(0)), Fraction(4))
    assert interlock.covered_cells(built) == interlock.covered_cells(read)
    unnamed = Polytopes(BOX, [square(0, 2), [{"a": ["1", "1"], "b": "1/2"}]])
    assert unnamed.names == ["P0", "P1"]
    assert [c.cover for c in interlock.covered_cells(unnamed).cells] == [["P0", "P1"]]


def test_empty_domains_have_no_cells():
    empty = Polytopes([((1,), 0), ((-1,), -1)], {"a": [((1,), 1)]})
    assert interlock.covered_cells(empty).cells == []


@pytest.mark.parametrize("domain,polytopes,place", [
    (BOX, {"P": [((1, 0, 0), 1)]}, "/polytopes/0/halfspaces/0/a"),
    (BOX, {"P": [((1, "x"), 1)]}, "/polytopes/0/halfspaces/0/a/1"),
    (BOX, {"P": [((1, 0), float("inf"))]}, "/polytopes/0/halfspaces/0/b"),
    (BOX, {"P": [{"a": (1, 0), "c": 1}]}, "/polytopes/0/halfspaces/0/c"),
    (BOX, {"": [((1, 0), 1)]}, "/polytopes/0/name"),
    ([], {}, "/dimension"),  # no halfspace to tell d
])
def test_bad_polytopes_raise_input_error(domain, polytopes, place):
    raises(Polytopes, domain, polytopes, place=place)


def test_unbounded_domains_and_bad_files_raise_input_error(tmp_path):
    unbounded = Polytopes([((1, 0), 1)], {})
    raises(interlock.covered_cells, unbounded, file="<python>", problem="bounded")
    raises(interlock.read_polytopes, tmp_path / "none.json", file=tmp_path / "none.json")
    with pytest.raises(TypeError):
        interlock.covered_cells(BOX)
