"""Figures of the transients (paper §9): the states of each phase of the scenario A -> B -> C (paper
Figs. 12, 14, 16) with a zoom on the waveform, their 2-D projections with the computed equilibrium
(Figs. 13, 15, 17), the scenario from the operating equilibrium, and a portrait of the limit cycle
at point B. Sized for the width at which the report includes them (hpu.report.plots.figure)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hpu.model.states import STATE_NAMES, STATE_TEX
from hpu.report.plots import figure

#: units of the states on the axes: the fluxes are in the model's mixed units, not p.u.
STATE_UNITS_TEX = {
    "theta_D": "rad",
    "s": "",
    "Q": r"m$^3$/s",
    "psi_d": "model units",
    "psi_q": "model units",
    "psi_r": "model units",
    "psi_rd": "model units",
    "psi_rq": "model units",
    "mu_D": "",
}
ZOOM_S = 2.0  # length of the zoom window [s]: about five periods of the 2.4 Hz mode


def _label(name: str) -> str:
    tex = dict(zip(STATE_NAMES, STATE_TEX, strict=True))[name]
    unit = STATE_UNITS_TEX[name]
    return f"${tex}$" + (f" [{unit}]" if unit else "")


def _zoom(ax, t, y, t0: float, t1: float) -> None:
    """An inset with the waveform on [t0, t1] (the full run is a solid band at print size)."""
    sel = (t >= t0) & (t <= t1)
    if sel.sum() < 3:
        return
    # the data keep the lower 55 % of the axes, the inset the upper 40 %: no overlap
    lo, hi = float(np.min(y)), float(np.max(y))
    span = (hi - lo) or max(abs(hi), 1e-12)
    ax.set_ylim(lo - 0.02 * span, lo + span / 0.55)
    ins = ax.inset_axes([0.40, 0.60, 0.57, 0.37])
    ins.plot(t[sel] - t0, y[sel], lw=0.6, color="C1")
    ins.tick_params(labelsize=7.5, length=2, pad=1)
    ins.set_xticks([0, t1 - t0])
    ins.set_xticklabels([f"{t0:g} s", f"+{t1 - t0:g}"])
    ins.yaxis.set_visible(False)


def states_figure(d: pd.DataFrame, title: str, width: float = 0.9):
    """The nine states against time for one phase, each with a zoom on the first seconds of the phase."""
    fig, axes = figure(width=width, height=4.3, nrows=3, ncols=3, sharex=True)
    t = d["t"].to_numpy()
    t0 = float(t[0])
    for ax, name in zip(axes.ravel(), STATE_NAMES, strict=True):
        y = d[name].to_numpy()
        ax.plot(t, y, lw=0.5)
        ax.set_ylabel(_label(name), labelpad=1)
        ax.yaxis.get_offset_text().set_fontsize(7.5)
        ax.tick_params(labelsize=7.5)
        _zoom(ax, t, y, t0, t0 + ZOOM_S)
    for ax in axes[-1]:
        ax.set_xlabel("$t$ [s]")
    fig.suptitle(title + f" (insets: the first {ZOOM_S:g} s)", fontsize=8)
    fig.tight_layout(pad=0.3, h_pad=0.4, w_pad=0.3, rect=(0, 0, 1, 0.97))
    return fig


def projection_figure(d: pd.DataFrame, title: str, theta_D_eq: float | None, width: float = 0.32):
    """The phase's trajectory projected onto (theta_D, s), with the equilibrium it settles on
    (computed, s = 0) marked."""
    fig, ax = figure(width=width, height=2.3)
    ax.plot(d["theta_D"], d["s"], lw=0.4)
    ax.plot(d["theta_D"].iloc[0], d["s"].iloc[0], "o", mfc="none", color="k", ms=4, label="start")
    if theta_D_eq is not None and np.isfinite(theta_D_eq):
        # the same equilibrium on the winding of theta_D where the trajectory ends (pole slips add 2 pi)
        theta_D_eq += 2 * np.pi * np.round((float(d["theta_D"].iloc[-1]) - theta_D_eq) / (2 * np.pi))
        ax.plot([theta_D_eq], [0.0], "x", color="C3", ms=7, mew=1.5, label="equilibrium")
    ax.set_xlabel(r"$\theta_\Delta$ [rad]")
    ax.set_ylabel("$s$", labelpad=1)
    ax.set_title(title, fontsize=7.5)
    ax.tick_params(labelsize=7.5)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.3), ncol=2, fontsize=7.5, handlelength=1)  # off the data
    return fig


def operating_scenario_figure(df: pd.DataFrame, width: float = 0.9):
    """The scenario from the operating equilibrium: s and theta_D over time, with a zoom on the end of
    phase B, where the trajectory has reached the limit cycle."""
    fig, axes = figure(width=width, height=3.6, nrows=2, sharex=True)
    for phase, d in df.groupby("phase", sort=False):
        lab = f"phase {phase}, $\\gamma = {float(d['gamma'].iloc[0]):g}$"
        axes[0].plot(d["t"], d["s"], lw=0.3, label=lab)
        axes[1].plot(d["t"], d["theta_D"], lw=0.3)
        if phase == "B":
            t = d["t"].to_numpy()
            for ax, name in zip(axes, ("s", "theta_D"), strict=True):
                _zoom(ax, t, d[name].to_numpy(), float(t[-1]) - ZOOM_S, float(t[-1]))
    axes[0].set_ylabel("$s$")
    axes[1].set_ylabel(r"$\theta_\Delta$ [rad]")
    axes[1].set_xlabel("$t$ [s]")
    axes[0].legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3)
    fig.tight_layout(pad=0.3)
    return fig


def cycle_portrait_figure(c: pd.DataFrame, gamma: float, period: float, x_eq: np.ndarray, width: float = 0.9):
    """The limit cycle at point B: s and theta_D over a few periods, and the projection onto
    (theta_D, s) with the (unstable) operating equilibrium inside it."""
    fig, (a1, a2) = figure(width=width, height=2.5, ncols=2, gridspec_kw={"width_ratios": [1.7, 1]})
    a1.plot(c["t"], c["s"], label="$s$")
    a1b = a1.twinx()
    a1b.plot(c["t"], c["theta_D"], color="C1", label=r"$\theta_\Delta$")
    a1b.grid(False)
    a1.set_xlabel("$t$ [s]")
    a1.set_ylabel("$s$", color="C0")
    a1b.set_ylabel(r"$\theta_\Delta$ [rad]", color="C1")
    a1.set_title(f"$\\gamma = {gamma:.3g}$: cycle computed by shooting, period {period:.3g} s", fontsize=8)
    a2.plot(c["theta_D"], c["s"], lw=1.0, label="cycle")
    a2.plot([x_eq[0]], [x_eq[1]], "x", color="C3", ms=7, mew=1.5, label="unstable equilibrium")
    a2.set_xlabel(r"$\theta_\Delta$ [rad]")
    a2.set_ylabel("$s$", labelpad=1)
    a2.set_aspect("auto")
    a2.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=1, fontsize=7.5, handlelength=1)
    fig.tight_layout(pad=0.3)
    return fig


def scenario_figure(df: pd.DataFrame, summary: pd.DataFrame, phase: str, kind: str, theta_0: float):
    """Paper Figs. 12-17: the states of one phase of the scenario (``kind`` timeseries) or their
    projection (``projection``) with the equilibrium the phase settles on (scenario_summary.csv)."""
    d = df[df["phase"] == phase]
    title = f"phase {phase}: $U = {float(d['gamma'].iloc[0]):g}\\,U_{{nom}}$"
    row = summary[summary["phase"].astype(str) == phase].iloc[0]
    if kind == "timeseries":
        return states_figure(d, title)
    return projection_figure(d, title, float(row["equilibrium_theta"]) - theta_0)


def cycle_B_figure(samples: pd.DataFrame):
    """The portrait of the limit cycle at point B from results/cycles/cycle_B.csv
    (:func:`hpu.analysis.cycle_branch.orbit_samples`: the orbit's samples and the equilibrium)."""
    c = samples[samples["kind"] == "orbit"]
    x_eq = samples[samples["kind"] == "equilibrium"][list(STATE_NAMES)].to_numpy(dtype=float)[0]
    return cycle_portrait_figure(c, float(c["gamma"].iloc[0]), float(c["period"].iloc[0]), x_eq)
