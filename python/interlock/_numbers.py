"""Exact numbers and argument checks shared by the package's modules."""

from __future__ import annotations

import numbers
import operator
from fractions import Fraction
from typing import Any, Iterable, Mapping, Sequence, Union

from ._errors import InputError
from . import _interlock as _native

Number = Union[Fraction, int, str, float]
PYTHON_SOURCE = "<python>"


def fraction(value: Number, place: str = "") -> Fraction:
    """The exact value of ``value`` (see the package's docstring) as a
    Fraction; InputError (with ``place``) for anything that is not a finite
    number."""
    if isinstance(value, bool):
        raise InputError.at("", place, f"a boolean is not a number: {value!r}")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, numbers.Integral):
        return Fraction(operator.index(value))
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, (float, numbers.Real)):
        number = float(value)
        if number != number or number in (float("inf"), float("-inf")):
            raise InputError.at("", place, f"not a finite number: {value!r}")
        return Fraction(number)
    if isinstance(value, str):
        try:
            return _native.parse_rational(value)
        except ValueError as error:
            raise InputError.at("", place, str(error)) from None
    raise InputError.at("", place, f"not a number: {value!r} ({type(value).__name__})")


def sequence(values: Any, place: str, file: str = "") -> list:
    """``values`` as a list; numpy arrays (and any other sequences) become
    lists of Python objects."""
    if hasattr(values, "tolist"):
        values = values.tolist()
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise InputError.at(file, place, f"expected a sequence, got {values!r}")
    return list(values)


def fractions(values: Any, place: str) -> tuple:
    return tuple(fraction(value, f"{place}/{index}") for index, value in enumerate(sequence(values, place)))


def _decimal(integer: int) -> str:
    # str() refuses more than sys.get_int_max_str_digits() digits; exact values may have more.
    if integer.bit_length() < 4096:
        return str(integer)
    digits, rest = [], abs(integer)
    while rest:
        rest, chunk = divmod(rest, 10**18)
        digits.append(str(chunk).zfill(18))
    return ("-" if integer < 0 else "") + "".join(reversed(digits)).lstrip("0")


def text(value: Number, place: str) -> str:
    """A number as interlock's files spell it. Strings go to the C++ reader
    as written, so that its messages name them."""
    if isinstance(value, str):
        return value
    number = fraction(value, place)
    if number.denominator == 1:
        return _decimal(number.numerator)
    return f"{_decimal(number.numerator)}/{_decimal(number.denominator)}"


def texts(values: Any, place: str) -> list:
    return [text(value, f"{place}/{index}") for index, value in enumerate(sequence(values, place))]


def index(value: Any, place: str, file: str = PYTHON_SOURCE) -> int:
    """An int (numpy integers too, booleans not)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError.at(file, place, f"expected an integer, not {value!r}")
    return operator.index(value)


def require(value: Any, kind: type, name: str) -> Any:
    if not isinstance(value, kind):
        raise TypeError(f"{name} must be an interlock.{kind.__name__}, not {type(value).__name__}")
    return value


def choice(value: str, allowed: Sequence[str], option: str) -> str:
    if value not in allowed:
        raise InputError.at("", option, f"unknown {option} {value!r} (one of {', '.join(allowed)})")
    return value


def fields(value: Any, names: tuple) -> dict:
    """A dataclass, tuple or dict as a dict; dicts keep their keys, so that
    the C++ reader names unknown or missing ones."""
    if isinstance(value, Mapping):
        return dict(value)
    if isinstance(value, tuple) and not hasattr(value, names[0]):
        return dict(zip(names, value))
    return {name: getattr(value, name) for name in names}


class Wrapper:
    """A Python class around an object of the extension (``self._native``)."""

    _native: Any

    @classmethod
    def _wrap(cls, native: Any):
        out = cls.__new__(cls)
        out._native = native
        return out


def forward(name: str, convert=lambda value: value, doc: str = "") -> property:
    """A read-only property giving ``convert(self._native.NAME)``."""
    return property(lambda self: convert(getattr(self._native, name)), doc=doc)
