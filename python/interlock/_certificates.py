"""Certificates (interlock-certificate/1, docs/formats.md): written for an
answer, checked by the C++ checker (check/) without any LP."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any, Mapping

from ._errors import InputError
from ._numbers import PYTHON_SOURCE
from . import _interlock as _native


@dataclass(frozen=True)
class CertificateCheck:
    """``valid``; ``claim`` as the certificate states it ("interlocked",
    "separable", "locked", "mobile"); when invalid, ``path`` (a JSON pointer
    into the certificate, e.g. /tree/moves/stays) and ``reason``; ``nodes``:
    tree nodes checked."""
    valid: bool
    claim: str
    path: str = ""
    reason: str = ""
    nodes: int = 0


def _document(certificate: Any) -> Mapping:
    """A certificate dict, or the one of an answer (Partition, MultiHand)."""
    if isinstance(certificate, Mapping):
        return certificate
    if hasattr(certificate, "certificate"):
        if certificate.certificate is None:
            raise InputError.at("", "certificate", "the answer has no certificate (decide with certificate=True; "
                                "undecided answers have none)")
        return certificate.certificate
    raise InputError.at("", "certificate", f"not a certificate: {type(certificate).__name__}")


def certificate_text(certificate: Any) -> str:
    """The certificate (a dict, or an answer's) as the CLI's --certificate writes it."""
    return json.dumps(_document(certificate), separators=(",", ":"), ensure_ascii=False) + "\n"


def write_certificate(certificate: Any, path: Any) -> None:
    """Writes the certificate (a dict, or an answer's) as an
    interlock-certificate/1 file, the bytes the CLI writes, for
    ``interlock check`` and python/check_certificate.py."""
    text = certificate_text(certificate)
    try:
        with open(path, "w", encoding="utf-8") as file:
            file.write(text)
    except OSError as error:
        raise InputError.at(str(path), "", f"cannot write file: {error.strerror}") from None


def check_certificate(certificate: Any) -> CertificateCheck:
    """Checks a certificate exactly (no LP): a path to an
    interlock-certificate/1 file, a certificate dict, or an answer with
    one. A malformed certificate raises InputError (file, JSON pointer,
    problem), as ``interlock check`` reports it."""
    if isinstance(certificate, (str, os.PathLike)):
        return CertificateCheck(**_native.check_certificate_file(os.fspath(certificate)))
    return CertificateCheck(**_native.check_certificate(certificate_text(certificate), PYTHON_SOURCE))
