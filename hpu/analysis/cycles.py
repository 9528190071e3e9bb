"""Periodic orbits of system (model) computed directly: shooting, continuation, Floquet.

The paper (Sec. "Analysis of transient processes") finds the oscillations by long
transients. Here the limit cycles are computed as solutions of a boundary-value
problem, so that they need not be waited for:

* **Shooting** with the period unknown: find ``(x0, T)`` with ``phi(T, x0) = x0``
  and the phase condition ``<f(x_ref), x0 - x_ref> = 0`` (scaled), by Newton's
  method on the monodromy matrix from the variational equations
  (:func:`hpu.analysis.integrator.flow_and_monodromy`).
* **Start at a Hopf point** (the analogue of the Andronov-Hopf bifurcation the paper
  names): the first orbit is found with gamma free and its amplitude along the
  critical eigenvector fixed, so Newton cannot fall onto the equilibrium.
* **Pseudo-arclength continuation** in gamma (Keller), so that folds are passed,
  until the amplitude returns to zero (the other Hopf point) or a limit is met.
* **Floquet multipliers**: the eigenvalues of the monodromy matrix; one is the trivial
  multiplier 1; the cycle is orbitally stable when all others lie inside the unit circle.

All unknowns are scaled by ``scale`` (one number per state, ``analysis.solver.state_scale``):
``z = x / scale``. Residuals are reported in that scaled max-norm.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from hpu.analysis.hopf import HopfPoint, critical_real_part, predicted_amplitude
from hpu.analysis.integrator import flow_and_monodromy, integrate
from hpu.analysis.operating import critical_mode, operating_point
from hpu.model.equations import pack, rhs
from hpu.model.params import Parameters


@dataclass(frozen=True)
class Solver:
    """Integration and Newton settings (config ``analysis.solver``)."""

    rtol: float
    state_scale: tuple
    newton_tol: float
    newton_max_iter: int
    fd_gamma: float
    samples_per_period: int
    period_guess: float  # s, the period Newton's shooting from a transient's end state starts at

    @property
    def scale(self) -> np.ndarray:
        """The per-state scale ``state_scale`` as an array."""
        return np.asarray(self.state_scale, float)

    @property
    def atol(self) -> np.ndarray:
        """The absolute tolerances rtol * scale of the integrations."""
        return self.rtol * self.scale

    @classmethod
    def from_config(cls, solver_cfg: dict) -> "Solver":
        """The settings from config ``analysis.solver``."""
        return cls(
            rtol=float(solver_cfg["rtol"]),
            state_scale=tuple(float(v) for v in solver_cfg["state_scale"]),
            newton_tol=float(solver_cfg["newton_tol"]),
            newton_max_iter=int(solver_cfg["newton_max_iter"]),
            fd_gamma=float(solver_cfg["fd_gamma"]),
            samples_per_period=int(solver_cfg["samples_per_period"]),
            period_guess=float(solver_cfg["period_guess"]),
        )

    def halved(self) -> "Solver":
        """The same settings with the integration tolerance halved (convergence checks)."""
        return dataclasses.replace(self, rtol=self.rtol / 2)


@dataclass
class Orbit:
    """One periodic orbit: x0 on the orbit, its period, and its Floquet data."""

    gamma: float
    x0: np.ndarray
    T: float
    U: float
    mu_0: float
    residual: float = np.nan  # scaled max-norm of phi(T, x0) - x0
    multipliers: np.ndarray = field(default_factory=lambda: np.full(9, np.nan + 0j))
    amplitude_s: float = np.nan
    amplitude_theta: float = np.nan
    status: str = "ok"
    reason: str = ""
    n_newton: int = 0

    @property
    def trivial_index(self) -> int:
        """Index of the trivial Floquet multiplier (the one nearest 1)."""
        return int(np.argmin(np.abs(self.multipliers - 1.0)))

    @property
    def trivial_multiplier(self) -> complex:
        """The trivial Floquet multiplier (1 on an exact orbit)."""
        return complex(self.multipliers[self.trivial_index])

    @property
    def max_abs_floquet(self) -> float:
        """max |multiplier| over all multipliers but the trivial one."""
        others = np.delete(self.multipliers, self.trivial_index)
        return float(np.max(np.abs(others)))

    @property
    def stable(self) -> bool:
        """Converged, with every nontrivial multiplier inside the unit circle."""
        return bool(self.status == "ok" and self.max_abs_floquet < 1.0)


def _flow(x0, T, op_U, mu_0, P, solver: Solver):
    x, _, info = integrate(x0, T, op_U, mu_0, P, solver.rtol, solver.atol)
    return x, info


def shooting_residual(z, T, U, mu_0, P, solver: Solver):
    """(phi(T, x0) - x0) / scale with x0 = z * scale, and the monodromy matrix."""
    S = solver.scale
    x0 = z * S
    xT, M, _, info = flow_and_monodromy(x0, T, U, mu_0, P, solver.rtol, solver.atol)
    return (xT - x0) / S, xT, M, info


def _gamma_column(z, T, gamma, p, P, solver):
    """d/d gamma of the scaled shooting residual, by central differences (U and mu_0 move)."""
    h = solver.fd_gamma
    S = solver.scale
    out = []
    for g in (gamma + h, gamma - h):
        op = operating_point(g, p, P=P)
        xT, info = _flow(z * S, T, op.U, op.mu_0, P, solver)
        out.append((xT - z * S) / S)
    return (out[0] - out[1]) / (2 * h)


def _finalize(orbit: Orbit, P, solver: Solver) -> Orbit:
    """Residual, Floquet multipliers and amplitudes at a converged orbit."""
    S = solver.scale
    n = solver.samples_per_period
    t = np.linspace(0.0, orbit.T, n + 1)
    xT, M, X, info = flow_and_monodromy(orbit.x0, orbit.T, orbit.U, orbit.mu_0, P, solver.rtol, solver.atol, t_out=t)
    if info["status"] != 0:
        orbit.status, orbit.reason = "failed", f"integration: {info['reason']}"
        return orbit
    orbit.residual = float(np.max(np.abs((xT - orbit.x0) / S)))
    orbit.multipliers = np.linalg.eigvals(M)
    orbit.amplitude_s = peak_to_peak(X[:, 1])
    orbit.amplitude_theta = peak_to_peak(X[:, 0])
    return orbit


def peak_to_peak(v: np.ndarray) -> float:
    """max - min of a periodic sample, each extremum refined by a parabola through 3 samples."""
    v = np.asarray(v[:-1], float)  # last sample repeats the first

    def refined(i, sign):
        a, b, c = v[i - 1], v[i], v[(i + 1) % v.size]
        den = a - 2 * b + c
        return b if den == 0 else b - 0.125 * (a - c) ** 2 / den

    i_max, i_min = int(np.argmax(v)), int(np.argmin(v))
    return float(refined(i_max, 1) - refined(i_min, -1))


def newton_orbit(x0, T, gamma, p: Parameters, solver: Solver, P=None, x_ref=None) -> Orbit:
    """Shooting at fixed gamma: Newton on (x0, T) with the phase condition at ``x_ref``.

    Parameters
    ----------
    x0, T : initial guess of a point on the orbit and of the period [s].
    gamma : float
        U / U_nom; mu_0 is re-set from the balance equation.
    x_ref : array, optional
        Reference point of the phase condition <f(x_ref), x0 - x_ref> = 0; ``x0`` by default.
    """
    P = pack(p) if P is None else P
    op = operating_point(gamma, p)
    S = solver.scale
    z = np.asarray(x0, float) / S
    z_ref = z.copy() if x_ref is None else np.asarray(x_ref, float) / S
    f_ref = rhs(z_ref * S, op.U, op.mu_0, P) / S
    f_ref /= np.linalg.norm(f_ref)
    orbit = Orbit(gamma, z * S, float(T), op.U, op.mu_0)
    for it in range(1, solver.newton_max_iter + 1):
        F, xT, M, info = shooting_residual(z, T, op.U, op.mu_0, P, solver)
        if info["status"] != 0 or not np.all(np.isfinite(F)):
            orbit.status, orbit.reason, orbit.n_newton = "failed", f"integration: {info['reason']}", it
            return orbit
        if np.max(np.abs(F)) < solver.newton_tol and abs(f_ref @ (z - z_ref)) < solver.newton_tol:
            orbit.x0, orbit.T, orbit.n_newton = z * S, float(T), it
            return _finalize(orbit, P, solver)
        Ms = M * S[None, :] / S[:, None]
        A = np.zeros((10, 10))
        A[:9, :9] = Ms - np.eye(9)
        A[:9, 9] = rhs(xT, op.U, op.mu_0, P) / S
        A[9, :9] = f_ref
        rhs_vec = np.concatenate([F, [f_ref @ (z - z_ref)]])
        try:
            d = np.linalg.solve(A, -rhs_vec)
        except np.linalg.LinAlgError:
            orbit.status, orbit.reason, orbit.n_newton = "failed", "Newton: singular Jacobian", it
            return orbit
        # damped Newton: halve the step until the residual decreases (the weakly attracting
        # direction of a cycle near a Hopf point makes full steps overshoot)
        f_norm = np.max(np.abs(rhs_vec))
        lam = 1.0
        for _ in range(8):
            zt, Tt = z + lam * d[:9], T + lam * d[9]
            if Tt > 0:
                xt, info_t = _flow(zt * S, Tt, op.U, op.mu_0, P, solver)
                res_t = max(np.max(np.abs((xt - zt * S) / S)), abs(f_ref @ (zt - z_ref)))
                if info_t["status"] == 0 and np.isfinite(res_t) and res_t < f_norm:
                    break
            lam *= 0.5
        d = lam * d
        z = z + d[:9]
        T = T + d[9]
        if np.max(np.abs(d)) < solver.newton_tol:
            orbit.x0, orbit.T, orbit.n_newton = z * S, float(T), it
            return _finalize(orbit, P, solver)
        if T <= 0:
            orbit.status, orbit.reason, orbit.n_newton = "failed", "Newton: period became non-positive", it
            return orbit
    orbit.x0, orbit.T, orbit.n_newton = z * S, float(T), solver.newton_max_iter
    orbit.status, orbit.reason = "failed", f"Newton: no convergence in {solver.newton_max_iter} iterations"
    return _finalize(orbit, P, solver) if orbit.status == "ok" else orbit


def cycle_near_hopf(gamma_H: float, p: Parameters, solver: Solver, epsilon: float, P=None) -> Orbit:
    """The first orbit off a Hopf point: gamma free, amplitude ``epsilon`` along the critical eigenvector.

    Unknowns (z, T, gamma); equations: periodicity (9), phase <Im v, z - z_eq(gamma)> = 0,
    amplitude <Re v, z - z_eq(gamma)> = epsilon, with v the scaled critical eigenvector at
    gamma_H normalised so that Re v and Im v are orthogonal unit vectors.
    """
    P = pack(p) if P is None else P
    S = solver.scale
    op = operating_point(gamma_H, p, P=P)
    mode = critical_mode(op.jacobian(), vectors="right")
    lam, v = mode.eigenvalue, mode.right
    v = v / S
    # rotate v so that Re v is orthogonal to Im v
    a, b = v.real, v.imag
    phi = 0.5 * np.arctan2(2 * a @ b, a @ a - b @ b)
    v = v * np.exp(-1j * phi)
    er, ei = v.real / np.linalg.norm(v.real), v.imag / np.linalg.norm(v.imag)

    def z_eq(g):
        return operating_point(g, p).x / S

    gamma = gamma_H
    z = z_eq(gamma) + epsilon * er
    T = 2 * np.pi / abs(lam.imag)
    orbit = Orbit(gamma, z * S, T, op.U, op.mu_0)
    h = solver.fd_gamma
    for it in range(1, 3 * solver.newton_max_iter + 1):
        op = operating_point(gamma, p)
        F, xT, M, info = shooting_residual(z, T, op.U, op.mu_0, P, solver)
        if info["status"] != 0:
            orbit.status, orbit.reason = "failed", f"integration: {info['reason']}"
            return orbit
        ze = z_eq(gamma)
        dze = (z_eq(gamma + h) - z_eq(gamma - h)) / (2 * h)
        A = np.zeros((11, 11))
        A[:9, :9] = M * S[None, :] / S[:, None] - np.eye(9)
        A[:9, 9] = rhs(xT, op.U, op.mu_0, P) / S
        A[:9, 10] = _gamma_column(z, T, gamma, p, P, solver)
        A[9, :9], A[9, 10] = ei, -ei @ dze
        A[10, :9], A[10, 10] = er, -er @ dze
        G = np.concatenate([F, [ei @ (z - ze), er @ (z - ze) - epsilon]])
        try:
            d = np.linalg.solve(A, -G)
        except np.linalg.LinAlgError:
            return Orbit(float(gamma), z * S, float(T), op.U, op.mu_0, status="failed",
                         reason="Newton (Hopf start): singular Jacobian", n_newton=it)  # fmt: skip
        # damp large gamma steps (Newton from the linear guess)
        lim = 0.02
        if abs(d[10]) > lim:
            d *= lim / abs(d[10])
        z, T, gamma = z + d[:9], T + d[9], gamma + d[10]
        if np.max(np.abs(d)) < solver.newton_tol or np.max(np.abs(G)) < solver.newton_tol:
            op = operating_point(gamma, p)
            orbit = Orbit(float(gamma), z * S, float(T), op.U, op.mu_0, n_newton=it)
            return _finalize(orbit, P, solver)
    return Orbit(float(gamma), z * S, float(T), op.U, op.mu_0, status="failed",
                 reason="Newton (Hopf start): no convergence", n_newton=it)  # fmt: skip


def amplitude_check(
    hp: HopfPoint, p: Parameters, solver, epsilon: float, mg_form: str | None = None, *, residual_tol: float
) -> dict:
    """Normal-form amplitude against a periodic orbit computed by shooting, near ``hp``.

    The orbit is :func:`cycle_near_hopf` (gamma free, amplitude ``epsilon`` in the
    scaled units of ``solver`` along the critical eigenvector); alpha = Re lambda is evaluated at
    its gamma (the equilibrium refined to ``residual_tol``, config ``analysis.stability.residual_tol``)
    and :func:`hpu.analysis.hopf.predicted_amplitude` at that alpha. The ratio predicted / computed
    peak-to-peak of s is 1 + O(alpha).

    Returns a dict with alpha, the peak-to-peak s of the prediction and of the orbit, their
    ratio, and status/reason of the orbit (nan values where it failed).
    """
    o = cycle_near_hopf(hp.gamma, p, solver, epsilon)
    if o.status != "ok":
        nan = float("nan")
        return {"alpha": nan, "s_pred": nan, "s_cycle": nan, "ratio": nan, "status": o.status, "reason": o.reason}
    alpha = critical_real_part(o.gamma, p, mg_form, residual_tol=residual_tol)[0]
    s_pred = 2 * predicted_amplitude(hp, alpha)["s"]
    return {
        "alpha": float(alpha),
        "s_pred": float(s_pred),
        "s_cycle": float(o.amplitude_s),
        "ratio": float(s_pred / o.amplitude_s),
        "status": "ok",
        "reason": "",
    }


def _unknowns(orbit: Orbit, solver: Solver) -> np.ndarray:
    return np.concatenate([orbit.x0 / solver.scale, [orbit.T, orbit.gamma]])


def branch_jacobian(orbit: Orbit, p: Parameters, solver: Solver, weight_gamma: float, P=None) -> np.ndarray:
    """The 10 x 11 Jacobian of the continuation's equations at ``orbit`` (as in :func:`continue_branch`).

    Rows: the scaled periodicity residual (9) and the phase condition at the orbit itself; columns:
    the scaled unknowns (z, T, gamma / weight_gamma). Its smallest singular value measures how well
    the branch is determined there: it vanishes at a branch point (a rank drop) and not at a fold.
    """
    P = pack(p) if P is None else P
    S = solver.scale
    xT, M, _, _ = flow_and_monodromy(orbit.x0, orbit.T, orbit.U, orbit.mu_0, P, solver.rtol, solver.atol)
    f_ref = rhs(orbit.x0, orbit.U, orbit.mu_0, P) / S
    A = np.zeros((10, 11))
    A[:9, :9] = M * S[None, :] / S[:, None] - np.eye(9)
    A[:9, 9] = rhs(xT, orbit.U, orbit.mu_0, P) / S
    A[:9, 10] = _gamma_column(orbit.x0 / S, orbit.T, orbit.gamma, p, P, solver) * weight_gamma
    A[9, :9] = f_ref / np.linalg.norm(f_ref)
    return A


def _branch_corrector(u_pred, tangent, f_ref_orbit: Orbit, p: Parameters, P, solver: Solver, W, weight_gamma: float):
    """Newton's method on the shooting residual, the phase condition against ``f_ref_orbit`` and the
    pseudo-arclength condition along ``tangent`` (unknowns (z, T, gamma) scaled by ``W``,
    ``W[10] = 1 / weight_gamma``).

    Returns (the unknowns, converged, the reason of a failure, the last Jacobian, Newton steps).
    """
    S = solver.scale
    f_ref = rhs(f_ref_orbit.x0, f_ref_orbit.U, f_ref_orbit.mu_0, P) / S
    f_ref /= np.linalg.norm(f_ref)
    z_ref = f_ref_orbit.x0 / S
    uu = u_pred.copy()
    A = None
    for k in range(solver.newton_max_iter):
        z, T, gamma = uu[:9], uu[9], uu[10] / W[10]
        op = operating_point(gamma, p)
        F, xT, M, info = shooting_residual(z, T, op.U, op.mu_0, P, solver)
        if info["status"] != 0:
            return uu, False, f"integration: {info['reason']}", A, k + 1
        A = np.zeros((11, 11))
        A[:9, :9] = M * S[None, :] / S[:, None] - np.eye(9)
        A[:9, 9] = rhs(xT, op.U, op.mu_0, P) / S
        A[:9, 10] = _gamma_column(z, T, gamma, p, P, solver) * weight_gamma
        A[9, :9] = f_ref
        A[10] = tangent
        G = np.concatenate([F, [f_ref @ (z - z_ref), tangent @ (uu - u_pred)]])
        try:
            d = np.linalg.solve(A, -G)
        except np.linalg.LinAlgError:
            return uu, False, "Newton: singular Jacobian", A, k + 1
        if not np.all(np.isfinite(d)):
            return uu, False, "Newton: non-finite step", A, k + 1
        uu = uu + d
        if np.max(np.abs(d)) < solver.newton_tol or np.max(np.abs(G)) < solver.newton_tol:
            return uu, True, "", A, k + 1
    return uu, False, f"Newton: no convergence in {solver.newton_max_iter} iterations", A, solver.newton_max_iter


def _passed_hopf_end(branch: list[Orbit]) -> bool:
    """Whether the last orbit passed through zero amplitude onto the phase-shifted copy of the branch
    (the branch turned in gamma with a growing amplitude after a small one): the Hopf end."""
    if len(branch) < 3:
        return False
    orbit, prev = branch[-1], branch[-2]
    a_max = max(o.amplitude_s for o in branch if o.status == "ok")
    turned = (prev.gamma - branch[-3].gamma) * (orbit.gamma - prev.gamma) < 0 and orbit.amplitude_s > prev.amplitude_s
    return turned and prev.amplitude_s < 0.2 * a_max and a_max > 10 * branch[1].amplitude_s


def continue_branch(
    start: Orbit,
    second: Orbit,
    p: Parameters,
    solver: Solver,
    ds: float,
    max_points: int,
    gamma_bounds: tuple[float, float],
    amplitude_stop: float,
    weight_gamma: float,
    ds_min: float | None = None,
    callback=None,
    corrector_iter: int | None = None,
    hopf_steps: bool = True,
) -> list[Orbit]:
    """Pseudo-arclength continuation of a branch of periodic orbits in gamma.

    Parameters
    ----------
    start, second : Orbit
        Two converged orbits on the branch; the secant gives the first direction.
    ds : float
        Arclength step in the scaled unknowns (z, T, gamma / weight_gamma).
    max_points : int
        Stop after this many points.
    gamma_bounds : (float, float)
        Stop when gamma leaves this interval.
    amplitude_stop : float
        Stop when the peak-to-peak of s falls below this (the branch has returned to a
        Hopf point).
    corrector_iter : int, optional
        With a value: a corrector that needs more Newton iterations than this, or that lands
        behind the last point (against the tangent), counts as failed and the step is halved,
        so that a step across a sharp fold does not jump onto another part of the branch.
    hopf_steps : bool
        Whether the step is limited to a quarter of the orbit point's distance from the
        equilibrium, so that a branch ending at a Hopf point reaches zero amplitude (True); a
        family without a Hopf end (the deadband cycles) passes False.

    Returns
    -------
    list of Orbit
        ``start``, ``second`` and every further point; a point whose corrector fails after
        step halving ends the branch and is returned with status "failed" and its reason.
    """
    P = pack(p)
    W = np.ones(11)
    W[10] = 1.0 / weight_gamma
    u_prev, u = _unknowns(start, solver) * W, _unknowns(second, solver) * W
    branch = [start, second]
    ds_min = ds / 64 if ds_min is None else ds_min
    S = solver.scale
    tangent = (u - u_prev) / np.linalg.norm(u - u_prev)
    step = ds
    f_ref_orbit = second
    while len(branch) < max_points:
        u_pred = u + step * tangent
        uu, converged, reason, A, n_iter = _branch_corrector(
            u_pred, tangent, f_ref_orbit, p, P, solver, W, weight_gamma
        )
        if converged and corrector_iter is not None and (n_iter > corrector_iter or tangent @ (uu - u) <= 0):
            converged = False
            reason = f"Newton: corrector took {n_iter} iterations or went back along the branch"
        if not converged:
            if step / 2 >= ds_min:
                step /= 2
                continue
            z, T, gamma = uu[:9], uu[9], uu[10] / W[10]
            op = operating_point(gamma, p)
            branch.append(Orbit(float(gamma), z * S, float(T), op.U, op.mu_0, status="failed", reason=reason))
            break
        # new tangent: null vector of the 10 x 11 Jacobian, oriented along the old one
        Ab = A[:10]
        Vt = np.linalg.svd(Ab)[2]
        t_new = Vt[-1]
        if t_new @ tangent < 0:
            t_new = -t_new
        z, T, gamma = uu[:9], uu[9], uu[10] / W[10]
        op = operating_point(gamma, p)
        orbit = _finalize(Orbit(float(gamma), z * S, float(T), op.U, op.mu_0, n_newton=n_iter), P, solver)
        branch.append(orbit)
        if callback is not None:
            callback(orbit)
        u, tangent = uu, t_new
        f_ref_orbit = orbit
        # near a Hopf point the branch turns vertically in (gamma, amplitude): shrink the
        # step with the distance from the equilibrium so the amplitude reaches zero
        a_dist = np.linalg.norm(z - operating_point(gamma, p).x / S) if hopf_steps else np.inf
        step = max(min(ds, step * 1.5, 0.25 * a_dist), ds_min)
        if _passed_hopf_end(branch):
            branch.pop()
            break
        if not (gamma_bounds[0] <= gamma <= gamma_bounds[1]):
            break
        if orbit.amplitude_s < amplitude_stop:
            break
    return branch


#: first steps of :func:`orbit_at_gamma` from one gamma to another: a step control of the continuation, not a
#: setting (each step is halved on failure, and the answer is the orbit shot at the target gamma to the solver's
#: tolerance, whatever the path to it)
ORBIT_SUBSTEPS = 8


def orbit_at_gamma(x0, T, gamma_from: float, gamma_to: float, p: Parameters, solver: Solver, P=None):
    """Natural-parameter continuation of an orbit from ``gamma_from`` to ``gamma_to`` in :data:`ORBIT_SUBSTEPS` steps.

    Each step is a shooting solve (:func:`newton_orbit`) started from the previous orbit; the
    step is halved (down to 1/64 of the first) when Newton fails, e.g. on the steep part of
    the branch near a Hopf point. Returns the orbit at ``gamma_to`` (or the failing one).
    """
    P = pack(p) if P is None else P
    x, T, g = np.asarray(x0, float), float(T), float(gamma_from)
    dg = (gamma_to - gamma_from) / ORBIT_SUBSTEPS
    min_dg = abs(dg) / 64
    o = None
    # 1e-14: round-off of the accumulated steps in gamma (~1), not a setting
    while abs(gamma_to - g) > 1e-14:
        step = dg if abs(dg) <= abs(gamma_to - g) else gamma_to - g
        o = newton_orbit(x, T, g + step, p, solver, P=P)
        if o.status == "ok" and o.amplitude_s > 1e-9:
            x, T, g = o.x0, o.T, o.gamma
            continue
        if abs(dg) / 2 < min_dg:
            return o
        dg /= 2
    if o is None:
        o = newton_orbit(x, T, gamma_to, p, solver, P=P)
    return o
