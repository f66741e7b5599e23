"""Certificates of answers decided from Python: checked by the C++ checker
and by the standard-library checker python/check_certificate.py, the same
bytes as the CLI's --certificate; the multi-handed test (hands="any")."""

import copy
import subprocess
import sys
from fractions import Fraction

import pytest

import interlock
from conftest import ROOT, cli_json, cli_path
from test_errors import raises

SQUARE = ROOT / "examples/contacts/square_in_frame_2d.json"
SIX = ROOT / "examples/six_tetrahedra/assembly.json"
BURR = ROOT / "examples/voxels/burr3.puz"


def python_checker(path) -> str:
    done = subprocess.run([sys.executable, str(ROOT / "python/check_certificate.py"), str(path)], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def cli_certificate(tmp_path, command, path, *options) -> bytes:
    out = tmp_path / "cli.cert.json"
    subprocess.run([str(cli_path()), command, str(path), *options, "--certificate", str(out)], check=True,
                   capture_output=True, cwd=ROOT)
    return out.read_bytes()


@pytest.mark.parametrize("motion,claim", [("translation", "interlocked"), ("rigid", "separable")])
def test_partition_certificates_are_the_clis_and_check(tmp_path, motion, claim):
    answer = interlock.partition(interlock.read_contacts(SQUARE), motion=motion, certificate=True)
    assert answer.certificate["claim"] == claim
    check = interlock.check_certificate(answer)
    assert check.valid and check.claim == claim and check.reason == ""
    path = tmp_path / "python.cert.json"
    interlock.write_certificate(answer, path)
    assert path.read_bytes() == cli_certificate(tmp_path, "partition", SQUARE, "--motion", motion)
    assert interlock.check_certificate(path) == check
    assert f"valid certificate: {claim}" in python_checker(path)


@pytest.mark.parametrize("motion", ["translation", "rigid"])
def test_solve_certificates_are_about_the_deciding_contacts(tmp_path, motion):
    answer = interlock.solve(interlock.read_assembly(SIX), motion=motion, certificate=True)
    assert interlock.check_certificate(answer.certificate).valid
    assert answer.certificate["contacts"]["parts"] == answer.contacts.parts
    path = tmp_path / "six.cert.json"
    interlock.write_certificate(answer.certificate, path)
    assert path.read_bytes() == cli_certificate(tmp_path, "solve", SIX, "--motion", motion)
    python_checker(path)


def test_no_certificate_unless_asked():
    answer = interlock.partition(interlock.read_contacts(SQUARE))
    assert answer.certificate is None
    raises(interlock.check_certificate, answer, file="", place="certificate", problem="no certificate")
    raises(interlock.write_certificate, answer, "unused.json", place="certificate")
    raises(interlock.check_certificate, 42, place="certificate", problem="not a certificate")


def test_tampered_certificates_are_invalid_with_a_place():
    answer = interlock.partition(interlock.read_contacts(SQUARE), motion="rigid", certificate=True)
    wrong = copy.deepcopy(answer.certificate)
    wrong["separation"]["twist"] = ["1", "0", "0"]
    check = interlock.check_certificate(wrong)
    assert not check.valid and check.claim == "separable" and check.reason and check.path


def test_malformed_certificates_raise_input_error(tmp_path):
    answer = interlock.partition(interlock.read_contacts(SQUARE), certificate=True)
    broken = dict(answer.certificate, claim="proved")
    raises(interlock.check_certificate, broken, file="<python>", place="/claim")
    extra = dict(answer.certificate, extra=1)
    raises(interlock.check_certificate, extra, file="<python>", place="/extra")
    raises(interlock.check_certificate, tmp_path / "none.json", file=tmp_path / "none.json")
    text = tmp_path / "bad.json"
    text.write_text("{")
    raises(interlock.check_certificate, text, file=text)


def test_any_hands_on_contacts_gives_the_clis_motion_field():
    contacts = interlock.read_contacts(SQUARE)
    answer = interlock.partition(contacts, motion="rigid", hands="any")
    cli = cli_json("partition", SQUARE, "--motion", "rigid", "--hands", "any")
    assert (answer.result, answer.bound, answer.moving) == (cli["result"], cli["bound"], cli["moving"])
    assert answer.motion_field == {part: tuple(Fraction(x) for x in twist) for part, twist in cli["motion_field"].items()}
    assert all(isinstance(x, Fraction) for twist in answer.motion_field.values() for x in twist)
    assert answer.certificate["claim"] == "mobile" and interlock.check_certificate(answer).valid
    assert interlock.partition(contacts, hands="any").result == "locked"


def test_any_hands_solve_is_locked_with_a_proof(tmp_path):
    answer = interlock.solve(interlock.read_assembly(BURR), hands="any")
    assert (answer.result, answer.motion_field, answer.bodies) == ("locked", {}, 3)
    path = tmp_path / "burr3.cert.json"
    interlock.write_certificate(answer, path)
    assert path.read_bytes() == cli_certificate(tmp_path, "solve", BURR, "--hands", "any")
    assert "valid certificate: locked" in python_checker(path)


def test_any_hands_with_fixed_parts():
    # With B1 and B2 both in the ground only A moves: it turns in the frame.
    contacts = interlock.read_contacts(SQUARE)
    held = interlock.partition(contacts, motion="rigid", hands="any", fixed=["B1", "B2"])
    assert held.result == "mobile" and held.moving == ["A"]
    cli = cli_json("partition", SQUARE, "--motion", "rigid", "--hands", "any", "--fixed", "B1,B2")
    assert held.motion_field == {part: tuple(Fraction(x) for x in t) for part, t in cli["motion_field"].items()}
    assert held.certificate["fixed"] == ["B1", "B2"]


def test_bad_hands_and_parts_are_input_errors():
    contacts = interlock.read_contacts(SQUARE)
    raises(interlock.partition, contacts, hands="three", file="", place="hands")
    raises(interlock.partition, contacts, hands="any", fixed=["C"], place="fixed/0")
    raises(interlock.solve, interlock.read_assembly(BURR), hands="both", place="hands")


@pytest.mark.parametrize("path", ["examples/dovetail/assembly.json", "examples/voxels/burr3.puz",
                                  "examples/polygons/pinwheel.json"])
@pytest.mark.parametrize("motion", ["translation", "rigid"])
def test_any_hands_solve_gives_the_clis_answers(path, motion):
    # The dovetail under rigid motion is decided by the inner bound, burr3 by the outer one.
    answer = interlock.solve(interlock.read_assembly(ROOT / path), motion=motion, hands="any")
    cli = cli_json("solve", path, "--motion", motion, "--hands", "any")
    assert (answer.result, answer.bound, answer.bodies) == (cli["result"], cli["bound"], cli["stats"]["bodies"])
    assert answer.motion_field == {p: tuple(Fraction(x) for x in t) for p, t in cli.get("motion_field", {}).items()}
    assert interlock.check_certificate(answer).valid


def test_unwritable_certificate_files_raise_input_error(tmp_path):
    answer = interlock.partition(interlock.read_contacts(SQUARE), certificate=True)
    raises(interlock.write_certificate, answer, tmp_path, file=tmp_path, problem="cannot write")
