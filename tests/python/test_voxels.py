"""Voxel puzzles built in Python (a 3-D array of part labels) are the
puzzles of .puz files."""

import pytest

import interlock
from interlock import Assembly
from conftest import ROOT
from test_errors import raises

BURR = ROOT / "examples/voxels/burr3.puz"


def answer(assembly, **options):
    r = interlock.solve(assembly, **options)
    return r.result, r.subset, r.twist


def test_a_puz_file_read_and_rebuilt_is_the_same_puzzle():
    read = interlock.read_assembly(BURR)
    voxels = read.voxels
    built = Assembly.from_voxels(voxels.labels, voxels.names)
    assert (built.kind, built.parts) == ("voxels", read.parts)
    assert interlock.find_contacts(built) == interlock.find_contacts(read)
    for motion in interlock.MOTIONS:
        assert answer(built, motion=motion) == answer(read, motion=motion)


def test_numpy_labels_name_parts_by_label():
    import numpy as np
    grid = np.zeros((3, 1, 2), dtype=np.int64)
    grid[:, 0, 0] = 5           # a floor of three cells
    grid[1, 0, 1] = 2           # a cube on it
    a = Assembly.from_voxels(grid, fixed=["5"])
    assert (a.parts, a.fixed, a.ambient) == (["2", "5"], ["5"], 3)
    assert answer(a) == ("separable", ["2"], (0, 0, 1))
    named = Assembly.from_voxels(grid.tolist(), names={2: "cube", 5: "floor"}, fixed=["floor"])
    assert named.parts == ["cube", "floor"] and answer(named)[1] == ["cube"]
    assert named.voxels.labels == [[[2, 0]], [[2, 1]], [[2, 0]]] and named.voxels.names == {1: "cube", 2: "floor"}


@pytest.mark.parametrize("labels,place", [
    ([[[1, 2]], [[1]]], "/voxels/1/0"),
    ([[[1, 2]], [[1, 2], [1, 2]]], "/voxels/1"),
    ([[[1, -2]]], "/voxels/0/0/1"),
    ([[[1, True]]], "/voxels/0/0/1"),
    ([[[1, 2.0]]], "/voxels/0/0/1"),
    ([[[0, 0]]], "/voxels"),
    ([], "/voxels"),
    ([[[]]], "/voxels"),
    (5, "/voxels"),
])
def test_bad_grids_raise_input_error(labels, place):
    raises(Assembly.from_voxels, labels, file="<python>", place=place)


def test_bad_names_and_bodies_raise_input_error():
    grid = [[[1, 2]]]
    raises(Assembly.from_voxels, grid, names={1: "a", 2: "a"}, place="/names")
    raises(Assembly.from_voxels, grid, names={1: ""}, place="/names/1")
    raises(Assembly.from_voxels, grid, fixed=["3"], place="/fixed/0")
    raises(Assembly.from_voxels, grid, groups=[["1", "x"]], place="/groups/0/1")
