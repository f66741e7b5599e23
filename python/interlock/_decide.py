"""Deciding: partition (on contacts), solve (from an assembly), both
two-handed or multi-handed, and verify."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Iterable, Optional, Union

from ._assembly import Assembly
from ._contacts import ContactSet
from ._errors import InputError
from ._numbers import Number, choice, fractions, require
from . import _interlock as _native

MOTIONS = ("translation", "rigid")
METHODS = ("auto", "mcc", "sides", "subsets")
HANDS = ("two", "any")


@dataclass(frozen=True)
class Separation:
    subset: list
    twist: tuple


@dataclass
class Partition:
    """The two-handed answer. ``result`` is "separable", "interlocked" or
    "undecided" (solve, rigid motion only); when separable, ``subset`` (part
    names) moves with the exact ``twist`` (a primitive integer vector of
    Fractions, D components named by ``twist_components``) while the rest
    stays. ``certificate`` (with certificate=True; not when undecided): the
    answer's proof, an interlock-certificate/1 document as a dict."""
    result: str
    subset: list
    twist: tuple
    motion: str
    method: str
    bound: str
    separations: list
    stats: dict
    contacts: Optional[ContactSet] = None
    tried_subset: list = field(default_factory=list)
    tried_twist: tuple = ()
    inner: Optional[ContactSet] = None
    violated_contacts: list = field(default_factory=list)
    violated_unions: list = field(default_factory=list)
    segment_contacts: list = field(default_factory=list)
    contact_seconds: float = 0.0
    partition_seconds: float = 0.0
    certificate: Optional[dict] = field(default=None, repr=False)

    @property
    def separable(self) -> bool:
        return self.result == "separable"


@dataclass
class MultiHand:
    """The multi-handed answer (hands="any": can parts move, each with its
    own twist, the ground staying?). ``result`` is "locked", "mobile" or
    "undecided" (solve, rigid motion: mobile with the outer bound of segment
    contacts, locked with the inner). Mobile: ``motion_field`` maps each
    part that moves to its exact twist relative to the ground (a tuple of
    Fractions; together a primitive integer vector). ``contacts``: those
    that decided; ``certificate``: the proof (locked) or the checked motion
    field (mobile) as an interlock-certificate/1 dict (None when
    undecided)."""
    result: str
    motion: str
    bound: str
    motion_field: dict
    bodies: int
    lps: int
    contacts: ContactSet
    certificate: Optional[dict] = field(repr=False)
    seconds: float = 0.0

    @property
    def moving(self) -> list:
        return list(self.motion_field)


@dataclass(frozen=True)
class Verification:
    """``valid``: no contact violated and a nonzero twist; ``violated`` and
    ``violated_unions`` index ``contacts.contacts`` and ``.union_contacts``."""
    valid: bool
    violated: list
    violated_unions: list = field(default_factory=list)
    zero_twist: bool = False
    contacts_checked: int = 0


def _indices(names: Iterable[str], parts: list, option: str) -> list:
    if isinstance(names, str):
        names = [names]
    out = []
    for k, name in enumerate(names):
        if name not in parts:
            raise InputError.at("", f"{option}/{k}", f"unknown part {name!r}")
        out.append(parts.index(name))
    return out


def _settings(parts: list, motion: str, method: str, hands: str, fixed: Iterable[str],
              groups: Iterable[Iterable[str]], **flags: Any) -> dict:
    """The extension's settings (module.cpp: request_from); the ground is glued like a group."""
    choice(motion, MOTIONS, "motion")
    choice(method, METHODS, "method")
    choice(hands, HANDS, "hands")
    glued = [_indices(group, parts, f"groups/{g}") for g, group in enumerate(groups)]
    stationary = _indices(fixed, parts, "fixed")
    if stationary:
        glued.append(stationary)
    return dict(motion=motion, method=method, groups=glued, stationary=stationary, **flags)


def _certificate(text: Optional[str]) -> Optional[dict]:
    return None if text is None else json.loads(text)


def _two_handed(raw: dict, motion: str) -> Partition:
    raw["separations"] = [Separation(list(s), t) for s, t in raw["separations"]]
    for key in ("contacts", "inner"):
        if raw.get(key) is not None:
            raw[key] = ContactSet._wrap(raw[key])
    raw["certificate"] = _certificate(raw["certificate"])
    return Partition(motion=motion, **raw)


def _multi_handed(raw: dict, motion: str) -> MultiHand:
    raw["contacts"] = ContactSet._wrap(raw["contacts"])
    raw["certificate"] = _certificate(raw["certificate"])
    return MultiHand(motion=motion, **raw)


def _decide(native: Any, parts: list, two_hands: Any, any_hands: Any, motion: str, method: str, hands: str,
            fixed: Iterable[str], groups: Iterable[Iterable[str]], **flags: Any) -> Union[Partition, MultiHand]:
    """partition's and solve's common part: ``two_hands`` and ``any_hands``
    are the extension's calls for ``native`` (contacts or assembly)."""
    settings = _settings(parts, motion, method, hands, fixed, groups, **flags)
    if hands == "any":
        return _multi_handed(any_hands(native, settings), motion)
    return _two_handed(two_hands(native, settings), motion)


def partition(contacts: ContactSet, motion: str = "translation", method: str = "auto", fixed: Iterable[str] = (),
              groups: Iterable[Iterable[str]] = (), all: bool = False, check_certificates: bool = False,
              threads: int = 0, certificate: bool = False, hands: str = "two") -> Union[Partition, MultiHand]:
    """Is there a nonempty proper subset that can move by an infinitesimal
    ``motion`` ("translation" or "rigid") without colliding with the rest?
    ``fixed`` parts are glued into the ground (the reported subset is the
    side without them); each of ``groups`` moves as one body; ``method`` as
    the CLI's --method; ``all`` reports every movable subset found
    (``separations``); ``certificate`` adds the answer's proof.
    ``hands="any"``: the multi-handed test instead (a MultiHand). Exact;
    releases the GIL."""
    require(contacts, ContactSet, "contacts")
    return _decide(contacts._native, contacts.parts, _native.partition, _native.partition_any_hands, motion, method,
                   hands, fixed, groups, all=all, check_certificates=check_certificates, threads=threads,
                   certificate=certificate)


def solve(assembly: Assembly, motion: str = "translation", method: str = "auto", fixed: Iterable[str] = (),
          groups: Iterable[Iterable[str]] = (), all: bool = False, check_certificates: bool = False,
          threads: int = 0, certificate: bool = False, hands: str = "two") -> Union[Partition, MultiHand]:
    """find_contacts, then partition, as ``interlock solve``: the assembly's
    own groups and ground are used (``fixed`` replaces the ground); under
    rigid motion both bounds of segment contacts are tried, and the result
    may be "undecided" (then ``tried_subset``, ``tried_twist``, ``inner``,
    ``violated_contacts``, ``violated_unions`` and ``segment_contacts`` say
    why). ``contacts`` holds the contacts that decided (and the
    certificate is about them). ``certificate`` and ``hands`` as in
    partition; with hands="any" under rigid motion both bounds are tried
    too (the MultiHand may be "undecided")."""
    require(assembly, Assembly, "assembly")
    return _decide(assembly._native, assembly.parts, _native.solve, _native.solve_any_hands, motion, method, hands,
                   fixed, groups, all=all, check_certificates=check_certificates, threads=threads,
                   certificate=certificate)


def verify(contacts: ContactSet, motion: str, subset: Iterable[str], twist: Iterable[Number]) -> Verification:
    """Does ``subset`` (part names), moved with ``twist`` while the rest
    stays, violate no contact to first order? Exact."""
    require(contacts, ContactSet, "contacts")
    choice(motion, MOTIONS, "motion")
    subset = [subset] if isinstance(subset, str) else list(subset)
    _indices(subset, contacts.parts, "subset")
    values = fractions(twist, "twist")
    expected = len(twist_components(contacts.ambient, motion))
    if len(values) != expected:
        raise InputError.at("", "twist", f"{len(values)} components given, {expected} expected")
    return Verification(**_native.verify(contacts._native, motion, subset, list(values)))


def twist_components(ambient: int, motion: str) -> list:
    """Names of the twist's components: ["vx", "vy", "vz", "wx", "wy", "wz"] for spatial rigid motion, ..."""
    return list(_native.twist_components(ambient, choice(motion, MOTIONS, "motion")))
