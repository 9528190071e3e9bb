"""The Hopf boundary as a continued curve in two parameters.

Pseudo-arclength continuation of the extended (standard) Hopf system, Kuznetsov,
*Elements of Applied Bifurcation Theory* (3rd ed., 2004), Sec. 10.2.2, in the unknowns
u = (z, v_re, v_im, omega, gamma, a), with a = T_c or sigma:

    f(x, gamma, a) = 0                      (9 equations: the equilibrium, x = sc * z)
    J v_re + omega v_im = 0                 (9: J v = i omega v, v = v_re + i v_im)
    J v_im - omega v_re = 0                 (9)
    Re <w, v> = 1,  Im <w, v> = 0           (2: normalisation and phase, w = the previous v / <v, v>)

29 equations in 30 unknowns: a curve. J is the complex-step Jacobian of
:func:`hpu.model.equations.rhs` in the scaled coordinates z = x / sc (sc = max(|x0|, 1) at
the start; the eigenvalues do not change). mu_0 follows gamma through the balance
equation (:func:`hpu.analysis.balance.solve_balance`); the equilibrium does not depend on
sigma and T_c, but it is an unknown of the system all the same. Each step is an Euler
predictor along the tangent (the null vector of the 29 x 30 Jacobian) and Newton
correction on the hyperplane orthogonal to it, with step-size control. Both Hopf points of
a reading at the nominal a lie on one branch, which turns through the fold of the curve
in a (largest T_c, smallest sigma). Along the branch the first Lyapunov coefficient l1
(:func:`hpu.analysis.hopf.first_lyapunov`) is evaluated; its sign changes are generalized
Hopf (Bautin) points; where another eigenvalue crosses the imaginary axis (:func:`second_pair`), a
double-Hopf or zero-Hopf point. Events (these, the folds, the nominal a) are refined by
bisection along the chord between two branch points, each trial point corrected onto the curve.

The extended system and its Jacobian are one compiled function
(:func:`hpu.analysis.hopf_system.extended_system`, numba, like the model's right-hand side): the equilibrium rows' Jacobian is the model's complex-step
Jacobian, the rows J v are complex-step directional derivatives, and their derivatives in (z,
gamma, a) five-point differences of those (about 1e-11 relative; the forward differences of the
whole residual in Python that it replaces were good to about 1e-6). The tangent is the solution
of the bordered system [D; t_previous] t = e (Allgower & Georg 2003, Sec. 2.1).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hpu.analysis.hopf import find_hopf_points, first_lyapunov
from hpu.analysis.hopf_system import HopfSystem, N
from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.model.equations import jacobian
from hpu.model.params import Parameters, build_parameters

#: the stop of a branch whose equilibrium reaches a stroke limit of the guide vanes (a boundary-equilibrium
#: bifurcation of the piecewise-smooth model: di Bernardo et al., *Piecewise-smooth Dynamical Systems*, 2008, Ch. 5)
BOUNDARY_STOP = "boundary equilibrium"


def tangent(D: np.ndarray, previous: np.ndarray | None = None) -> np.ndarray:
    """The unit null vector of the 29 x 30 Jacobian, oriented along ``previous``.

    With ``previous``: the solution of the bordered system [D; previous] t = (0, ..., 0, 1), normalised
    (Allgower & Georg, *Introduction to Numerical Continuation Methods*, 2003, Sec. 2.1: the same
    null vector, with previous . t > 0); without it, or where that system is singular, the last right
    singular vector of D.
    """
    if previous is not None:
        rhs_ = np.zeros(D.shape[1])
        rhs_[-1] = 1.0
        try:
            t = np.linalg.solve(np.vstack([D, previous]), rhs_)
        except np.linalg.LinAlgError:
            t = None
        if t is not None and np.all(np.isfinite(t)):
            return t / np.linalg.norm(t)
    t = np.linalg.svd(D)[2][-1]
    if previous is not None and t @ previous < 0:
        t = -t
    return t


def correct(sys: HopfSystem, u_pred, t, tol: float, max_iter: int):
    """Newton on the system plus the hyperplane t . (u - u_pred) = 0; (u, iterations) or (None, n).

    Converged when the max-norm of the step is below ``tol`` max(1, |u|_inf) (scaled unknowns) within
    ``max_iter`` steps (config ``analysis.codim2.newton_tol``, ``newton_max_iter``)."""
    u = u_pred.copy()
    for it in range(1, max_iter + 1):
        res, D = sys.evaluate(u)
        r = np.concatenate([res, [t @ (u - u_pred)]])
        A = np.vstack([D, t])
        if not (np.all(np.isfinite(A)) and np.all(np.isfinite(r))):
            return None, it
        try:
            du = np.linalg.solve(A, -r)
        except np.linalg.LinAlgError:
            return None, it
        u = u + du
        if np.max(np.abs(du)) < tol * max(1.0, np.max(np.abs(u))):
            return u, it
    return None, max_iter


@dataclass(frozen=True)
class Codim2Settings:
    """Step control and bounds of the continuation (config ``analysis.codim2``), its corrector's and
    event bisection's tolerances, and the Brent tolerance of the starting Hopf points
    (``analysis.stability.hopf.xtol``)."""

    ds: float
    ds_min: float
    ds_max: float
    max_points: int
    gamma_bounds: tuple
    a_bounds: tuple
    xtol: float
    newton_tol: float  # the corrector (:func:`correct`): relative max-norm of its last step
    newton_max_iter: int
    delta: float  # the extended system's second-derivative step (:class:`HopfSystem`, ``analysis.codim2.delta``)
    event_tol: float  # the event bisection (:func:`refine_event`): length of the bracket on the chord
    event_max_iter: int
    residual_tol: float  # the refined equilibria of the starting Hopf points (``analysis.stability.residual_tol``)
    h_transversal: float  # the step in gamma of the starting Hopf points' d Re / d gamma (``analysis.stability.hopf``)
    h_forms: float  # the step of the forms B, C of l1 along the curve (:func:`lyapunov`, ``analysis.stability.hopf.h_forms``)
    same_event: (
        float  # two events of one kind closer than this in |gamma| + |a| are one (``analysis.codim2.same_event``)
    )

    @classmethod
    def from_config(cls, config: dict, parameter: str) -> "Codim2Settings":
        """The settings of the curve in (gamma, ``parameter``) from the full ``config``."""
        a = config["analysis"]["codim2"]
        return cls(ds=a["ds"], ds_min=a["ds_min"], ds_max=a["ds_max"], max_points=a["max_points"],
                   gamma_bounds=tuple(a["gamma_bounds"]), a_bounds=tuple(a["bounds"][parameter]),
                   xtol=config["analysis"]["stability"]["hopf"]["xtol"], newton_tol=a["newton_tol"],
                   newton_max_iter=a["newton_max_iter"], delta=a["delta"], event_tol=a["event_tol"],
                   event_max_iter=a["event_max_iter"],
                   residual_tol=config["analysis"]["stability"]["residual_tol"],
                   h_transversal=config["analysis"]["stability"]["hopf"]["h_transversal"],
                   h_forms=config["analysis"]["stability"]["hopf"]["h_forms"], same_event=a["same_event"])  # fmt: skip


def start_point(
    p: Parameters, parameter: str, gamma_grid, s: Codim2Settings, mg_form: str | None = None, index: int = 0, hps=None
):
    """The Hopf points of ``p`` on ``gamma_grid`` (Brent to ``s.xtol``, or ``hps``) and the extended
    system started at the ``index``-th (corrected onto the curve to ``s.newton_tol``)."""
    hps = (
        find_hopf_points(
            p,
            gamma_grid,
            xtol=s.xtol,
            mg_form=mg_form,
            h_transversal=s.h_transversal,
            h_forms=s.h_forms,
            residual_tol=s.residual_tol,
        )  # fmt: skip
        if hps is None
        else hps
    )
    if len(hps) <= index:
        return hps, None, None
    hp = hps[index]
    sc = np.maximum(np.abs(hp.x0), 1.0)
    sys = HopfSystem(p, parameter, sc, mg_form, delta=s.delta, residual_tol=s.residual_tol)
    P, U, mu_0 = sys._at(hp.gamma, getattr(p, parameter))
    Jz = jacobian(hp.x0, U, mu_0, P) * sc[None, :] / sc[:, None]
    lam, V = np.linalg.eig(Jz)
    i = int(np.argmin(np.abs(lam - 1j * hp.omega)))
    v = V[:, i] / np.linalg.norm(V[:, i])
    u = np.concatenate([hp.x0 / sc, v.real, v.imag, [lam[i].imag, hp.gamma, getattr(p, parameter)]])
    sys.set_phase(u)
    u, _ = correct(sys, u, np.eye(3 * N + 3)[3 * N + 2], s.newton_tol, s.newton_max_iter)  # a fixed: on the curve
    return hps, sys, u


def _inside(u, s: Codim2Settings) -> bool:
    g, a = u[3 * N + 1], u[3 * N + 2]
    return s.gamma_bounds[0] <= g <= s.gamma_bounds[1] and s.a_bounds[0] <= a <= s.a_bounds[1] and u[3 * N] > 0


def continue_direction(sys: HopfSystem, u0, t0, s: Codim2Settings) -> tuple[list, str]:
    """Points (u, tangent) from u0 along t0 until a bound, a failure or ``max_points``; and why it stopped."""
    pts = [(u0, t0)]
    u, t, ds = u0, t0, s.ds
    while len(pts) < s.max_points:
        sys.set_phase(u)
        limit = sys.stroke_limit_ahead(u[3 * N + 1], u[3 * N + 1] + ds * t[3 * N + 1])
        if limit is not None and s.gamma_bounds[0] <= limit[0] <= s.gamma_bounds[1]:
            u_b = sys.boundary_point(u, t, limit[0])
            if u_b is not None:
                pts.append((u_b, t))
                return pts, f"{BOUNDARY_STOP} ({limit[1]})"
        u_new, it = correct(sys, u + ds * t, t, s.newton_tol, s.newton_max_iter)
        if u_new is None:
            ds /= 2
            if ds < s.ds_min:
                return pts, f"Newton failed at ds < {s.ds_min:g}"
            continue
        t_new = tangent(sys.jac(u_new), t)
        if t_new @ t < 0.9:  # too sharp a turn: smaller step
            ds /= 2
            if ds < s.ds_min:
                return pts, "tangent turns at ds_min"
            continue
        u, t = u_new, t_new
        pts.append((u, t))
        if not _inside(u, s):
            return pts, "bound"
        ds = min(ds * (1.5 if it <= 3 else 1.0), s.ds_max)
    return pts, "max_points"


def refine_event(sys: HopfSystem, ua, ub, event, s: Codim2Settings):
    """The point between two branch points where ``event(u)`` changes sign, by bisection on the chord
    until the bracket is shorter than ``s.event_tol`` (scaled unknowns) or ``s.event_max_iter`` halvings;
    each midpoint corrected onto the curve (:func:`correct`, ``s.newton_tol``)."""
    fa = event(ua)
    chord = ub - ua
    t = chord / np.linalg.norm(chord)
    lo, hi, u_mid = 0.0, 1.0, ua
    for _ in range(s.event_max_iter):
        mid = 0.5 * (lo + hi)
        sys.set_phase(ua)
        u_mid, _ = correct(sys, ua + mid * chord, t, s.newton_tol, s.newton_max_iter)
        if u_mid is None:
            return None
        fm = event(u_mid)
        if np.sign(fm) == np.sign(fa):
            lo, fa = mid, fm
        else:
            hi = mid
        if (hi - lo) * np.linalg.norm(chord) < s.event_tol:
            break
    return u_mid


def second_pair(sys: HopfSystem, u) -> tuple[float, float]:
    """(Re, |Im|) of the rightmost eigenvalue at a curve point other than the curve's pair +- i omega.

    Where its real part changes sign along the curve, a second pair (Im > 0: a double-Hopf point) or a real
    eigenvalue (Im = 0: a zero-Hopf point) crosses the imaginary axis (Kuznetsov 2004, Sec. 8.5-8.6): on one
    side of it the equilibrium is already unstable through that eigenvalue, and the curve there is no longer a
    boundary of stability.
    """
    x, U, mu_0, P = sys.state(u)
    lam = np.linalg.eigvals(jacobian(x, U, mu_0, P))
    om = u[3 * N]
    keep = np.ones(len(lam), bool)
    keep[int(np.argmin(np.abs(lam - 1j * om)))] = False
    keep[int(np.argmin(np.abs(lam + 1j * om)))] = False
    rest = lam[keep]
    j = int(np.argmax(rest.real))
    return float(rest[j].real), float(abs(rest[j].imag))


def lyapunov(sys: HopfSystem, u, h: float) -> float:
    """The first Lyapunov coefficient l1 at a point ``u`` of the curve (:func:`hpu.analysis.hopf.first_lyapunov`,
    central differences of step ``h`` in scaled coordinates: config ``analysis.stability.hopf.h_forms``)."""
    x, U, mu_0, P = sys.state(u)
    return first_lyapunov(x, U, mu_0, P, h=h)[0]


@dataclass
class HopfCurve:
    """A continued Hopf curve: points ordered by arclength, events, the start's Hopf points."""

    parameter: str
    nominal: float
    points: list  # dict rows: s, gamma, a, omega, l1, kind ("point")
    events: list  # dict rows: kind (fold, bautin, nominal, double_hopf, zero_hopf, boundary), gamma, a, omega, l1,
    # and re_2, omega_2: the rightmost other eigenvalue (second_pair)
    hopf_points: list  # (gamma, omega) of find_hopf_points at the nominal a
    stop: tuple[str, str]  # why each end stopped
    system: HopfSystem | None = None  # the extended system and the branch's unknowns (for cross-checks)
    us: list = field(default_factory=list)
    settings: Codim2Settings | None = None  # the continuation's settings (the corrector of gamma_at, a_at)

    def gamma_at(self, a: float, gamma_hint: float) -> float:
        """The Hopf gamma of this branch at parameter value ``a`` nearest ``gamma_hint`` (the curve is
        double-valued in ``a``): Newton with ``a`` fixed, from the chord of the bracketing branch points."""
        return self._solve_at(3 * N + 2, a, 3 * N + 1, gamma_hint)

    def a_at(self, gamma: float, a_hint: float) -> float:
        """The parameter value of this branch at ``gamma`` nearest ``a_hint`` (Newton with gamma fixed)."""
        return self._solve_at(3 * N + 1, gamma, 3 * N + 2, a_hint)

    def _solve_at(self, k: int, value: float, other: int, hint: float, n_try: int = 3) -> float:
        """Newton from the ``n_try`` chords bracketing ``value`` nearest ``hint``; the converged value nearest it."""
        cands = []
        for ua, ub in zip(self.us[:-1], self.us[1:], strict=True):
            da, db = ua[k] - value, ub[k] - value
            if da * db <= 0 and da != db:
                cands.append((ua + (ub - ua) * (da / (da - db)), ua))
        cands.sort(key=lambda c: abs(c[0][other] - hint))
        best = float("nan")
        for u, ua in cands[:n_try]:
            self.system.set_phase(ua)
            v, _ = correct(
                self.system, u, np.eye(3 * N + 3)[k], self.settings.newton_tol, self.settings.newton_max_iter
            )
            if v is not None and not abs(best - hint) <= abs(v[other] - hint):
                best = float(v[other])
        return best


def hopf_curve(
    p: Parameters,
    parameter: str,
    gamma_grid,
    settings: Codim2Settings,
    mg_form: str | None = None,
    index: int = 0,
    hps=None,
) -> HopfCurve | None:
    """The Hopf curve through the ``index``-th Hopf point of ``p`` in (gamma, ``parameter``); None if there is none."""
    s = settings
    nominal = float(getattr(p, parameter))
    hps, sys, u0 = start_point(p, parameter, gamma_grid, s, mg_form, index, hps)
    if sys is None or u0 is None:
        return None
    t0 = tangent(sys.jac(u0))
    fwd, stop_f = continue_direction(sys, u0, t0, s)
    bwd, stop_b = continue_direction(sys, u0, -t0, s)
    branch = [(u, -t) for u, t in bwd[::-1]] + fwd[1:]
    us = [u for u, _ in branch]
    ga = np.array([[u[3 * N + 1], u[3 * N + 2]] for u in us])
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(ga, axis=0), axis=1))])
    ends = {0: stop_b, len(us) - 1: stop_f}  # a branch end on a stroke limit: l1 is not defined (not smooth)
    l1 = np.array([np.nan if ends.get(i, "").startswith(BOUNDARY_STOP) else lyapunov(sys, u, s.h_forms)
                   for i, u in enumerate(us)])  # fmt: skip
    points = [
        {"s": arc[i], "gamma": ga[i, 0], "a": ga[i, 1], "omega": us[i][3 * N], "l1": l1[i]} for i in range(len(us))
    ]
    events = []
    dadt = np.array([t[3 * N + 2] for _, t in branch])
    other = np.array([np.nan if ends.get(i, "").startswith(BOUNDARY_STOP) else second_pair(sys, u)[0]
                      for i, u in enumerate(us)])  # fmt: skip
    checks = {
        "fold": (dadt, lambda i: lambda v: tangent(sys.jac(v), branch[i][1])[3 * N + 2]),
        "double_hopf": (other, lambda i: lambda v: second_pair(sys, v)[0]),
        "bautin": (l1, lambda i: lambda v: lyapunov(sys, v, s.h_forms)),
        "nominal": (ga[:, 1] - nominal, lambda i: lambda v: v[3 * N + 2] - nominal),
    }
    for kind, (values, event) in checks.items():
        for i in range(len(us) - 1):
            if np.isfinite(values[i] * values[i + 1]) and np.sign(values[i]) != np.sign(values[i + 1]):
                u = refine_event(sys, us[i], us[i + 1], event(i), s)
                if u is None:
                    continue
                re_2, om_2 = second_pair(sys, u)
                row = {"kind": kind, "s": arc[i], "gamma": u[3 * N + 1], "a": u[3 * N + 2], "omega": u[3 * N],
                       "l1": lyapunov(sys, u, s.h_forms), "re_2": re_2, "omega_2": om_2}  # fmt: skip
                if kind == "double_hopf" and om_2 == 0.0:
                    row["kind"] = "zero_hopf"
                events.append(row)
    for i, stop in ends.items():
        if stop.startswith(BOUNDARY_STOP):
            u = us[i]
            re_2, om_2 = second_pair(sys, u)
            events.append({"kind": "boundary", "s": arc[i], "gamma": u[3 * N + 1], "a": u[3 * N + 2],
                           "omega": u[3 * N], "l1": float("nan"), "re_2": re_2, "omega_2": om_2})  # fmt: skip
    events = _dedupe(events, s.same_event)
    return HopfCurve(
        parameter, nominal, points, events, [(h.gamma, h.omega) for h in hps], (stop_b, stop_f), sys, us, s
    )


def _dedupe(events: list, tol: float) -> list:
    out = []
    for e in events:
        if not any(o["kind"] == e["kind"] and abs(o["gamma"] - e["gamma"]) + abs(o["a"] - e["a"]) < tol for o in out):
            out.append(e)
    return out


def codim2_tables(config: dict) -> dict[str, list[dict]]:
    """The Hopf curves of ``analysis.codim2``: every reading, both parameters.

    Returns ``curves`` (one row per branch point, ordered by arclength ``s``) and ``events``
    (the folds, the Bautin, double-Hopf and zero-Hopf points, the crossings of the nominal value and
    a branch end on a stroke limit (``boundary``), each with the rightmost other eigenvalue
    (``re_2``, ``omega_2``) and the Hopf point of :func:`hpu.analysis.hopf.find_hopf_points`
    nearest in gamma for comparison).
    """
    ana = config["analysis"]["codim2"]
    g, same_hopf = ana["gamma_grid"], ana["same_hopf"]
    gammas = gamma_grid(g)
    hs = config["analysis"]["stability"]["hopf"]
    xtol = hs["xtol"]
    out: dict[str, list[dict]] = {"curves": [], "events": []}
    for reading, overrides in ana["readings"].items():
        p = build_parameters(apply_overrides(config, overrides))
        hps_reading = find_hopf_points(p, gammas, xtol=xtol, mg_form=p.mg_form,  # the same for every parameter
                                       h_transversal=hs["h_transversal"], h_forms=hs["h_forms"],
                                       residual_tol=config["analysis"]["stability"]["residual_tol"])  # fmt: skip
        for parameter in ana["parameters"]:
            s = Codim2Settings.from_config(config, parameter)
            tag = {"reading": reading, "parameter": parameter}
            covered: list[float] = []  # gammas of the nominal Hopf points already on a branch
            hps = hps_reading
            branch = 0
            for index, h in enumerate(hps):
                if any(abs(h.gamma - g0) < same_hopf for g0 in covered):
                    continue
                c = hopf_curve(p, parameter, gammas, s, p.mg_form, index, hps)
                hp = np.array(c.hopf_points)
                out["curves"] += [tag | {"branch": branch} | r for r in c.points]
                for e in c.events:
                    near = hp[np.argmin(np.abs(hp[:, 0] - e["gamma"]))]
                    covered += [e["gamma"]] if e["kind"] == "nominal" else []
                    out["events"].append(tag | {"branch": branch} | e | {"nominal": c.nominal,
                                         "hopf_gamma_grid": near[0], "d_grid": abs(e["gamma"] - near[0]), "n_hopf_grid": len(hp),
                                         "stop_start": c.stop[0], "stop_end": c.stop[1], "status": "ok"})  # fmt: skip
                branch += 1
            if not hps:
                out["events"].append(tag | {"kind": "no_hopf_point", "status": "no Hopf point on the gamma grid"})
    return out
