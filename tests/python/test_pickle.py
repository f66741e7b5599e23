"""Results, contacts and assemblies pickle (for multiprocessing and Dask)."""

import pickle

import interlock


def round_trip(value):
    return pickle.loads(pickle.dumps(value))


def test_results_pickle(root):
    assembly = interlock.read_assembly(root / "examples/six_tetrahedra/assembly.json")
    answer = interlock.solve(assembly, motion="rigid")
    again = round_trip(answer)
    assert again == answer and again.contacts == answer.contacts and again.contacts is not answer.contacts
    check = interlock.verify(answer.contacts, "rigid", answer.subset, answer.twist)
    assert round_trip(check) == check


def test_contact_sets_and_assemblies_pickle(root):
    contacts = interlock.read_contacts(root / "examples/contacts/corner_touch_2d.json")
    again = round_trip(contacts)
    assert again.parts == contacts.parts and again.union_contacts == contacts.union_contacts
    for path in ("examples/dovetail/assembly.json", "examples/polygons/pinwheel.json", "examples/voxels/burr3.puz"):
        assembly = interlock.read_assembly(root / path)
        copy = round_trip(assembly)
        assert (copy.kind, copy.parts, copy.fixed, copy.groups) == (assembly.kind, assembly.parts, assembly.fixed,
                                                                   assembly.groups)
        a, b = interlock.solve(assembly), interlock.solve(copy)
        assert (a.result, a.subset, a.twist) == (b.result, b.subset, b.twist)


def test_new_results_pickle(root):
    contacts = interlock.read_contacts(root / "examples/contacts/square_in_frame_2d.json")
    certified = interlock.partition(contacts, certificate=True)
    assert round_trip(certified) == certified and round_trip(certified).certificate == certified.certificate
    mobile = interlock.partition(contacts, motion="rigid", hands="any")
    again = round_trip(mobile)
    assert (again.result, again.motion_field, again.contacts, again.certificate) == (
        mobile.result, mobile.motion_field, mobile.contacts, mobile.certificate)
    check = interlock.check_certificate(certified)
    assert round_trip(check) == check
    polytopes = interlock.read_polytopes(root / "examples/polytopes/three_squares.json")
    copy = round_trip(polytopes)
    assert (copy.names, copy.domain, copy.polytopes) == (polytopes.names, polytopes.domain, polytopes.polytopes)
    cells = interlock.covered_cells(polytopes)
    assert round_trip(cells) == cells == interlock.covered_cells(copy)


def test_voxel_puzzles_built_in_python_pickle():
    puzzle = interlock.Assembly.from_voxels([[[1, 0]], [[1, 2]]], names={1: "floor", 2: "cube"}, fixed=["floor"])
    copy = round_trip(puzzle)
    assert (copy.parts, copy.fixed, copy.voxels) == (puzzle.parts, puzzle.fixed, puzzle.voxels)
    assert interlock.solve(copy).subset == ["cube"]
