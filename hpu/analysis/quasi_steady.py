"""The linearisation with a quasi-steady stator (d psi_d/dt = d psi_q/dt = 0).

With the stator fluxes z as the fast states and x the others, the reduced matrix is the Schur
complement of their block, A_red = A_xx - A_xz A_zz^-1 A_zx (:func:`reduced_jacobian`). The
equilibrium is the operating equilibrium (:func:`hpu.analysis.operating.operating_point`); only
its linearisation is reduced. The reduction ``quasi_steady_omega_1`` also drops the stator's
speed voltages (d/ds of the stator rows: omega = 1 in the stator, as in ANDES's Flux0).

Two users: the ANDES cross-check (:mod:`hpu.crosscheck.andes`, the consistent model against a
phasor tool whose stator is algebraic) and the mechanism stage (:func:`quasi_steady_tables`, the
faithful model: does the window survive once the stator-flux mode is removed?). In the faithful
model the stator-flux pair is not fast (the mechanical omega_0 puts it near the swing mode), so
there the reduction is not an approximation of the model but the model without that mode.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from hpu.analysis.hopf import critical_real_part, hopf_points, sign_changes
from hpu.analysis.operating import critical_mode, operating_point, spectral_abscissa
from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.model.params import Parameters, build_parameters
from hpu.model.states import STATE_NAMES

#: the stator flux states (the fast states of the quasi-steady reduction)
STATOR = (STATE_NAMES.index("psi_d"), STATE_NAMES.index("psi_q"))
#: the reductions by name: whether the stator's speed voltages are dropped as well
REDUCTIONS = {"quasi_steady": False, "quasi_steady_omega_1": True}


def reduced_jacobian(J: np.ndarray, omega_1: bool = False) -> np.ndarray:
    """The linearisation with the stator transients removed (d psi_d/dt = d psi_q/dt = 0).

    The quasi-steady reduction J_11 - J_12 J_22^-1 J_21 with the stator fluxes as the fast
    states; ``omega_1`` also drops the speed voltages (d/ds of the stator rows, omega = 1 in the
    stator as in ANDES's Flux0). Returns the matrix over the other states (order kept).

    >>> J = np.diag(np.arange(1.0, 10.0))
    >>> np.diag(reduced_jacobian(J)).tolist()
    [1.0, 2.0, 3.0, 6.0, 7.0, 8.0, 9.0]
    """
    J = J.copy()
    if omega_1:
        J[list(STATOR), STATE_NAMES.index("s")] = 0.0
    fast = list(STATOR)
    slow = [i for i in range(J.shape[0]) if i not in fast]
    return J[np.ix_(slow, slow)] - J[np.ix_(slow, fast)] @ np.linalg.solve(J[np.ix_(fast, fast)], J[np.ix_(fast, slow)])


def reduced_modes(gamma: float, p: Parameters, reduction: str | None, *, residual_tol: float) -> dict:
    """The rightmost complex pair (``re``, ``im``) and the rightmost eigenvalue of any kind
    (``abscissa_re``, ``abscissa_im``) of the linearisation at the operating equilibrium refined to
    ``residual_tol``, reduced by ``reduction`` (a key of :data:`REDUCTIONS`; None: the full matrix).
    nan where there is no operating equilibrium."""
    op = operating_point(gamma, p, residual_tol=residual_tol)
    row = {"model": reduction or "full", "gamma": gamma}
    if op.status != "ok":
        return row | dict.fromkeys(("re", "im", "freq_Hz", "abscissa_re", "abscissa_im"), float("nan"))
    J = op.jacobian()
    ev = np.linalg.eigvals(J if reduction is None else reduced_jacobian(J, REDUCTIONS[reduction]))
    lam, top = critical_mode(ev).eigenvalue, ev[spectral_abscissa(ev)]
    return row | {"re": lam.real, "im": lam.imag, "freq_Hz": lam.imag / (2 * np.pi),
                  "abscissa_re": top.real, "abscissa_im": top.imag}  # fmt: skip


def reduced_hopf_points(p: Parameters, scan: list[dict], xtol: float, *, residual_tol: float) -> list[dict]:
    """The Hopf points of one reduced linearisation: each sign change of the real part of its rightmost
    complex pair between neighbours of ``scan`` (rows of :func:`reduced_modes`, one reduction,
    increasing gamma), solved by Brent's method to ``xtol`` in gamma."""
    g = np.array([r["gamma"] for r in scan])
    re = np.array([r["re"] for r in scan])
    reduction = scan[0]["model"]
    out = []
    for i in sign_changes(re):
        gc = brentq(
            lambda x: reduced_modes(x, p, reduction, residual_tol=residual_tol)["re"], g[i], g[i + 1], xtol=xtol
        )
        r = reduced_modes(float(gc), p, reduction, residual_tol=residual_tol)
        out.append({"model": reduction, "gamma": float(gc), "freq_Hz": r["freq_Hz"], "direction": "gain" if re[i] < 0 else "loss"})  # fmt: skip
    return out


def quasi_steady_tables(config: dict) -> dict[str, list[dict]]:
    """The faithful model at the configured governor, full and with each reduction of :data:`REDUCTIONS`.

    ``hopf``: the Hopf points, the full model's from :func:`hpu.analysis.hopf.hopf_points` (the one
    Hopf search), the reduced ones from :func:`reduced_hopf_points`, on the Hopf grid
    ``analysis.stability.hopf.gamma_grid`` to ``analysis.stability.hopf.xtol``. ``scan``: the
    critical pair and the rightmost eigenvalue (:func:`reduced_modes`) on that grid and at the full
    model's Hopf points (the window's ends), rows by model and increasing gamma.
    """
    st = config["analysis"]["stability"]
    h, tol = st["hopf"], st["residual_tol"]
    p = build_parameters(apply_overrides(config, {"model.variant": "faithful"}))
    grid = gamma_grid(h["gamma_grid"])
    full = hopf_points(p, grid, h["xtol"], residual_tol=tol)
    scan, hopf = [], []
    for reduction in (None, *REDUCTIONS):
        rows = [reduced_modes(float(g), p, reduction, residual_tol=tol) for g in grid]
        if reduction is None:
            re = np.array([r["re"] for r in rows])
            hopf += [{"model": "full", "gamma": g, "freq_Hz": critical_real_part(g, p, residual_tol=tol)[1] / (2 * np.pi),
                      "direction": "gain" if re[np.searchsorted(grid, g) - 1] < 0 else "loss"} for g in full]  # fmt: skip
        else:
            hopf += reduced_hopf_points(p, rows, h["xtol"], residual_tol=tol)
        ends = [reduced_modes(g, p, reduction, residual_tol=tol) for g in full]
        scan += sorted(rows + ends, key=lambda r: r["gamma"])
    return {"scan": scan, "hopf": hopf}
