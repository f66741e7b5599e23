"""interlock for Python: exact infinitesimal assembly partitioning.

>>> import interlock
>>> c = interlock.read_contacts("examples/contacts/square_in_frame_2d.json")
>>> r = interlock.partition(c, motion="rigid")
>>> r.result, r.subset, r.twist
('separable', ['A'], (Fraction(0, 1), Fraction(0, 1), Fraction(1, 1)))

Exact numbers. Every number the library returns is a ``fractions.Fraction``.
Every number it takes may be a ``Fraction``, an ``int``, a string that
interlock's files accept ("1/3", "-2", "0.1" is exactly 1/10, "1.25e-3"), or
a ``float``, taken as the exact value of its binary double (0.1 becomes
3602879701896397/36028797018963968, not 1/10: write "0.1" or Fraction(1, 10)
to mean a tenth). numpy integer and float scalars count as int and float.

Errors. Bad input of any kind raises ``InputError`` (a ValueError) with
``file``, ``place`` and ``problem``. Long calls release the GIL. Results
are dataclasses and, like ContactSet, Assembly and Polytopes, can be
pickled.

The package's modules: _contacts (ContactSet), _assembly (Assembly),
_decide (partition, solve, verify), _certificates, _cells (covered cells),
_numbers (exact numbers in), batch (many inputs, Dask).
"""

from __future__ import annotations

from ._errors import InputError
from . import _interlock as _native
from ._numbers import Number, fraction
from ._contacts import Contact, ContactSet, PointPlane, UnionContact, read_contacts, write_contacts
from ._assembly import Assembly, Mesh, Voxels, find_contacts, read_assembly
from ._decide import (HANDS, METHODS, MOTIONS, MultiHand, Partition, Separation, Verification, partition, solve,
                      twist_components, verify)
from ._certificates import CertificateCheck, check_certificate, write_certificate
from ._cells import Cell, Cells, Halfspace, Polytopes, covered_cells, read_polytopes

__version__: str = _native.__version__

__all__ = [
    "Assembly", "Cell", "Cells", "CertificateCheck", "Contact", "ContactSet", "Halfspace", "InputError", "Mesh",
    "MultiHand", "Partition", "PointPlane", "Polytopes", "Separation", "UnionContact", "Verification", "Voxels",
    "HANDS", "MOTIONS", "METHODS", "check_certificate", "covered_cells", "find_contacts", "fraction", "partition",
    "read_assembly", "read_contacts", "read_polytopes", "solve", "twist_components", "verify", "write_certificate",
    "write_contacts", "__version__",
]
