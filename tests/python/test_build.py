"""Contacts and assemblies built in Python, without files."""

from fractions import Fraction

import pytest

import interlock
from interlock import Contact, ContactSet, PointPlane, UnionContact


def unit_cube(z0):
    vertices = [(x, y, z0 + z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    return vertices, faces


def test_contacts_built_in_python_equal_the_file(root):
    from_file = interlock.read_contacts(root / "examples/contacts/peg_in_hole.json")
    built = ContactSet(from_file.parts, [Contact(c.moving, c.fixed, [str(x) for x in c.point], list(c.normal))
                                         for c in from_file.contacts])
    assert built.contacts == from_file.contacts
    for motion in ("translation", "rigid"):
        a, b = interlock.partition(built, motion=motion), interlock.partition(from_file, motion=motion)
        assert (a.result, a.subset, a.twist) == (b.result, b.subset, b.twist)


def test_union_contacts_dicts_and_indices():
    corner = ContactSet(["A", "B"], union_contacts=[UnionContact("B", "A", [[PointPlane((1, 1), (1, 0))],
                                                                            [PointPlane((1, 1), (0, 1))]])])
    assert corner.ambient == 2
    answer = interlock.partition(corner, motion="translation", fixed=["A"])
    assert answer.result == "separable" and answer.subset == ["B"]
    vx, vy = answer.twist
    assert vx >= 0 or vy >= 0
    same = ContactSet(["A", "B"], union_contacts=[{"moving": 1, "fixed": 0, "any_of": [
        [{"point": ["1", "1"], "normal": [1, 0]}], [((1, 1), (0, 1))]]}])
    assert same.union_contacts == corner.union_contacts
    assert same.union_contacts[0].any_of[1][0] == PointPlane((Fraction(1), Fraction(1)), (Fraction(0), Fraction(1)))


def test_a_block_touched_once_per_side_is_interlocked_under_translation_only():
    # A planar unit block with one contact on each side: no translation, but the turn about (0, 0), where the
    # left and bottom contacts sit, moves the other two points along their walls.
    contacts = ContactSet(["block", "frame"], [
        Contact("block", "frame", (0, 0), (1, 0)), Contact("block", "frame", (1, 0), (-1, 0)),
        Contact("block", "frame", (0, 0), (0, 1)), Contact("block", "frame", (0, 1), (0, -1))])
    assert interlock.partition(contacts).result == "interlocked"
    rigid = interlock.partition(contacts, motion="rigid", fixed=["frame"])
    assert rigid.result == "separable" and rigid.twist[:2] == (0, 0) and rigid.twist[2] != 0


@pytest.mark.parametrize("arrays", ["lists", "numpy int", "numpy float", "fractions"])
def test_meshes_from_vertex_and_face_arrays(arrays):
    import numpy
    convert = {"lists": lambda v: v, "numpy int": numpy.array, "numpy float": lambda v: numpy.array(v, dtype=float),
               "fractions": lambda v: [[Fraction(x) for x in row] for row in v]}[arrays]
    meshes = {}
    for name, z0 in (("base", 0), ("middle", 1), ("top", 2)):
        vertices, faces = unit_cube(z0)
        meshes[name] = (convert(vertices), numpy.array(faces) if arrays != "lists" else faces)
    assembly = interlock.Assembly.from_meshes(meshes, fixed=["base"])
    assert assembly.kind == "meshes" and assembly.parts == ["base", "middle", "top"]
    contacts = interlock.find_contacts(assembly)
    assert len(contacts.parts) == 3 and contacts.counts
    answer = interlock.solve(assembly)
    # Resting on faces: what moves (without the base) slides or lifts, never sinks.
    assert answer.result == "separable" and answer.subset in (["top"], ["middle", "top"])
    assert answer.twist[2] >= 0 and interlock.verify(contacts, "translation", answer.subset, answer.twist).valid
    assert not interlock.verify(contacts, "translation", answer.subset, (0, 0, -1)).valid
    assert assembly.meshes[1].vertices[0] == (0, 0, 1)


def test_polygons_from_python_match_the_file(root):
    file = interlock.read_assembly(root / "examples/polygons/pinwheel.json")
    built = interlock.Assembly.from_polygons(file.polygons, fixed=file.fixed)
    for motion in ("translation", "rigid"):
        a, b = interlock.solve(built, motion=motion), interlock.solve(file, motion=motion)
        assert (a.result, a.subset, a.twist) == (b.result, b.subset, b.twist)
    assert interlock.solve(built, motion="rigid").subset == ["A"]


def test_broken_or_overlapping_meshes_are_input_errors():
    cube = unit_cube(0)
    triangle = ([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [[0, 1, 2]])
    for meshes, problem in [({"a": cube, "b": cube}, "overlap"), ({"a": triangle, "b": unit_cube(1)}, "not closed")]:
        with pytest.raises(interlock.InputError) as caught:
            interlock.solve(interlock.Assembly.from_meshes(meshes))
        assert caught.value.file == "<python>" and problem in caught.value.problem
        if problem == "overlap":  # the overlap's exact point, inside both cubes
            assert len(caught.value.point) == 3
            assert all(isinstance(x, Fraction) and 0 <= x <= 1 for x in caught.value.point)
        else:
            assert caught.value.point is None
