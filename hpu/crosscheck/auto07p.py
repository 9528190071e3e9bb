"""Cross-validation against AUTO-07p: equations file, constants, runs and output parsing.

AUTO-07p (Doedel et al.) is the field's standard for numerical continuation. This
module drives it without its interactive shell: it writes an equations file whose
right-hand side is *generated* from :func:`hpu.model.equations.rhs` (:mod:`hpu.crosscheck.codegen`),
compiles it with gfortran against AUTO's library objects (what AUTO's ``@r``
command does), writes the constants file ``fort.2`` and, for restarts, ``fort.3``,
runs the executable and parses ``fort.7`` (branch), ``fort.8`` (solutions) and
``fort.9`` (eigenvalues, Floquet multipliers).

Continuation parameter is gamma = U / U_nom (AUTO's PAR(1)); mu_0 follows gamma
through the balance equation, mu_0(gamma) = M_G(gamma U_nom, theta_0) / M_T(1)
(eq. balance), evaluated inside the equations file. The period is PAR(11).

AUTO's Newton and step-size tests use max-norms relative to the solution, while the
states span 1e-3..1e4 (the oscillation of s is tiny beside the flux linkages, ~1e4).
The equations file therefore works in scaled, shifted variables
y = (x - x_eq(gamma)) / c, with x_eq(gamma) the operating equilibrium
(:func:`hpu.model.equations.steady_state`, traced into Fortran as well) and c the moduli of
the critical eigenvector, so that the equilibrium branch is y = 0 and every
component of the oscillation is O(1) in y. The Jacobian is transformed exactly,
and all results are mapped back to x.
Eigenvalues and Floquet multipliers are invariant under this change of variables.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import re
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hpu.analysis.operating import critical_mode, operating_point
from hpu.crosscheck import codegen
from hpu.model import equations as model
from hpu.model.params import Parameters

#: Debian's location of AUTO-07p (package auto-07p); $AUTO_DIR overrides it.
DEFAULT_AUTO_DIR = "/usr/lib/auto-07p"
#: the apt packages the cross-check needs
APT_PACKAGES = ("auto-07p", "gfortran")

POINT_TYPES = {1: "BP", 2: "LP", 3: "HB", 4: "RG", -4: "UZ", 5: "LP", 6: "BP", 7: "PD", 8: "TR", 9: "EP", -9: "MX"}


class AutoError(RuntimeError):
    """AUTO-07p or gfortran is missing, failed, or wrote output that cannot be parsed."""


# ---------------------------------------------------------------------------
# installation
# ---------------------------------------------------------------------------
def auto_dir() -> Path:
    """AUTO-07p's installation directory: $AUTO_DIR, else Debian's /usr/lib/auto-07p."""
    return Path(os.environ.get("AUTO_DIR", DEFAULT_AUTO_DIR))


def missing_reason() -> str | None:
    """Why the cross-check cannot run here (``None`` if AUTO-07p and gfortran are present)."""
    if shutil.which("gfortran") is None:
        return "gfortran is not on PATH (apt-get install gfortran)"
    libs = sorted((auto_dir() / "lib").glob("*.o"))
    if not libs:
        return f"AUTO-07p's library objects are not in {auto_dir() / 'lib'} (apt-get install auto-07p, or set AUTO_DIR)"
    return None


def in_report(setting: bool | str) -> bool:
    """Whether the report includes the cross-check: ``analysis.auto07p.in_report``.

    ``True``/``False`` as given; ``"auto"`` when AUTO-07p and gfortran are installed.
    """
    if setting == "auto":
        return missing_reason() is None
    return bool(setting)


def _require() -> None:
    reason = missing_reason()
    if reason is not None:
        raise AutoError(reason)


def _gfortran(args: list[str], cwd: Path) -> None:
    res = subprocess.run(["gfortran", *args], cwd=cwd, capture_output=True, text=True)
    if res.returncode != 0:
        raise AutoError(f"gfortran {' '.join(args)} failed in {cwd}:\n{res.stderr[-4000:]}")


# ---------------------------------------------------------------------------
# the generated model as a shared library (for the equality test)
# ---------------------------------------------------------------------------
class ModelLibrary:
    """The generated Fortran model compiled into a shared library, called through ctypes."""

    def __init__(self, path: Path, p: Parameters):
        self.path = path
        self.P = np.ascontiguousarray(model.pack(p), dtype=np.float64)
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
        f = np.empty(9)
        self._lib.hpu_rhs(self._ptr(x), U, mu_0, self._ptr(self.P), self._ptr(f))
        return f

    def jac(self, x, U: float, mu_0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(d f / d x, d f / d U, d f / d mu_0) computed by the Fortran code."""
        x = np.ascontiguousarray(x, dtype=np.float64)
        J = np.zeros((9, 9), order="F")
        fu, fm = np.empty(9), np.empty(9)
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
        x, d = np.empty(9), np.empty(9)
        self._lib.hpu_xeq(gamma, self._ptr(x), self._ptr(d))
        return x, d


def compile_model_library(p: Parameters, workdir: str | os.PathLike) -> ModelLibrary:
    """Generate the Fortran model for ``p`` and compile it into ``workdir/libhpu_model.so``."""
    if shutil.which("gfortran") is None:
        raise AutoError("gfortran is not on PATH (apt-get install gfortran)")
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    gen = codegen.generate_fortran(p)
    tag = f"{p.deadband}_{p.governor_form}"
    src = workdir / f"hpu_model_{tag}.f90"
    src.write_text(gen.source)
    digest = hashlib.sha256(gen.source.encode()).hexdigest()[:12]
    lib = workdir / f"libhpu_model_{tag}_{digest}.so"  # distinct per source: ctypes caches by path
    _gfortran(["-O2", "-fPIC", "-shared", src.name, "-o", lib.name, "-J", "."], workdir)
    return ModelLibrary(lib, p)


# ---------------------------------------------------------------------------
# equations file
# ---------------------------------------------------------------------------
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
  double precision :: x(9), xeq(9), dxeq(9), fx(9), dfdx(9, 9), dfdUv(9), dfdmu0(9), gamma, mu0, dmu0
  integer :: i, k
  gamma = PAR(1)
  call hpu_xeq(gamma, xeq, dxeq)
  x = xeq + C_SCALE * Y
  call hpu_mu0(gamma, mu0, dmu0)
  call hpu_rhs(x, gamma * U_NOM, mu0, P_PACKED, fx)
  F = fx / C_SCALE
  if (IJAC == 0) return
  call hpu_jac(x, gamma * U_NOM, mu0, P_PACKED, dfdx, dfdUv, dfdmu0)
  do k = 1, 9
    do i = 1, 9
      DFDU(i, k) = dfdx(i, k) * C_SCALE(k) / C_SCALE(i)
    end do
  end do
  if (IJAC == 1) return
  DFDP(1:9, 1) = (dfdUv * U_NOM + dfdmu0 * dmu0 + matmul(dfdx, dxeq)) / C_SCALE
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


# ---------------------------------------------------------------------------
# running
# ---------------------------------------------------------------------------
def _const_value(v) -> str:
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_const_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_const_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def constants_file(constants: dict) -> str:
    """AUTO-07p's constants file (new keyword format, Sec. 10.1 of the AUTO manual)."""
    return "\n".join(f"{k} = {_const_value(v)}" for k, v in constants.items()) + "\n"


@dataclass
class Solution:
    """One labelled solution of fort.8."""

    branch: int
    point: int
    type_code: int
    label: int
    ntst: int
    ncol: int
    t: np.ndarray  # mesh on [0, 1]
    y: np.ndarray  # (len(t), NDIM) in AUTO's (scaled) variables
    par: np.ndarray  # PAR(1..NPAR)

    @property
    def type(self) -> str:
        return POINT_TYPES.get(self.type_code, str(self.type_code))


@dataclass
class AutoRun:
    """The parsed output of one AUTO-07p run."""

    branch: pd.DataFrame  # fort.7: branch, point, type, label, stable, par columns
    solutions: list[Solution]
    floquet: dict[tuple[int, int], np.ndarray]  # (branch, |point|) -> complex multipliers
    eigenvalues: dict[tuple[int, int], np.ndarray]
    stdout: str
    fort8: str
    wall_time: float = 0.0


@dataclass
class AutoModel:
    """A compiled AUTO-07p executable for one parameter set."""

    p: Parameters
    workdir: Path
    exe: Path
    scaling: Scaling
    gamma_start: float
    runs: list = field(default_factory=list)

    def x_of(self, y: np.ndarray, gamma: float) -> np.ndarray:
        """States x from AUTO's variables y at ``gamma``."""
        return self.scaling.to_x(y, gamma, self.p)


def build(p: Parameters, workdir: str | os.PathLike, gamma_start: float = 1.0, name: str = "hpu") -> AutoModel:
    """Write the equations file and compile it against AUTO-07p's library (as ``@r`` does)."""
    _require()
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    scaling = critical_scaling(p, gamma_start)
    (workdir / f"{name}.f90").write_text(equations_file(p, scaling, gamma_start))
    libs = [str(x) for x in sorted((auto_dir() / "lib").glob("*.o"))]
    _gfortran(["-O2", "-fopenmp", f"{name}.f90", *libs, "-o", f"{name}.exe"], workdir)
    return AutoModel(p, workdir, workdir / f"{name}.exe", scaling, gamma_start)


def run(am: AutoModel, constants: dict, restart: str | None = None, timeout: float = 600.0) -> AutoRun:
    """Run AUTO-07p once with ``constants``; ``restart`` is the fort.8 text to restart from."""
    wd = am.workdir
    for f in ("fort.2", "fort.3", "fort.7", "fort.8", "fort.9"):
        (wd / f).unlink(missing_ok=True)
    (wd / "fort.2").write_text(constants_file(constants))
    if restart is not None:
        (wd / "fort.3").write_text(restart)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.perf_counter()
    res = subprocess.run([str(am.exe)], cwd=wd, capture_output=True, text=True, timeout=timeout, env=env)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise AutoError(f"AUTO-07p exited with {res.returncode}: {res.stderr[-2000:]}{res.stdout[-2000:]}")
    try:
        b = parse_fort7((wd / "fort.7").read_text())
        fort8 = (wd / "fort.8").read_text() if (wd / "fort.8").exists() else ""
        sols = parse_fort8(fort8)
        fl, ev = parse_fort9((wd / "fort.9").read_text())
    except (OSError, ValueError, IndexError) as exc:
        raise AutoError(f"AUTO-07p output in {wd} cannot be parsed: {exc}\n{res.stdout[-2000:]}") from exc
    out = AutoRun(b, sols, fl, ev, res.stdout, fort8, wall)
    am.runs.append(out)
    return out


# ---------------------------------------------------------------------------
# parsing
# ---------------------------------------------------------------------------
def parse_fort7(text: str) -> pd.DataFrame:
    """fort.7 (the branch): one row per point; ``stable`` from the sign of PT (negative = stable).

    The real columns keep AUTO's order as c0, c1, ...: c0 is PAR(ICP(1)) (gamma), c1 the
    principal solution measure (IPLT), then U(1..) (or their maxima for IPS=2) and, last,
    the other free parameters of ICP (PAR(11), the period, for IPS=2).
    """
    rows = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) < 5 or parts[0] == "0":
            continue
        br, pt, ty, lab = (int(v) for v in parts[:4])
        vals = [float(v) for v in parts[4:]]
        rows.append(
            {
                "branch": abs(br),
                "point": abs(pt),
                "type": POINT_TYPES.get(ty, str(ty)) if ty else "",
                "label": lab,
                "stable": pt < 0,
                **{f"c{i}": v for i, v in enumerate(vals)},
            }  # fmt: skip
        )
    return pd.DataFrame(rows)


def parse_fort8(text: str) -> list[Solution]:
    """fort.8 (labelled solutions): header of 12 or 16 integers, then NROWPR lines of data."""
    lines = text.splitlines()
    sols, i = [], 0
    while i < len(lines):
        head = [int(v) for v in lines[i].split()]
        if len(head) < 12:
            raise ValueError(f"fort.8 line {i + 1}: expected a header of >= 12 integers, got {lines[i]!r}")
        ibr, ntot, itp, lab, nfpr, isw, ntpl, nar, nrowpr, ntst, ncol, npar = head[:12]
        block = " ".join(lines[i + 1 : i + 1 + nrowpr]).split()
        vals = np.array([float(v.replace("D", "E")) for v in block])
        prof = vals[: ntpl * nar].reshape(ntpl, nar)
        sols.append(Solution(ibr, ntot, itp, lab, ntst, ncol, prof[:, 0], prof[:, 1:], vals[-npar:]))
        i += 1 + nrowpr
    return sols


_MULT = re.compile(r"^\s*(-?\d+)\s+(-?\d+)\s+Multiplier\s+\d+\s+(\S+)\s+(\S+)\s+Abs\. Val\.")
_EIG = re.compile(r"^\s*(-?\d+)\s+(-?\d+)\s+Eigenvalue\s+\d+:?\s+(\S+)\s+(\S+)")


def parse_fort9(text: str) -> tuple[dict, dict]:
    """Floquet multipliers and eigenvalues per (branch, point) from fort.9."""
    fl: dict[tuple[int, int], list] = {}
    ev: dict[tuple[int, int], list] = {}
    for line in text.splitlines():
        m = _MULT.match(line)
        if m:
            fl.setdefault((abs(int(m[1])), abs(int(m[2]))), []).append(complex(float(m[3]), float(m[4])))
            continue
        m = _EIG.match(line)
        if m:
            ev.setdefault((abs(int(m[1])), abs(int(m[2]))), []).append(complex(float(m[3]), float(m[4])))
    return ({k: np.array(v) for k, v in fl.items()}, {k: np.array(v) for k, v in ev.items()})


# ---------------------------------------------------------------------------
# continuation in gamma: equilibria with Hopf detection, cycles with Floquet multipliers
# ---------------------------------------------------------------------------
#: AUTO-07p constants shared by both runs (Sec. 10 of the AUTO manual); JAC=1: exact Jacobian
BASE_CONSTANTS = dict(
    NDIM=9, ILP=0, ISW=1, IPLT=0, NBC=0, NINT=0, NPR=0, MXBF=0, IID=2, ITMX=20, ITNW=7, NWTN=3,
    JAC=1, NPAR=11, IADS=1,
)  # fmt: skip


@dataclass(frozen=True)
class AutoSettings:
    """Discretisation, tolerances and limits of the AUTO-07p runs (config ``analysis.auto07p``)."""

    gamma_min: float = 0.8
    gamma_max: float = 1.0
    ntst: int = 80
    ncol: int = 4
    eps: float = 1e-10  # EPSL = EPSU
    epss: float = 1e-8
    ds_equilibria: float = 0.01
    ds_cycles: float = 0.05
    dsmax_cycles: float = 5.0
    nmx_cycles: int = 3000

    @classmethod
    def from_config(cls, section: dict) -> "AutoSettings":
        unknown = set(section) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(
                f"analysis.auto07p: unknown key(s) {sorted(unknown)}; allowed: {sorted(cls.__dataclass_fields__)}"
            )
        return cls(**section)


def continue_equilibria(am: AutoModel, s: AutoSettings) -> tuple[AutoRun, pd.DataFrame]:
    """Continue the operating equilibrium from gamma_start down to ``s.gamma_min`` (IPS=1), Hopf detection on.

    Returns the run and a table of Hopf points: gamma, omega (= 2 pi / PAR(11)), label.
    The equations file uses the unsaturated branch of the balance equation; raises
    :class:`AutoError` if mu_0 saturates anywhere in [gamma_min, gamma_max].
    """
    for g in np.linspace(s.gamma_min, s.gamma_max, 201):
        operating_equilibrium(am.p, float(g))  # raises where the balance saturates
    c = dict(BASE_CONSTANTS, IPS=1, IRS=0, ICP=[1], NTST=s.ntst, NCOL=s.ncol, IAD=3, ISP=1, NMX=5000,
             EPSL=s.eps, EPSU=s.eps, EPSS=s.epss, DS=-abs(s.ds_equilibria), DSMIN=1e-8, DSMAX=abs(s.ds_equilibria),
             RL0=s.gamma_min, RL1=s.gamma_max + 1e-9)  # fmt: skip
    r = run(am, c)
    hopf = [
        {"gamma": sol.par[0], "omega": 2 * np.pi / sol.par[10], "label": sol.label}
        for sol in r.solutions
        if sol.type == "HB"
    ]
    return r, pd.DataFrame(hopf, columns=["gamma", "omega", "label"])


def peak_to_peak(sol: Solution, scale: np.ndarray, component: int, refine: int = 40) -> float:
    """max - min over the period of component ``component`` of x - x_eq (= c y), on the collocation polynomials.

    AUTO stores NCOL+1 equally spaced points per mesh interval; the degree-NCOL polynomial
    through them is evaluated at ``refine`` points per interval.
    """
    v = sol.y[:, component] * scale[component]
    k = sol.ncol
    hi, lo = -np.inf, np.inf
    s_loc = np.linspace(0.0, 1.0, refine)
    for j in range(sol.ntst):
        seg = v[j * k : j * k + k + 1]
        coef = np.polyfit(np.linspace(0.0, 1.0, k + 1), seg, k)
        vals = np.polyval(coef, s_loc)
        hi, lo = max(hi, vals.max()), min(lo, vals.min())
    return float(hi - lo)


def nontrivial_floquet(mult: np.ndarray) -> float:
    """max |mu| over the Floquet multipliers, excluding the trivial one (the multiplier nearest 1)."""
    mult = np.asarray(mult)
    i = int(np.argmin(np.abs(mult - 1.0)))
    return float(np.max(np.abs(np.delete(mult, i))))


def governor_margin(sol: Solution, am: AutoModel) -> dict[str, float]:
    """How far the orbit stays from the governor's nonsmooth pieces (hpu.model.governor).

    Returns the largest |eta| / rho_limit (eta = -sigma chi_s(s) - mu_Delta; rate limiter
    inactive while < 1), the smallest mu - mu_min and mu_max - mu (stroke stops inactive
    while > 0) and the smallest |s| / (z/2) if the deadband is respected.
    """
    p = am.p
    gamma = float(sol.par[0])
    x = np.array([am.x_of(y, gamma) for y in sol.y])
    mu_0 = operating_point(gamma, p).mu_0
    s_, mu_D = x[:, 1], x[:, 8]
    chi = s_ if p.deadband == "neglected" else np.sign(s_) * np.maximum(np.abs(s_) - 0.5 * p.z, 0.0)
    eta = -p.sigma * chi - mu_D
    rate = np.where(eta > 0, eta / p.rho_c, eta / p.rho_o)
    return {
        "eta_over_limit": float(np.max(rate)),
        "mu_minus_mu_min": float(np.min(mu_0 + mu_D - p.mu_min)),
        "mu_max_minus_mu": float(np.min(p.mu_max - mu_0 - mu_D)),
    }


#: the cycle run stops this fraction of the Hopf-to-Hopf distance before the other Hopf point (RL0/RL1):
#: near a Hopf point gamma - gamma_H ~ amplitude^2, so AUTO may step over a narrower window.
STOP_MARGIN = 1e-3

AMPLITUDE_COLUMNS = ("gamma", "period", "amplitude_s", "amplitude_theta", "max_abs_floquet", "stable")


def continue_cycles(
    am: AutoModel, eq_run: AutoRun, hopf_label: int, s: AutoSettings, gammas=(), gamma_stop: float | None = None
) -> tuple[AutoRun, pd.DataFrame]:
    """Continue the periodic orbits from the Hopf point ``hopf_label`` (IPS=2, ICP=[gamma, period]).

    The run stops where gamma reaches ``gamma_stop`` (the other Hopf point, where the family
    shrinks back onto the equilibrium; a window boundary RL0/RL1 just inside it), at the
    first branch point, or after ``s.nmx_cycles`` steps.
    ``gammas`` are written as user points (UZR) so that results can be compared at
    exactly those gammas. Returns the run and the amplitude table (columns
    :data:`AMPLITUDE_COLUMNS`, plus label, point, governor margins and status).
    """
    uzr = {1: [float(g) for g in gammas]} if len(gammas) else {}
    start = next(sol.par[0] for sol in eq_run.solutions if sol.label == hopf_label)
    rl0, rl1 = s.gamma_min, s.gamma_max
    if gamma_stop is not None:
        inside = STOP_MARGIN * abs(start - gamma_stop) * np.sign(start - gamma_stop)
        rl0, rl1 = (gamma_stop + inside, start + 1e-3) if gamma_stop < start else (start - 1e-3, gamma_stop + inside)
    c = dict(BASE_CONSTANTS, IPS=2, IRS=int(hopf_label), ICP=[1, 11], NTST=s.ntst, NCOL=s.ncol, IAD=3, ISP=2,
             NMX=s.nmx_cycles, EPSL=s.eps, EPSU=s.eps, EPSS=s.epss, DS=s.ds_cycles, DSMIN=1e-8,
             DSMAX=s.dsmax_cycles, RL0=float(rl0), RL1=float(rl1), STOP=["BP1"], UZR=uzr)  # fmt: skip
    r = run(am, c, restart=eq_run.fort8)
    keys = zip(r.branch["branch"], r.branch["point"], strict=True)
    stable = dict(zip(keys, r.branch["stable"], strict=True))
    rows = []
    for sol in r.solutions:
        if sol.type != "UZ":
            continue
        key = (abs(sol.branch), abs(sol.point))
        mult = r.floquet.get(key)
        row = {
            "gamma": float(sol.par[0]),
            "period": float(sol.par[10]),
            "amplitude_s": peak_to_peak(sol, am.scaling.c, 1),
            "amplitude_theta": peak_to_peak(sol, am.scaling.c, 0),
            "max_abs_floquet": nontrivial_floquet(mult) if mult is not None else np.nan,
            "stable": bool(stable.get(key, False)),
            "label": sol.label,
            "point": sol.point,
            **governor_margin(sol, am),
        }
        row["status"] = "ok" if mult is not None else "no Floquet multipliers in fort.9"
        rows.append(row)
    end = r.branch["type"].iloc[-1] if len(r.branch) else "no points"
    for g in uzr.get(1, []):
        if not any(abs(row["gamma"] - g) <= 1e-9 * max(1.0, abs(g)) for row in rows):
            rows.append({"gamma": g, "status": f"AUTO wrote no solution at this gamma (the branch ended with {end!r})"})
    return r, pd.DataFrame(rows, columns=[*AMPLITUDE_COLUMNS, "label", "point", "eta_over_limit",
                                          "mu_minus_mu_min", "mu_max_minus_mu", "status"])  # fmt: skip


def compare_amplitude(hpu_table: pd.DataFrame, auto_table: pd.DataFrame, gamma_tol: float = 1e-9) -> pd.DataFrame:
    """Differences between hpu's amplitude table and AUTO-07p's at the same gammas.

    Both tables have the columns :data:`AMPLITUDE_COLUMNS` (``results/cycles/amplitude.csv``
    for hpu); rows are matched by gamma within ``gamma_tol``. Unmatched hpu rows get
    status "no AUTO point at this gamma" (never dropped).
    """
    missing = [c for t in (hpu_table, auto_table) for c in AMPLITUDE_COLUMNS if c not in t.columns]
    if missing:
        raise ValueError(f"compare_amplitude: missing column(s) {sorted(set(missing))}; required: {AMPLITUDE_COLUMNS}")
    rows = []
    ag = auto_table["gamma"].to_numpy()
    for _, h in hpu_table.iterrows():
        j = int(np.argmin(np.abs(ag - h["gamma"]))) if len(ag) else -1
        if j < 0 or abs(ag[j] - h["gamma"]) > gamma_tol:
            rows.append({"gamma": h["gamma"], "status": "no AUTO point at this gamma"})
            continue
        a = auto_table.iloc[j]
        row = {"gamma": h["gamma"], "status": "ok"}
        for col in ("period", "amplitude_s", "amplitude_theta"):
            row[f"{col}_hpu"], row[f"{col}_auto"] = h[col], a[col]
            row[f"{col}_rel_diff"] = abs(h[col] - a[col]) / abs(a[col])
        row["max_abs_floquet_hpu"], row["max_abs_floquet_auto"] = h["max_abs_floquet"], a["max_abs_floquet"]
        row["stable_hpu"], row["stable_auto"] = bool(h["stable"]), bool(a["stable"])
        row["stability_agrees"] = row["stable_hpu"] == row["stable_auto"]
        rows.append(row)
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------
# small hpu-side references (until hpu.analysis.hopf and hpu.analysis.cycles land)
# ---------------------------------------------------------------------------
def critical_eigenvalue(p: Parameters, gamma: float) -> complex:
    """The critical eigenvalue (:func:`hpu.analysis.operating.critical_mode`) at x_eq(gamma)."""
    operating_equilibrium(p, gamma)  # raises where the balance saturates
    return critical_mode(operating_point(gamma, p).jacobian()).eigenvalue


def _critical_real_part(p: Parameters, gamma: float) -> float:
    return critical_eigenvalue(p, gamma).real


def reference_hopf_points(p: Parameters, gamma_min: float, gamma_max: float, num: int = 81, xtol: float = 1e-12):
    """Hopf gammas by bracketing the real part of the rightmost complex pair of hpu.model.equations.jacobian.

    A grid of ``num`` gammas, then Brent's method on each sign change. Independent of AUTO:
    complex-step Jacobian and LAPACK eigenvalues.
    """
    from scipy.optimize import brentq

    g = np.linspace(gamma_min, gamma_max, num)
    re = np.array([_critical_real_part(p, x) for x in g])
    roots = []
    for i in range(num - 1):
        if re[i] * re[i + 1] < 0:
            roots.append(brentq(lambda x: _critical_real_part(p, x), g[i], g[i + 1], xtol=xtol, rtol=1e-15))
    return roots


@dataclass
class ShootingOrbit:
    """A periodic orbit of hpu.model.equations.rhs by simple shooting."""

    gamma: float
    period: float
    x0: np.ndarray
    residual: float
    floquet: np.ndarray
    amplitude_s: float
    amplitude_theta: float

    @property
    def max_abs_floquet(self) -> float:
        return nontrivial_floquet(self.floquet)

    @property
    def stable(self) -> bool:
        return self.max_abs_floquet < 1.0


#: tolerance of the shooting integration and the residual it must reach (max |phi_T(x0) - x0| / scale)
SHOOTING_RTOL = 1e-12
SHOOTING_RESIDUAL = 1e-10


def reference_orbit(
    p: Parameters, gamma: float, x0: np.ndarray, T0: float, rtol: float = SHOOTING_RTOL, maxiter: int = 20
) -> ShootingOrbit:
    """Simple shooting with Newton on (x(0) with s(0) = 0, T): phi_T(x0) = x0.

    Integrates the state and its variational equation with DOP853 (``rtol``, atol = rtol
    times the state's scale) on hpu.model.equations.rhs / hpu.model.equations.jacobian. The initial guess
    (x0, T0) only starts Newton; the converged orbit depends on hpu's equations alone.
    """
    from scipy.integrate import solve_ivp

    op = operating_point(gamma, p)
    U, mu_0 = op.U, op.mu_0
    P = model.pack(p)
    scale = np.maximum(np.abs(operating_equilibrium(p, gamma)), 1e-3)
    atol = np.concatenate([rtol * scale, np.full(81, rtol)])

    def var(t, z):
        x = z[:9]
        Phi = z[9:].reshape(9, 9)
        return np.concatenate([model.rhs(x, U, mu_0, P), (model.jacobian(x, U, mu_0, P) @ Phi).ravel()])

    def flow(x, T, dense=False):
        z0 = np.concatenate([x, np.eye(9).ravel()])
        return solve_ivp(var, (0.0, T), z0, method="DOP853", rtol=rtol, atol=atol, dense_output=dense)

    x, T = np.array(x0, dtype=float), float(T0)
    x[1] = 0.0
    free = [k for k in range(9) if k != 1]
    res = np.inf
    for _ in range(maxiter):
        sol = flow(x, T)
        xT = sol.y[:9, -1]
        M = sol.y[9:, -1].reshape(9, 9)
        r = xT - x
        res = float(np.max(np.abs(r) / scale))
        if res < 1e-11:
            break
        A = np.column_stack([(M - np.eye(9))[:, free], model.rhs(xT, U, mu_0, P)])
        dz = np.linalg.solve(A, -r)
        x[free] += dz[:-1]
        T += dz[-1]
    sol = flow(x, T, dense=True)
    M = sol.y[9:, -1].reshape(9, 9)
    tt = np.linspace(0.0, T, 8001)
    xs = sol.sol(tt)[:9]

    def p2p(v):
        return _refined_extreme(tt, v, +1) - _refined_extreme(tt, v, -1)

    return ShootingOrbit(gamma, T, x, res, np.linalg.eigvals(M), p2p(xs[1]), p2p(xs[0]))


def _refined_extreme(t, v, sign):
    """Max (sign=+1) or min (sign=-1) of samples ``v`` refined by a parabola through the extreme sample."""
    i = int(np.argmax(sign * v))
    i = min(max(i, 1), len(v) - 2)
    y0, y1, y2 = v[i - 1], v[i], v[i + 1]
    den = y0 - 2 * y1 + y2
    if den == 0:
        return float(y1)
    d = 0.5 * (y0 - y2) / den
    return float(y1 - 0.25 * (y0 - y2) * d)


# ---------------------------------------------------------------------------
# the cross-check of one reading (used by workflow/scripts/auto07p_crosscheck.py)
# ---------------------------------------------------------------------------
@dataclass
class CrossCheck:
    """AUTO-07p against hpu for one reading."""

    reading: str
    hopf: pd.DataFrame  # reading, source (auto|hpu), gamma, omega
    auto_cycles: pd.DataFrame  # AMPLITUDE_COLUMNS + margins, AUTO's user points
    hpu_cycles: pd.DataFrame  # AMPLITUDE_COLUMNS + residual, status: hpu's shooting at some of those gammas
    differences: pd.DataFrame  # compare_amplitude(hpu_cycles, auto_cycles)
    cycle_wall_time: float  # AUTO's cycle continuation, Hopf point to Hopf point [s]


def crosscheck(
    p: Parameters, reading: str, s: AutoSettings, workdir: str | os.PathLike, n_gammas: int, n_shooting: int
) -> CrossCheck:
    """Equilibria with Hopf detection and the cycle family from Hopf point to Hopf point, in AUTO and in hpu.

    AUTO writes user points at ``n_gammas`` gammas evenly spaced strictly between the two
    Hopf points it finds; hpu's simple shooting (:func:`reference_orbit`) is run at
    ``n_shooting`` of them, started from AUTO's orbit. If AUTO does not find exactly two
    Hopf points, the cycle tables are empty and the Hopf table says so.
    """
    am = build(p, Path(workdir))
    eq, hopf_auto = continue_equilibria(am, s)
    ref = reference_hopf_points(p, s.gamma_min, s.gamma_max)
    hopf = pd.concat(
        [
            hopf_auto.assign(reading=reading, source="auto07p")[["reading", "source", "gamma", "omega"]],
            pd.DataFrame(
                {"reading": reading, "source": "hpu", "gamma": ref, "omega": [critical_eigenvalue(p, g).imag for g in ref]}
            ),
        ],
        ignore_index=True,
    )
    empty = pd.DataFrame(columns=[*AMPLITUDE_COLUMNS, "status"])
    if len(hopf_auto) != 2:
        hopf["status"] = f"AUTO found {len(hopf_auto)} Hopf points, the cycle cross-check needs 2"
        return CrossCheck(reading, hopf, empty, empty, empty, float("nan"))
    hopf["status"] = "ok"
    h = hopf_auto.sort_values("gamma", ascending=False)
    g_hi, g_lo = float(h["gamma"].iloc[0]), float(h["gamma"].iloc[1])
    gammas = g_lo + (g_hi - g_lo) * (np.arange(1, n_gammas + 1) / (n_gammas + 1))
    cyc, table = continue_cycles(am, eq, int(h["label"].iloc[0]), s, gammas=gammas, gamma_stop=g_lo)
    table.insert(0, "reading", reading)
    idx = np.unique(np.linspace(0, len(table) - 1, n_shooting).round().astype(int)) if len(table) else []
    rows = []
    for i in idx:
        row = table.iloc[i]
        if row["status"] != "ok":
            rows.append({"reading": reading, "gamma": row["gamma"], "status": "no AUTO orbit to start from"})
            continue
        sol = next(x for x in cyc.solutions if x.label == row["label"])
        X = np.array([am.x_of(y, sol.par[0]) for y in sol.y])
        try:
            orb = reference_orbit(p, float(row["gamma"]), X[int(np.argmin(np.abs(X[:, 1])))], float(row["period"]))
        except (np.linalg.LinAlgError, ValueError, RuntimeError) as exc:
            rows.append({"reading": reading, "gamma": row["gamma"], "status": f"shooting failed: {exc}"})
            continue
        ok = orb.residual < SHOOTING_RESIDUAL
        rows.append({"reading": reading, "gamma": orb.gamma, "period": orb.period, "amplitude_s": orb.amplitude_s,
                     "amplitude_theta": orb.amplitude_theta, "max_abs_floquet": orb.max_abs_floquet,
                     "stable": orb.stable, "residual": orb.residual,
                     "status": "ok" if ok else f"shooting did not converge (residual {orb.residual:.2e})"})  # fmt: skip
    hpu_cycles = pd.DataFrame(rows, columns=["reading", *AMPLITUDE_COLUMNS, "residual", "status"])
    diff = compare_amplitude(hpu_cycles[hpu_cycles["status"] == "ok"], table[table["status"] == "ok"])
    diff.insert(0, "reading", reading)
    diff["eta_over_limit"] = [
        float(table.loc[np.argmin(np.abs(table["gamma"] - g)), "eta_over_limit"]) for g in diff["gamma"]
    ]
    return CrossCheck(reading, hopf, table, hpu_cycles, diff, cyc.wall_time)


#: agreement required of the cross-check: Hopf gamma (absolute), period and amplitudes (relative)
TOLERANCES = {"hopf_gamma": 1e-6, "period": 1e-6, "amplitude": 1e-4}
_SETTING_KEYS = tuple(AutoSettings.__dataclass_fields__)


def crosscheck_tables(config: dict, workdir: str | os.PathLike) -> dict[str, pd.DataFrame]:
    """Run :func:`crosscheck` for every reading of ``config["analysis"]["auto07p"]["readings"]``.

    Returns the tables hopf_points, auto_cycles, hpu_cycles, differences, timing and the
    per-reading summary (one row per reading, the differences table of the report).
    """
    from hpu.config import apply_overrides
    from hpu.model.params import build_parameters

    _require()
    sec = config["analysis"]["auto07p"]
    s = AutoSettings.from_config({k: sec[k] for k in _SETTING_KEYS})
    out = {k: [] for k in ("hopf_points", "auto_cycles", "hpu_cycles", "differences", "timing", "summary")}
    for name, overrides in sec["readings"].items():
        p = build_parameters(apply_overrides(config, overrides))
        cc = crosscheck(p, name, s, Path(workdir) / name, sec["n_gammas"], sec["n_shooting"])
        out["hopf_points"].append(cc.hopf)
        out["auto_cycles"].append(cc.auto_cycles)
        out["hpu_cycles"].append(cc.hpu_cycles)
        out["differences"].append(cc.differences)
        timing = {"reading": name, "cycle_wall_time_s": cc.cycle_wall_time, "n_user_points": len(cc.auto_cycles),
                  "ntst": s.ntst, "ncol": s.ncol}  # fmt: skip
        out["timing"].append(pd.DataFrame([timing]))
        out["summary"].append(_summary(name, overrides, cc))
    return {k: pd.concat(v, ignore_index=True) for k, v in out.items()}


def _summary(name: str, overrides: dict, cc: CrossCheck) -> pd.DataFrame:
    h = cc.hopf
    a = np.sort(h.loc[h["source"] == "auto07p", "gamma"].to_numpy())
    r = np.sort(h.loc[h["source"] == "hpu", "gamma"].to_numpy())
    row = {"reading": name, "overrides": ", ".join(f"{k}={v}" for k, v in overrides.items()) or "(defaults)",
           "n_hopf_auto": len(a), "n_hopf_hpu": len(r)}  # fmt: skip
    if len(a) == len(r) == 2:
        row.update(gamma_1=a[0], gamma_2=a[1], d_gamma_1=a[0] - r[0], d_gamma_2=a[1] - r[1])
    failures = int((cc.auto_cycles["status"] != "ok").sum() + (cc.hpu_cycles["status"] != "ok").sum())
    row["failures"] = failures
    d = cc.differences
    if len(d):
        row.update(
            period_rel=float(d["period_rel_diff"].max()),
            amplitude_s_rel=float(d["amplitude_s_rel_diff"].max()),
            amplitude_theta_rel=float(d["amplitude_theta_rel_diff"].max()),
            stability=f"{int(d['stability_agrees'].sum())}/{len(d)}",
            max_eta_over_limit=float(cc.auto_cycles["eta_over_limit"].max()),
            all_stable_auto=bool(cc.auto_cycles["stable"].all()),
        )
        row["within_tolerance"] = bool(
            max(abs(row["d_gamma_1"]), abs(row["d_gamma_2"])) < TOLERANCES["hopf_gamma"]
            and row["period_rel"] < TOLERANCES["period"]
            and max(row["amplitude_s_rel"], row["amplitude_theta_rel"]) < TOLERANCES["amplitude"]
            and d["stability_agrees"].all()
            and failures == 0
        )
    return pd.DataFrame([row])


def write_crosscheck(tables: dict[str, pd.DataFrame], output, section: dict | None = None) -> None:
    """Write the cross-check tables (CSV), the differences tabular and the macros (hpu.io, hpu.report.tex).

    ``section`` is ``config["analysis"]["auto07p"]``; its settings become macros too.
    """
    from hpu.io import write_csv, write_text
    from hpu.report.tex import macros, tabular

    for name in ("hopf_points", "auto_cycles", "hpu_cycles", "differences", "timing"):
        write_csv(tables[name], output[name], float_format="%.12g")
    summ = tables["summary"]
    columns = {"reading": "reading", "gamma_1": r"$\gamma_1$", "d_gamma_1": r"$\Delta\gamma_1$",
               "gamma_2": r"$\gamma_2$", "d_gamma_2": r"$\Delta\gamma_2$", "period_rel": r"$\delta T$",
               "amplitude_s_rel": r"$\delta A_s$", "amplitude_theta_rel": r"$\delta A_\theta$",
               "stability": "stab.", "max_eta_over_limit": r"$\max|\eta|/\rho$",
               "within_tolerance": "pass"}  # fmt: skip
    shown = summ.reindex(columns=list(columns)).copy()
    for col in ("gamma_1", "gamma_2"):  # Hopf gammas with the digits that the 1e-6 comparison needs
        shown[col] = [f"{g:.7f}" if pd.notna(g) else "--" for g in shown[col]]
    body = tabular(shown, columns, align="lrrrrrrrlrl", digits=3)
    write_text(body, output["table"])
    vals: dict[str, object] = {
        "auto_tol_hopf": TOLERANCES["hopf_gamma"],
        "auto_tol_period": TOLERANCES["period"],
        "auto_tol_amplitude": TOLERANCES["amplitude"],
        "auto_n_readings": len(summ),
        "auto_n_pass": int(summ.get("within_tolerance", pd.Series(dtype=bool)).fillna(False).sum()),
    }
    for _, row in summ.iterrows():
        key = f"auto_{row['reading']}"
        for col in ("gamma_1", "gamma_2"):
            if col in row and pd.notna(row[col]):
                vals[f"{key}_{col}"] = f"${float(row[col]):.7f}$"
        for col in ("max_eta_over_limit", "period_rel", "amplitude_s_rel", "amplitude_theta_rel"):
            if col in row and pd.notna(row[col]):
                vals[f"{key}_{col}"] = float(row[col])
        if "d_gamma_1" in row and pd.notna(row["d_gamma_1"]):
            vals[f"{key}_hopf_diff"] = float(max(abs(row["d_gamma_1"]), abs(row["d_gamma_2"])))
    vals["auto_shooting_rtol"] = SHOOTING_RTOL
    vals["auto_shooting_residual"] = SHOOTING_RESIDUAL
    for _, row in summ.iterrows():
        key = f"auto_{row['reading']}"
        if "all_stable_auto" in row and pd.notna(row["all_stable_auto"]):
            vals[f"{key}_stability_text"] = (
                "every cycle of the family is stable, so both Hopf bifurcations are supercritical"
                if row["all_stable_auto"]
                else "some cycles of the family are unstable"
            )
        if "max_eta_over_limit" in row and pd.notna(row["max_eta_over_limit"]):
            eta = float(row["max_eta_over_limit"])
            vals[f"{key}_limiter_text"] = (
                f"the rate limiter stays inactive (its input reaches at most {eta:.3g} of its limit)"
                if eta < 1
                else f"the rate limiter saturates on part of the orbits (its input reaches {eta:.3g} times its limit)"
            )
    for key in ("ntst", "ncol", "eps", "epss", "n_gammas", "n_shooting"):
        if section is not None:
            vals[f"auto_{key}"] = section[key]
    t = tables["timing"]
    for _, row in t.iterrows():
        vals[f"auto_{row['reading']}_cycle_time"] = float(row["cycle_wall_time_s"])
    c = tables["auto_cycles"]
    if len(c):
        vals["auto_max_amplitude_s"] = float(c["amplitude_s"].max())
    write_text(macros(vals, digits=3), output["macros"])


def plot_crosscheck(inputs, outputs) -> None:
    """Figures: amplitude of s and period against gamma, AUTO-07p (lines) and hpu (markers), Hopf points."""
    from hpu.io import read_table
    from hpu.report.plots import figure, save_figure

    auto = read_table(inputs["auto"], required=("reading", *AMPLITUDE_COLUMNS))
    ref = read_table(inputs["hpu"], required=("reading", *AMPLITUDE_COLUMNS))
    hopf = read_table(inputs["hopf"], required=("reading", "source", "gamma"))
    from matplotlib.lines import Line2D

    for what, ylabel, out in (
        ("amplitude_s", r"peak-to-peak amplitude of $s$ [p.u.]", outputs["amplitude"]),
        ("period", r"period $T$ [s]", outputs["period"]),
    ):
        fig, ax = figure()
        handles = []
        for k, (name, a) in enumerate(auto.groupby("reading", sort=False)):
            color = f"C{k}"
            hp = hopf[(hopf["reading"] == name) & (hopf["source"] == "auto07p")].sort_values("gamma")
            ends = pd.DataFrame({"gamma": hp["gamma"], what: 0.0 if what == "amplitude_s" else 2 * np.pi / hp["omega"]})
            a = pd.concat([a[["gamma", what]], ends]).sort_values("gamma")
            ax.plot(a["gamma"], a[what], "-", color=color)
            r = ref[ref["reading"] == name]
            ax.plot(r["gamma"], r[what], "o", mfc="none", color=color)
            ax.plot(ends["gamma"], ends[what], "D", color=color, ms=4)
            handles.append(Line2D([], [], color=color, label=name.replace("_", " ")))
        handles += [
            Line2D([], [], color="k", label="AUTO-07p, user points"),
            Line2D([], [], color="k", marker="o", mfc="none", ls="none", label="hpu shooting"),
            Line2D([], [], color="k", marker="D", ms=4, ls="none", label="Hopf points (AUTO-07p)"),
        ]
        ax.set_xlabel(r"$\gamma = U/U_{nom}$")
        ax.set_ylabel(ylabel)
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        save_figure(fig, out[0], out[1])
