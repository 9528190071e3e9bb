"""Continuation in gamma with AUTO-07p: equilibria with Hopf detection, cycles with Floquet multipliers.

Also the amplitude table of AUTO's user points and its comparison with hpu's amplitude table
at the same gammas (:func:`compare_amplitude`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from hpu.analysis.operating import operating_point
from hpu.crosscheck.auto07p.equations import operating_equilibrium
from hpu.crosscheck.auto07p.parsing import Solution
from hpu.crosscheck.auto07p.tool import AutoModel, AutoRun, run

#: AUTO-07p constants shared by both runs (Sec. 10 of the AUTO manual); JAC=1: exact Jacobian.
#: NDIM is set by :func:`hpu.crosscheck.auto07p.tool.run` from the model (``Parameters.n_states``)
BASE_CONSTANTS = dict(
    ILP=0, ISW=1, IPLT=0, NBC=0, NINT=0, NPR=0, MXBF=0, IID=2, ITMX=20, ITNW=7, NWTN=3,
    JAC=1, NPAR=11, IADS=1,
)  # fmt: skip


@dataclass(frozen=True)
class AutoSettings:
    """Discretisation, tolerances and limits of the AUTO-07p runs (config ``analysis.auto07p``)."""

    gamma_min: float
    gamma_max: float
    ntst: int
    ncol: int
    eps: float  # EPSL = EPSU
    epss: float
    ds_equilibria: float
    ds_cycles: float
    dsmax_cycles: float
    nmx_cycles: int
    ds_min: float  # DSMIN of both runs
    nmx_equilibria: int  # step limit of the equilibrium run
    stop_margin: float  # the cycle run stops this fraction of the Hopf-to-Hopf distance before the other Hopf point
    start_margin: float  # ... and its window reaches this far in gamma beyond the Hopf point it starts from
    ptp_refine: int  # points per mesh interval at which the amplitudes' collocation polynomials are evaluated

    @classmethod
    def from_config(cls, section: dict, **window: float) -> "AutoSettings":
        """The settings from config ``analysis.auto07p`` (its AUTO keys; the others are not read).

        ``window`` (``gamma_min``, ``gamma_max``) replaces the section's continuation window.
        """
        unknown = set(window) - {"gamma_min", "gamma_max"}
        if unknown:
            raise ValueError(f"AutoSettings.from_config: unknown window key(s) {sorted(unknown)}")
        return cls(**({k: section[k] for k in cls.__dataclass_fields__ if k not in window} | window))


def continue_equilibria(am: AutoModel, s: AutoSettings) -> tuple[AutoRun, pd.DataFrame]:
    """Continue the operating equilibrium from gamma_start down to ``s.gamma_min`` (IPS=1), Hopf detection on.

    Returns the run and a table of Hopf points: gamma, omega (= 2 pi / PAR(11)), label.
    The equations file uses the unsaturated branch of the balance equation; raises
    :class:`AutoError` if mu_0 saturates anywhere in [gamma_min, gamma_max].
    """
    for g in np.linspace(s.gamma_min, s.gamma_max, 201):
        operating_equilibrium(am.p, float(g))  # raises where the balance saturates
    rl1 = s.gamma_max + 1e-9  # a round-off guard (the run starts at gamma_max, which must lie inside), not a setting
    c = dict(BASE_CONSTANTS, IPS=1, IRS=0, ICP=[1], NTST=s.ntst, NCOL=s.ncol, IAD=3, ISP=1, NMX=s.nmx_equilibria,
             EPSL=s.eps, EPSU=s.eps, EPSS=s.epss, DS=-abs(s.ds_equilibria), DSMIN=s.ds_min, DSMAX=abs(s.ds_equilibria),
             RL0=s.gamma_min, RL1=rl1)  # fmt: skip
    r = run(am, c)
    hopf = [
        {"gamma": sol.par[0], "omega": 2 * np.pi / sol.par[10], "label": sol.label}
        for sol in r.solutions
        if sol.type == "HB"
    ]
    return r, pd.DataFrame(hopf, columns=["gamma", "omega", "label"])


def collocation_peak_to_peak(sol: Solution, scale: np.ndarray, component: int, refine: int) -> float:
    """max - min over the period of component ``component`` of x - x_eq (= c y), on the collocation polynomials.

    AUTO stores NCOL+1 equally spaced points per mesh interval; the degree-NCOL polynomial
    through them is evaluated at ``refine`` points per interval (config ``analysis.auto07p.ptp_refine``).
    """
    v = sol.y[:, component] * scale[component]
    k = sol.ncol
    s_loc = np.linspace(0.0, 1.0, refine)
    segs = np.stack([v[j * k : j * k + k + 1] for j in range(sol.ntst)], axis=1)  # one column per interval
    coef = np.polyfit(np.linspace(0.0, 1.0, k + 1), segs, k)  # all intervals in one least-squares solve
    vals = np.zeros((refine, sol.ntst))
    for c in coef:  # Horner, as numpy.polyval, on every interval at once
        vals = vals * s_loc[:, None] + c
    return float(vals.max() - vals.min())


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


AMPLITUDE_COLUMNS = ("gamma", "period", "amplitude_s", "amplitude_theta", "max_abs_floquet", "stable")


def continue_cycles(
    am: AutoModel, eq_run: AutoRun, hopf_label: int, s: AutoSettings, gammas=(), gamma_stop: float | None = None
) -> tuple[AutoRun, pd.DataFrame]:
    """Continue the periodic orbits from the Hopf point ``hopf_label`` (IPS=2, ICP=[gamma, period]).

    The run stops where gamma reaches ``gamma_stop`` (the other Hopf point, where the family
    shrinks back onto the equilibrium; a window boundary RL0/RL1 ``s.stop_margin`` of the Hopf-to-Hopf
    distance inside it: near a Hopf point gamma - gamma_H ~ amplitude^2, so AUTO may step over a
    narrower window; on the other side ``s.start_margin`` beyond the start), at the
    first branch point, or after ``s.nmx_cycles`` steps.
    ``gammas`` are written as user points (UZR) so that results can be compared at
    exactly those gammas. Returns the run and the amplitude table (columns
    :data:`AMPLITUDE_COLUMNS`, plus label, point, governor margins and status).
    """
    uzr = {1: [float(g) for g in gammas]} if len(gammas) else {}
    start = next(sol.par[0] for sol in eq_run.solutions if sol.label == hopf_label)
    rl0, rl1 = s.gamma_min, s.gamma_max
    if gamma_stop is not None:
        inside = s.stop_margin * abs(start - gamma_stop) * np.sign(start - gamma_stop)
        out = s.start_margin
        rl0, rl1 = (gamma_stop + inside, start + out) if gamma_stop < start else (start - out, gamma_stop + inside)
    c = dict(BASE_CONSTANTS, IPS=2, IRS=int(hopf_label), ICP=[1, 11], NTST=s.ntst, NCOL=s.ncol, IAD=3, ISP=2,
             NMX=s.nmx_cycles, EPSL=s.eps, EPSU=s.eps, EPSS=s.epss, DS=s.ds_cycles, DSMIN=s.ds_min,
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
            "amplitude_s": collocation_peak_to_peak(sol, am.scaling.c, 1, s.ptp_refine),
            "amplitude_theta": collocation_peak_to_peak(sol, am.scaling.c, 0, s.ptp_refine),
            "max_abs_floquet": nontrivial_floquet(mult) if mult is not None else np.nan,
            "stable": bool(stable.get(key, False)),
            "label": sol.label,
            "point": sol.point,
            **governor_margin(sol, am),
        }
        row["status"] = "ok" if mult is not None else "no Floquet multipliers in fort.9"
        rows.append(row)
    end = r.branch["type"].iloc[-1] if len(r.branch) else "no points"
    for g in uzr.get(1, []):  # 1e-9: round-off of the gamma AUTO writes back for a user point
        if not any(abs(row["gamma"] - g) <= 1e-9 * max(1.0, abs(g)) for row in rows):
            rows.append({"gamma": g, "status": f"AUTO wrote no solution at this gamma (the branch ended with {end!r})"})
    return r, pd.DataFrame(rows, columns=[*AMPLITUDE_COLUMNS, "label", "point", "eta_over_limit",
                                          "mu_minus_mu_min", "mu_max_minus_mu", "status"])  # fmt: skip


def compare_amplitude(hpu_table: pd.DataFrame, auto_table: pd.DataFrame, gamma_tol: float) -> pd.DataFrame:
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
