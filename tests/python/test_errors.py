"""Every class of bad input raises interlock.InputError naming file, place
and problem; nothing crashes the interpreter."""

from fractions import Fraction
import pickle

import pytest

import interlock
from interlock import Contact, ContactSet, InputError


def raises(function, *arguments, file=None, place=None, problem=None, **options):
    with pytest.raises(InputError) as caught:
        function(*arguments, **options)
    error = caught.value
    assert isinstance(error, ValueError)
    if file is not None:
        assert error.file == str(file)
    if place is not None:
        assert error.place == place or (place.startswith("/") and place.startswith(error.place + "/")), error.place
    if problem is not None:
        assert problem in error.problem
    assert error.problem and error.problem in str(error)
    return error


def test_missing_and_malformed_files(tmp_path):
    raises(interlock.read_contacts, tmp_path / "none.json", file=tmp_path / "none.json")
    raises(interlock.read_assembly, tmp_path / "none.off", file=tmp_path / "none.off")
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "interlock-contacts/1", "parts": ["a", "b"], "contacts": [{"moving": "a", '
                   '"fixed": "b", "point": [0, 0, 0], "normal": [0, 0]}]}')
    raises(interlock.read_contacts, bad, file=bad, place="/contacts/0/normal")
    bad.write_text("{")
    raises(interlock.read_contacts, bad, file=bad)


def test_mesh_files_name_the_line(tmp_path):
    mesh = tmp_path / "a.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    raises(interlock.read_assembly, mesh, file=mesh, place="line 6", problem="out of range")
    puzzle = tmp_path / "p.puz"
    puzzle.write_text("not a puzzle\n")
    raises(interlock.read_assembly, puzzle, file=puzzle)


@pytest.mark.parametrize("contact,place", [
    (Contact("a", "c", (0, 0, 0), (0, 0, 1)), "/contacts/0/fixed"),
    (Contact("a", "a", (0, 0, 0), (0, 0, 1)), "/contacts/0/fixed"),
    (Contact("a", "b", (0, "x", 0), (0, 0, 1)), "/contacts/0/point/1"),
    (Contact("a", "b", (0, 0, 0), (0, 0, "1/0")), "/contacts/0/normal/2"),
    (Contact("a", "b", (0, 0, 0), (0, 0, 0)), "/contacts/0/normal"),
    (Contact("a", "b", (0, 0, 0), (0, 0, float("nan"))), "/contacts/0/normal/2"),
    (Contact("a", 5, (0, 0, 0), (0, 0, 1)), "/contacts/0/fixed"),
])
def test_contacts_built_in_python_are_checked_like_files(contact, place):
    error = raises(ContactSet, ["a", "b"], [contact], place=place)
    assert error.file in ("<python>", "")


def test_options_and_arguments():
    contacts = ContactSet(["a", "b"], [Contact("a", "b", (0, 0, 0), (0, 0, 1))])
    raises(interlock.partition, contacts, motion="screw", place="motion")
    raises(interlock.partition, contacts, method="fast", place="method")
    raises(interlock.partition, contacts, fixed=["z"], place="fixed/0")
    raises(interlock.partition, contacts, groups=[["a", "q"]], place="groups/0/1")
    raises(interlock.verify, contacts, "translation", ["q"], (0, 0, 1), place="subset/0")
    raises(interlock.verify, contacts, "translation", ["a"], (0, 1), place="twist")
    raises(interlock.verify, contacts, "rigid", ["a"], (0, 0, 1, 0, 0, "one"), place="twist/5")
    raises(interlock.find_contacts, interlock.Assembly.from_polygons({"a": [(0, 0), (1, 0), (0, 1)],
                                                                      "b": [(1, 0), (1, 1), (0, 1)]}),
           bound="middle", place="bound")


def test_library_refusals_are_python_exceptions():
    lonely = ContactSet(["a"], [])
    with pytest.raises(ValueError):
        interlock.partition(lonely)
    with pytest.raises(TypeError):
        interlock.partition(None)


def test_meshes_and_polygons_built_in_python():
    square = [(0, 0, 0), (1, 0, 0), (1, 1, 0)]
    raises(interlock.Assembly.from_meshes, {"a": (square, [[0, 1, 5]]), "b": (square, [[0, 1, 2]])},
           place="/parts/0/faces/0/2", problem="out of range")
    raises(interlock.Assembly.from_meshes, {"a": (square, [[0, 1]]), "b": (square, [[0, 1, 2]])},
           place="/parts/0/faces/0")
    raises(interlock.Assembly.from_meshes, {"a": ([(0, 0)], [[0, 0, 0]]), "b": (square, [[0, 1, 2]])},
           place="/parts/0/vertices/0")
    raises(interlock.Assembly.from_meshes, {"a": (square, [[0, 1, 2]]), "b": (square, [[0, 1, 2]])},
           fixed=["c"], place="/fixed/0")
    bowtie = [(0, 0), (1, 1), (1, 0), (0, 1)]
    raises(interlock.Assembly.from_polygons, {"a": bowtie, "b": [(2, 0), (3, 0), (3, 1)]},
           place="/parts/0/polygon", problem="not simple")
    overlapping = {"a": [(0, 0), (2, 0), (2, 2), (0, 2)], "b": [(1, 1), (3, 1), (3, 3), (1, 3)]}
    with pytest.raises(InputError):
        interlock.solve(interlock.Assembly.from_polygons(overlapping))


def test_input_errors_pickle():
    error = InputError.at("f.json", "/a/0", "bad")
    again = pickle.loads(pickle.dumps(error))
    assert (str(again), again.file, again.place, again.problem) == ("f.json: /a/0: bad", "f.json", "/a/0", "bad")
    at_point = pickle.loads(pickle.dumps(InputError("m", "f", "", "overlap", (Fraction(1, 3), Fraction(0)))))
    assert at_point.point == (Fraction(1, 3), Fraction(0))


def test_tolerance_is_refused_where_it_cannot_apply(root):
    polygons = root / "examples/polygons/pinwheel.json"
    raises(interlock.read_assembly, polygons, tolerance="1/1000")
    raises(interlock.read_assembly, root / "examples/dovetail/assembly.json", tolerance="-1")
    raises(interlock.read_assembly, root / "examples/dovetail/assembly.json", tolerance="tiny", place="tolerance")


def settings(**changed):
    out = dict(motion="translation", method="auto", all=False, groups=[], stationary=[], check_certificates=False,
               threads=0, certificate=False)
    out.update(changed)
    return out


def test_the_extension_guards_itself_without_the_package():
    from interlock import _interlock
    contacts = ContactSet(["a", "b"], [Contact("a", "b", (0, 0, 0), (0, 0, 1))])
    with pytest.raises(IndexError):
        _interlock.partition(contacts._native, settings(groups=[[0, 7]]))
    with pytest.raises(IndexError):
        _interlock.partition_any_hands(contacts._native, settings(stationary=[2]))
    with pytest.raises(IndexError):
        _interlock.voxel_assembly(1, 1, 2, ["1"], [1, 2], [], [], "<test>")
    with pytest.raises(ValueError):
        _interlock.voxel_assembly(1, 1, 2, ["1"], [1], [], [], "<test>")
    with pytest.raises(IndexError):
        _interlock.mesh_assembly([("a", [[0, 0, 0]], [[0, 0, 3]])], [], [], "<test>")
    with pytest.raises(ValueError):
        _interlock.mesh_assembly([("a", [[0, 0]], [[0, 0, 0]])], [], [], "<test>")
    with pytest.raises(TypeError):
        _interlock.verify(contacts._native, "translation", ["a"], [0, 0, 0.5])  # floats only via the package
    with pytest.raises(ValueError):
        _interlock.partition(contacts._native, settings(motion="screw"))


@pytest.mark.parametrize("contact,place", [
    ({"moving": "a", "fixed": "b", "point": [0, 0, 0], "normals": [0, 0, 1]}, "/contacts/0/normals"),
    ({"moving": "a", "fixed": "b", "point": [0, 0, 0]}, "/contacts/0"),
    ({"moving": "a", "fixed": "b", "point": 5, "normal": [0, 0, 1]}, "/contacts/0/point"),
    (("a", "b", (0, 0, 0), (0, 0, 1.5, 2)), "/contacts/0/normal"),
    ({"moving": True, "fixed": "b", "point": [0, 0, 0], "normal": [0, 0, 1]}, "/contacts/0/moving"),
])
def test_contacts_as_dicts_and_tuples_are_checked_like_files(contact, place):
    raises(ContactSet, ["a", "b"], [contact], place=place)
