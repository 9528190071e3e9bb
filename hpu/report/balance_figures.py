"""Figures of the operating modes (paper §6): the graphical solution of the balance equation
(paper Fig. 7), mu_0(U) (Fig. 8), theta(U) (Fig. 9) and P(U, theta_0) (Fig. 10), each sized for the
half text width at which the report includes it."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hpu.report.plots import figure

HALF = 0.49  # \includegraphics[width=0.49\linewidth]


def statics_figure(curves: pd.DataFrame, levels: pd.DataFrame):
    """Paper Fig. 7: M_G(gamma U_nom, theta) (lines i) and the levels M_T(mu_0) (lines i') with their
    intersections. A curve too small to see beside the largest (gamma = 0.1: M_G scales as U^2) is
    drawn magnified by a power of ten, said in its label."""
    fig, ax = figure(width=HALF, height=2.9)
    scale = 10.0 ** np.floor(np.log10(np.abs(curves["M_G"]).max()))
    top = np.abs(curves["M_G"]).max()
    for i, lv in levels.reset_index(drop=True).iterrows():
        c = curves[curves["line"] == lv["line"]]
        peak = np.abs(c["M_G"]).max()
        mag = 10.0 ** np.floor(np.log10(top / peak)) if peak < 0.1 * top else 1.0
        color = f"C{i}"
        lab = rf"$\gamma={lv['gamma']:g}$" + (rf" ($\times{mag:g}$)" if mag != 1.0 else "")
        ax.plot(c["theta"], mag * c["M_G"] / scale, color=color, label=lab, ls=":" if mag != 1.0 else "-")
        ax.axhline(mag * lv["M_T"] / scale, color=color, ls="--", lw=0.8)
        ax.plot([lv["theta_balance"]], [mag * lv["M_T"] / scale], "o", color=color, ms=3)
    ax.set_xlabel(r"$\theta$ [rad]")
    ax.set_ylabel(rf"$M_G$ (solid), $M_T$ (dashed) [$10^{{{int(np.log10(scale))}}}$]")
    ax.set_xlim(0, 2 * np.pi)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2)
    return fig


def mu_0_figure(bal: pd.DataFrame):
    """Paper Fig. 8: the guide-vane setting mu_0 against U."""
    fig, ax = figure(width=HALF)
    ax.plot(bal["U"] / 1e3, bal["mu_0"])
    ax.set_xlabel(r"$U$ [kV]")
    ax.set_ylabel(r"$\mu_0$")
    return fig


def theta_figure(bal: pd.DataFrame, theta_0: float):
    """Paper Fig. 9: the equilibrium angle theta against U, on a scale that shows any departure
    from theta_0 (where mu_0 saturates), and says so where there is none."""
    fig, ax = figure(width=HALF)
    dev = bal["theta"] - theta_0
    ax.plot(bal["U"] / 1e3, dev * 1e3)
    ax.set_xlabel(r"$U$ [kV]")
    ax.set_ylabel(r"$(\theta - \theta_0)\cdot 10^{3}$ [rad]")
    if np.allclose(dev, 0.0, atol=1e-9):  # round-off of the balance solve
        ax.set_ylim(-1, 1)
        ax.text(0.5, 0.6, r"$\theta = \theta_0$ wherever $\mu_0$ is not saturated", transform=ax.transAxes,
                ha="center", fontsize=7.5)  # fmt: skip
    return fig


def power_figure(bal: pd.DataFrame):
    """Paper Fig. 10: P(U, theta_0), the Park form (the generator output) and the printed form."""
    fig, ax = figure(width=HALF, height=2.7)
    ax.plot(bal["U"] / 1e3, bal["P_park"], label=r"Park: $\frac{3}{2}(u_d i_d + u_q i_q)$")
    ax.plot(
        bal["U"] / 1e3, bal["P_printed"], ls="--", label=r"printed: $-\frac{3}{2}(i_d U\sin\theta + i_q U\cos\theta)$"
    )
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel(r"$U$ [kV]")
    ax.set_ylabel(r"$P(U, \theta_0)$ [model units]")
    ax.yaxis.get_offset_text().set_fontsize(7.5)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=1)
    return fig
