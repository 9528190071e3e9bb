"""The equations AUTO-07p continues: generated Fortran of system (model), scaled about the operating equilibrium.

The right-hand side is *generated* from :func:`hpu.model.equations.rhs` (:mod:`hpu.crosscheck.codegen`)
and compiled with gfortran against AUTO's library objects (what AUTO's ``@r`` command does,
:func:`build`). Continuation parameter is gamma = U / U_nom (AUTO's PAR(1)); mu_0 follows
gamma through the balance equation, mu_0(gamma) = M_G(gamma U_nom, theta_0) / M_T(1)
(eq. balance), evaluated inside the equations file. The period is PAR(11).

AUTO's Newton and step-size tests use max-norms relative to the solution, while the
states span 1e-3..1e4 (the oscillation of s is tiny beside the flux linkages, ~1e4).
The equations file therefore works in scaled, shifted variables
y = (x - x_eq(gamma)) / c, with x_eq(gamma) the operating equilibrium
(:func:`hpu.analysis.operating.operating_point`, traced into Fortran as well) and c the moduli of
the critical eigenvector, so that the equilibrium branch is y = 0 and every
component of the oscillation is O(1) in y. The Jacobian is transformed exactly,
and all results are mapped back to x.
Eigenvalues and Floquet multipliers are invariant under this change of variables.

The same generated model compiled into a shared library (:func:`compile_model_library`) is
compared with the Python model by the tests.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hpu.analysis.operating import critical_mode, operating_point
from hpu.crosscheck import codegen
from hpu.crosscheck.auto07p.tool import AutoError, AutoModel, auto_dir, gfortran, require_auto
from hpu.model import equations as model
from hpu.model.params import Parameters


class ModelLibrary:
    """The generated Fortran model compiled into a shared library, called through ctypes."""

    def __init__(self, path: Path, p: Parameters):
        self.path = path
        self.P = np.ascontiguousarray(model.pack(p), dtype=np.float64)
        self.n = p.n_states
        self._lib = ctypes.CDLL(str(path))
        dp = ctypes.POINTER(ctypes.c_double)
        self._lib.hpu_rhs.argtypes = [dp, ctypes.c_double, ctypes.c_double, dp, dp]
        self._lib.hpu_jac.argtypes = [dp, ctypes.c_double, ctypes.c_double, dp, dp, dp, dp]
        self._lib.hpu_mu0.argtypes = [ctypes.c_double, dp, dp]
        self._lib.hpu_xeq.argtypes = [ctypes.c_double, dp, dp]
        self._dp = dp

    def _ptr(self, a: np.ndarray):
        return a.ctypes.data_as(self._dp)

    def rhs(self, x, U: float, mu_0: float) -> np.ndarray:
        """f = rhs(x, U, mu_0) computed by the Fortran code."""
        x = np.ascontiguousarray(x, dtype=np.float64)
        f = np.empty(self.n)
        self._lib.hpu_rhs(self._ptr(x), U, mu_0, self._ptr(self.P), self._ptr(f))
        return f

    def jac(self, x, U: float, mu_0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(d f / d x, d f / d U, d f / d mu_0) computed by the Fortran code."""
        x = np.ascontiguousarray(x, dtype=np.float64)
        J = np.zeros((self.n, self.n), order="F")
        fu, fm = np.empty(self.n), np.empty(self.n)
        self._lib.hpu_jac(
            self._ptr(x), U, mu_0, self._ptr(self.P), J.ctypes.data_as(self._dp), self._ptr(fu), self._ptr(fm)
        )
        return np.array(J), fu, fm

    def mu_0(self, gamma: float) -> tuple[float, float]:
        """(mu_0(gamma), d mu_0 / d gamma) computed by the Fortran code."""
        m, d = ctypes.c_double(), ctypes.c_double()
        self._lib.hpu_mu0(gamma, ctypes.byref(m), ctypes.byref(d))
        return m.value, d.value

    def x_eq(self, gamma: float) -> tuple[np.ndarray, np.ndarray]:
        """(x_eq(gamma), d x_eq / d gamma) computed by the Fortran code."""
        x, d = np.empty(self.n), np.empty(self.n)
        self._lib.hpu_xeq(gamma, self._ptr(x), self._ptr(d))
        return x, d


def compile_model_library(p: Parameters, workdir: str | os.PathLike) -> ModelLibrary:
    """Generate the Fortran model for ``p`` and compile it into ``workdir/libhpu_model.so``."""
    if shutil.which("gfortran") is None:
        raise AutoError("gfortran is not on PATH (apt-get install gfortran)")
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    gen = codegen.generate_fortran(p)
    tag = f"{p.deadband}_{p.governor_form}_{p.water_column}{p.n_states}"
    src = workdir / f"hpu_model_{tag}.f90"
    src.write_text(gen.source)
    digest = hashlib.sha256(gen.source.encode()).hexdigest()[:12]
    lib = workdir / f"libhpu_model_{tag}_{digest}.so"  # distinct per source: ctypes caches by path
    gfortran(["-O2", "-fPIC", "-shared", src.name, "-o", lib.name, "-J", "."], workdir)
    return ModelLibrary(lib, p)


def operating_equilibrium(p: Parameters, gamma: float) -> np.ndarray:
    """x_eq(gamma), the state of :func:`hpu.analysis.operating.operating_point`, where mu_0 does not saturate."""
    op = operating_point(gamma, p)
    if op.saturated or op.status != "ok":
        raise AutoError(
            f"gamma={gamma}: the balance equation saturates or fails ({op.saturated or op.status}); "
            "mu_0(gamma) is not smooth there"
        )
    return op.x


@dataclass(frozen=True)
class Scaling:
    """x = x_eq(gamma) + c * y (elementwise): the variables AUTO works in."""

    c: np.ndarray

    def to_x(self, y: np.ndarray, gamma: float, p: Parameters) -> np.ndarray:
        """The state x = x_eq(gamma) + c y of AUTO's variables ``y``."""
        return operating_equilibrium(p, gamma) + self.c * np.asarray(y)


def critical_scaling(p: Parameters, gamma: float) -> Scaling:
    """Scale by the moduli of the rightmost complex eigenvector of the equilibrium at ``gamma``.

    The eigenvector is normalised so that its s-component has modulus 1e-3; components
    below 1e-6 of the largest are raised to that floor (so that no scale is zero).
    """
    operating_equilibrium(p, gamma)  # raises where the balance saturates
    v = np.abs(critical_mode(operating_point(gamma, p).jacobian(), vectors="right").right)
    v = v / v[1] * 1e-3
    v = np.maximum(v, 1e-6 * v.max())
    return Scaling(v)


def _farray(name: str, values) -> list[str]:
    vals = [codegen.fortran_real(float(v)) for v in values]
    lines = [f"  real(8), parameter :: {name}({len(vals)}) = (/ &"]
    for i in range(0, len(vals), 3):
        chunk = ", ".join(vals[i : i + 3])
        lines.append(f"       {chunk}" + (", &" if i + 3 < len(vals) else " /)"))
    return lines


def equations_file(p: Parameters, scaling: Scaling, gamma_start: float) -> str:
    """The AUTO-07p equations file (Fortran 95) for system (model) with readings ``p``.

    FUNC evaluates the generated :func:`hpu.model.equations.rhs` (module ``hpu_model``) at
    x = x_eq(gamma) + c y, U = gamma U_nom, mu_0 = mu_0(gamma), with the exact Jacobian
    (JAC=1) and d/d gamma; STPNT gives y = 0 at ``gamma_start``, i.e. the equilibrium
    :func:`hpu.model.equations.steady_state` with mu_0 from :func:`hpu.analysis.balance.solve_balance`.
    """
    operating_equilibrium(p, gamma_start)  # raises if the balance saturates at the start
    gen = codegen.generate_fortran(p)
    data = [
        "module hpu_auto_data",
        "  implicit none",
        *_farray("P_PACKED", model.pack(p)),
        *_farray("C_SCALE", scaling.c),
        f"  real(8), parameter :: U_NOM = {codegen.fortran_real(p.U_nom)}",
        f"  real(8), parameter :: GAMMA_START = {codegen.fortran_real(gamma_start)}",
        "end module hpu_auto_data",
    ]
    func = """
subroutine FUNC(NDIM, Y, ICP, PAR, IJAC, F, DFDU, DFDP)
  use hpu_model
  use hpu_auto_data
  implicit none
  integer, intent(in) :: NDIM, ICP(*), IJAC
  double precision, intent(in) :: Y(NDIM), PAR(*)
  double precision, intent(out) :: F(NDIM)
  double precision, intent(inout) :: DFDU(NDIM, NDIM), DFDP(NDIM, *)
  double precision :: x(N_STATES), xeq(N_STATES), dxeq(N_STATES), fx(N_STATES), dfdx(N_STATES, N_STATES)
  double precision :: dfdUv(N_STATES), dfdmu0(N_STATES), gamma, mu0, dmu0
  integer :: i, k
  gamma = PAR(1)
  call hpu_xeq(gamma, xeq, dxeq)
  x = xeq + C_SCALE * Y
  call hpu_mu0(gamma, mu0, dmu0)
  call hpu_rhs(x, gamma * U_NOM, mu0, P_PACKED, fx)
  F = fx / C_SCALE
  if (IJAC == 0) return
  call hpu_jac(x, gamma * U_NOM, mu0, P_PACKED, dfdx, dfdUv, dfdmu0)
  do k = 1, N_STATES
    do i = 1, N_STATES
      DFDU(i, k) = dfdx(i, k) * C_SCALE(k) / C_SCALE(i)
    end do
  end do
  if (IJAC == 1) return
  DFDP(1:N_STATES, 1) = (dfdUv * U_NOM + dfdmu0 * dmu0 + matmul(dfdx, dxeq)) / C_SCALE
end subroutine FUNC

subroutine STPNT(NDIM, Y, PAR, T)
  use hpu_auto_data
  implicit none
  integer, intent(in) :: NDIM
  double precision, intent(inout) :: Y(NDIM), PAR(*)
  double precision, intent(in) :: T
  PAR(1) = GAMMA_START
  Y = 0.0d0
end subroutine STPNT

subroutine BCND
end subroutine BCND

subroutine ICND
end subroutine ICND

subroutine FOPT
end subroutine FOPT

subroutine PVLS
end subroutine PVLS
"""
    return gen.source + "\n" + "\n".join(data) + "\n" + func


def build(
    p: Parameters,
    workdir: str | os.PathLike,
    gamma_start: float,
    name: str = "hpu",
    edit: Callable[[str], str] | None = None,
    source: str | None = None,
) -> AutoModel:
    """Write the equations file and compile it against AUTO-07p's library (as ``@r`` does).

    ``edit``, if given, rewrites the equations file before it is compiled (e.g. another free
    parameter, :func:`hpu.crosscheck.auto_codim2.two_parameter_source`). ``source``: the equations
    file :func:`equations_file` of ``p`` and ``gamma_start`` if the caller has it (it is generated
    otherwise; the generation, SymPy's, costs seconds). ``gamma_start``: where the equilibrium continuation starts
    (the top of its window, ``AutoSettings.gamma_max`` of the caller).
    """
    require_auto()
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    scaling = critical_scaling(p, gamma_start)
    src = equations_file(p, scaling, gamma_start) if source is None else source
    (workdir / f"{name}.f90").write_text(src if edit is None else edit(src))
    libs = [str(x) for x in sorted((auto_dir() / "lib").glob("*.o"))]
    gfortran(["-O2", "-fopenmp", f"{name}.f90", *libs, "-o", f"{name}.exe"], workdir)
    return AutoModel(p, workdir, workdir / f"{name}.exe", scaling, gamma_start)
