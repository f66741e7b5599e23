"""The paper's examples and the data sets give the CLI's answers, exactly."""

from fractions import Fraction

import pytest

import interlock
from conftest import ROOT, cli_json

CONTACT_FILES = sorted((ROOT / "examples" / "contacts").glob("*.json"))
ASSEMBLIES = [
    ("examples/six_tetrahedra/assembly.json", "translation"),
    ("examples/six_tetrahedra/assembly.json", "rigid"),
    ("examples/three_part_rotation/assembly.json", "translation"),
    ("examples/three_part_rotation/assembly.json", "rigid"),
    ("examples/dovetail/assembly.json", "rigid"),
    ("examples/burr6/assembly.json", "translation"),
    ("examples/engine/assembly.json", "translation"),
    ("examples/meshes/ridge/assembly.json", "rigid"),
    ("examples/meshes/peg_in_hole/peg_in_hole.obj", "translation"),
    ("examples/polygons/pinwheel.json", "translation"),
    ("examples/polygons/pinwheel.json", "rigid"),
    ("examples/voxels/burr3.puz", "translation"),
    ("tests/data/datasets/desia/Cube_4x4x4_K9.puz", "translation"),
    ("tests/data/datasets/compas_assembly/stack_assembly.json", "translation"),
    ("tests/data/datasets/compas_assembly/two-blocks_assembly.json", "rigid"),
]


def same_answer(answer: interlock.Partition, expected: dict) -> None:
    assert answer.result == expected["result"]
    assert answer.subset == expected.get("subset", [])
    assert answer.twist == tuple(Fraction(x) for x in expected.get("twist", []))
    assert all(isinstance(x, Fraction) for x in answer.twist)
    assert answer.method == expected["method"]


@pytest.mark.parametrize("motion", ["translation", "rigid"])
@pytest.mark.parametrize("path", CONTACT_FILES, ids=lambda p: p.name)
def test_contact_files_match_the_cli(path, motion):
    answer = interlock.partition(interlock.read_contacts(path), motion=motion)
    same_answer(answer, cli_json("partition", path, "--motion", motion))


@pytest.mark.parametrize("path,motion", ASSEMBLIES)
def test_assemblies_match_the_cli(path, motion):
    if not (ROOT / path).exists():
        pytest.fail(f"missing example {path}")
    answer = interlock.solve(interlock.read_assembly(ROOT / path), motion=motion)
    expected = cli_json("solve", path, "--motion", motion)
    same_answer(answer, expected)
    assert answer.bound == expected["bound"]
    if answer.result == "undecided":
        assert answer.tried_subset and answer.violated_contacts + answer.violated_unions


def test_known_answers():
    six = interlock.read_assembly(ROOT / "examples/six_tetrahedra/assembly.json")
    contacts = interlock.find_contacts(six)
    assert (len(contacts.parts), len(contacts.contacts), len(contacts.union_contacts)) == (6, 48, 0)
    assert interlock.partition(contacts, motion="translation").result == "interlocked"
    rigid = interlock.partition(contacts, motion="rigid")
    assert rigid.result == "separable"
    assert interlock.verify(contacts, "rigid", subset=rigid.subset, twist=rigid.twist).valid
    engine = interlock.solve(interlock.read_assembly(ROOT / "examples/engine/assembly.json"))
    assert (engine.result, engine.subset, engine.twist) == ("separable", ["spinner"], (0, 0, 1))
    ridge = interlock.solve(interlock.read_assembly(ROOT / "examples/meshes/ridge/assembly.json"), motion="rigid")
    assert ridge.result == "undecided" and ridge.subset == [] and ridge.twist == ()


def test_fixed_and_groups_as_the_cli(root):
    path = root / "examples/contacts/square_in_frame_2d.json"
    contacts = interlock.read_contacts(path)
    answer = interlock.partition(contacts, motion="rigid", fixed=["B1", "B2"])
    assert answer.subset == ["A"]
    grouped = interlock.partition(contacts, motion="rigid", groups=[["A", "B1"]])
    same_answer(grouped, cli_json("partition", path, "--motion", "rigid", "--group", "A,B1"))


def test_verify_reports_violations_as_the_cli(root):
    path = root / "examples/contacts/peg_in_hole.json"
    contacts = interlock.read_contacts(path)
    ok = interlock.verify(contacts, "translation", subset=["peg"], twist=[0, 0, 1])
    assert ok.valid and ok.violated == [] and ok.contacts_checked == len(contacts.contacts)
    bad = interlock.verify(contacts, "translation", subset=["peg"], twist=["1/2", 0, 1])
    assert not bad.valid and bad.violated
    assert all(contacts.contacts[i].normal[0] < 0 for i in bad.violated)
    zero = interlock.verify(contacts, "translation", subset="peg", twist=(0, 0, 0))
    assert zero.zero_twist and not zero.valid


def test_all_separations_and_stats(root):
    contacts = interlock.read_contacts(root / "examples/contacts/block_on_table.json")
    answer = interlock.partition(contacts, motion="translation", method="mcc", all=True)
    assert answer.separations and answer.separations[0].subset == answer.subset
    assert answer.stats["bodies"] == 2 and answer.stats["lps"] > 0


def test_write_contacts_reads_back_exactly(tmp_path, root):
    contacts = interlock.find_contacts(interlock.read_assembly(root / "examples/dovetail/assembly.json"))
    interlock.write_contacts(contacts, tmp_path / "c.json")
    again = interlock.read_contacts(tmp_path / "c.json")
    assert again.contacts == contacts.contacts and again.union_contacts == contacts.union_contacts
    assert contacts.counts and not again.counts
