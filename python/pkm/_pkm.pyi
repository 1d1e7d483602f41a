"""Type stubs of pkm._pkm (the compiled part of pkm): units as the CLI's (docs/python.md)."""
from __future__ import annotations

import os
from typing import Any, Mapping, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Pose = Union[Mapping[str, float], Sequence[float]]
"""Task coordinates: name -> value (mm, deg), or the values in the order of Machine.task."""
Wrench = Sequence[float]
"""[Fx, Fy, Fz] N and [Mx, My, Mz] N*mm at the reference point o, base-frame axes."""

class Error(ValueError):
    """Any pkm error."""

class InvalidInput(Error):
    """Invalid input (the CLI's exit 2)."""

class Unreachable(Error):
    """A pose that cannot be evaluated (the CLI's exit 3); `status` says why."""

    status: str

class StiffnessResult:
    """The stiffness at one pose: the keys of `pkm stiffness --json` as attributes and items."""

    @property
    def machine(self) -> str: ...
    @property
    def pose(self) -> dict[str, float]:
        """x, y, z (mm), the three angles (deg) and the head joints (deg or mm)."""
    @property
    def actuators(self) -> dict[str, float]:
        """Actuator values by joint name: mm (P) or deg (R), offset applied."""
    @property
    def point_mm(self) -> npt.NDArray[np.float64]:
        """The reference point o in the base frame B, mm, (3,)."""
    @property
    def wrench_at_o(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def compliance(self) -> npt.NDArray[np.float64]:
        """(6, 6) at o, rows/cols x y z rx ry rz: mm/N, 1/N, rad/(N*mm)."""
    @property
    def stiffness(self) -> npt.NDArray[np.float64]:
        """(6, 6) at o: N/mm, N, N*mm/rad."""
    @property
    def deformation(self) -> npt.NDArray[np.float64] | None:
        """(6,) [dx dy dz] mm, [rx ry rz] rad at o; None without a wrench."""
    @property
    def vsi(self) -> float | None:
        """1 / (W^T C W), 1/(N*mm); None without a wrench."""
    @property
    def limbs(self) -> list[dict[str, Any]]:
        """Per limb: name, wrenches, magnitudes (N or N*mm, actuation first)."""
    @property
    def stiffness_eigenvalues(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def status(self) -> str: ...
    @property
    def status_reason(self) -> str | None: ...
    @property
    def eigenvalue_span_decades(self) -> float: ...
    @property
    def soft_direction(self) -> str: ...
    def __getitem__(self, key: str) -> Any: ...
    def __contains__(self, key: str) -> bool: ...
    def keys(self) -> list[str]: ...
    def to_dict(self) -> dict[str, Any]: ...

class Machine:
    """A machine (built-in name, path or YAML text) and the analyses over it."""

    def __init__(self, source: Union[str, os.PathLike[str]], set: Mapping[str, float] | None = None) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def task(self) -> list[str]:
        """Task coordinate names in order."""
    @property
    def units(self) -> dict[str, str]:
        """'mm' or 'deg' per task coordinate."""
    @property
    def ranges(self) -> dict[str, Tuple[float, float]]:
        """(from, to) in mm or deg, where the file gives a range."""
    @property
    def home(self) -> dict[str, float]: ...
    @property
    def actuators(self) -> list[str]: ...
    @property
    def limbs(self) -> list[str]: ...
    @property
    def parameters(self) -> dict[str, float]: ...
    @property
    def size_mm(self) -> float: ...
    def mobility(self) -> dict[str, Any]:
        """constraint_rank, mobility, task, actuators, ok."""
    def solve(self, pose: Pose, strict_ranges: bool = False) -> dict[str, Any]:
        """pose, actuators, joints, point_mm, iterations."""
    def stiffness(self, pose: Pose, wrench: Wrench | None = None, strict_ranges: bool = False) -> StiffnessResult: ...
    def stiffness_batch(
        self,
        poses: Union[npt.ArrayLike, Mapping[str, npt.ArrayLike]],
        wrench: Wrench | None = None,
        warm_start: bool = False,
        strict_ranges: bool = False,
    ) -> dict[str, npt.NDArray[Any]]:
        """compliance, stiffness (N, 6, 6); deformation (N, 6); vsi (N,); actuators; status (N,) uint8."""
    def vsi_map(
        self,
        grid: Mapping[str, Union[Tuple[float, float, int], int, None]],
        pose: Mapping[str, float] | None = None,
        wrench: Wrench | None = None,
        strict_ranges: bool = False,
    ) -> dict[str, Any]:
        """axes, one 1-D array per axis name, vsi (rows, cols) or, with three grid names, (layers, rows, cols), status (uint8)."""
    def inverse_dynamics(self, states: Any) -> dict[str, npt.NDArray[np.float64]]:
        """The columns of `pkm inverse-dynamics`'s CSV."""
    def mass_matrix(self, pose: Pose, strict_ranges: bool = False) -> npt.NDArray[np.float64]:
        """(k, k): kg, kg*m, kg*m^2 (angles in rad)."""

def builtin_names() -> list[str]: ...
def builtin_text(name: str) -> str: ...
def fe_check(
    machine: Machine,
    pose: Pose,
    wrench: Wrench,
    model: str = "beam",
    mesh: str = "medium",
    coupling: str = "distributing",
    workdir: Union[str, os.PathLike[str], None] = None,
    tolerance: float | None = None,
    threads: int = 0,
) -> dict[str, Any]:
    """fe, analytic, relative_error, scaled_error, worst_entry, agrees, ... (`pkm fe-check --json`)."""
def machining_states(case: str = "nominal") -> dict[str, npt.NDArray[np.float64]]:
    """Seed 001's machining benchmark as task states of the 3PTT-2R (t; x y z mm, C A deg, _vel, _acc; Fx Fy Fz N)."""
