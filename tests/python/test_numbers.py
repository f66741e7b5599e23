"""Exact numbers across the boundary: Fractions out, Fraction/int/str/float in."""

from fractions import Fraction

import pytest

import interlock


@pytest.mark.parametrize("given,value", [
    (Fraction(1, 3), Fraction(1, 3)),
    (7, Fraction(7)),
    ("-10/4", Fraction(-5, 2)),
    ("0.1", Fraction(1, 10)),
    ("1.25e-3", Fraction(1, 800)),
    (0.1, Fraction(3602879701896397, 36028797018963968)),  # the binary double, exactly
    (0.5, Fraction(1, 2)),
    (2**200 + 1, Fraction(2**200 + 1)),
])
def test_fraction_is_exact(given, value):
    assert interlock.fraction(given) == value


@pytest.mark.parametrize("bad", ["abc", "1/0", "0x10", "nan", float("nan"), float("inf"), True, None, [1]])
def test_fraction_refuses_non_numbers(bad):
    with pytest.raises(interlock.InputError):
        interlock.fraction(bad)


def test_numpy_scalars_are_ints_and_floats():
    import numpy
    assert interlock.fraction(numpy.int64(-3)) == -3
    assert interlock.fraction(numpy.float64(0.25)) == Fraction(1, 4)


HUGE = [Fraction(3, 10**40 + 7), Fraction(-(2**64) - 1), Fraction(10**5000 + 1, 3**4000), Fraction(-1, 2**63),
        Fraction(2**63 - 1), Fraction(-(2**63)), Fraction(0)]


@pytest.mark.parametrize("value", HUGE, ids=range(len(HUGE)))
def test_round_trip_through_the_library(value):
    # Through C++ both ways: a contact point coordinate comes back as it went in.
    spelled = [] if abs(value.numerator) > 10**4000 else [f"{value.numerator}/{value.denominator}"]
    for given in [value, *spelled]:
        contacts = interlock.ContactSet(["a", "b"], [interlock.Contact("a", "b", (given, 0, 0), (0, 0, 1))])
        (contact,) = contacts.contacts
        assert contact.point == (value, 0, 0)
        assert all(type(x) is Fraction for x in contact.point + contact.normal)


def test_twist_in_further_exact_computation(root):
    contacts = interlock.read_contacts(root / "examples/contacts/square_in_frame_2d.json")
    answer = interlock.partition(contacts, motion="rigid", fixed=["B1", "B2"])
    vx, vy, w = answer.twist
    # The fixed point of the planar motion v + w (-y, x): exactly (vy/w, -vx/w).
    centre = (vy / w, -vx / w)
    assert all(type(c) is Fraction for c in centre)
    scaled = [Fraction(1, 3) * x for x in answer.twist]
    assert interlock.verify(contacts, "rigid", answer.subset, scaled).valid
    assert interlock.verify(contacts, "rigid", answer.subset, [float(x) / 3 for x in answer.twist]).valid


def test_screw_axis_of_the_six_tetrahedra_as_the_cli_describes_it(root):
    from conftest import cli_json
    path = root / "examples/six_tetrahedra/assembly.json"
    answer = interlock.solve(interlock.read_assembly(path), motion="rigid")
    v, w = answer.twist[:3], answer.twist[3:]
    dot = sum(a * b for a, b in zip(w, w))
    through = ((w[1] * v[2] - w[2] * v[1]) / dot, (w[2] * v[0] - w[0] * v[2]) / dot, (w[0] * v[1] - w[1] * v[0]) / dot)
    pitch = sum(a * b for a, b in zip(w, v)) / dot
    axis = ", ".join(str(x) for x in w)
    point = ", ".join(str(x) for x in through)
    assert cli_json("solve", path, "--motion", "rigid")["description"] == \
        f"screw about axis ({axis}) through ({point}), pitch {pitch}"
