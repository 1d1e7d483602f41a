"""pkm from Python: the design analysis of parallel kinematic machine tools, NumPy in and out.

The compiled module ``pkm._pkm`` binds the same library as the command line ``pkm``: the same
numbers, in the CLI's units (task coordinates in mm and deg; wrenches [Fx Fy Fz] N and
[Mx My Mz] N*mm at the reference point o, base-frame axes; compliance mm/N, 1/N, rad/(N*mm)).

    >>> import pkm
    >>> m = pkm.Machine("3-prs")
    >>> r = m.stiffness({"z": 790, "a": 5, "b": -4}, wrench=[1, 1, 1, 1000, 1000, 1000])
    >>> r.vsi, r.compliance.shape

Reference: docs/python.md.
"""
from ._pkm import (  # noqa: F401
    Error,
    InvalidInput,
    Machine,
    StiffnessResult,
    Unreachable,
    __version__,
    builtin_names,
    builtin_text,
    fe_check,
    machining_states,
)

#: the status codes of stiffness_batch and vsi_map (as status.npy of ``pkm vsi-map``)
STATUS = {0: "ok", 1: "unreachable", 2: "singular", 3: "ill-conditioned", 4: "limit"}

__all__ = [
    "Error",
    "InvalidInput",
    "Machine",
    "STATUS",
    "StiffnessResult",
    "Unreachable",
    "builtin_names",
    "builtin_text",
    "fe_check",
    "machining_states",
]
