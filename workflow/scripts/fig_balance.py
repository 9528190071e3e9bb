"""Figures pic_statics, mu_0U, pic_static, PU from the balance results. Thin: reads CSV, plots."""

import numpy as np

from hpu.io import read_table
from hpu.report.plots import figure, save_figure

out = snakemake.output  # noqa: F821
inp = snakemake.input  # noqa: F821
curves = read_table(inp.curves, ("line", "gamma", "theta", "M_G"))
levels = read_table(inp.levels, ("line", "gamma", "M_T", "theta_balance"))
bal = read_table(inp.balance, ("gamma", "U", "mu_0", "theta", "P_printed", "P_park", "P_out_energy"))

fig, ax = figure()
for i, lv in levels.iterrows():
    c = curves[curves["line"] == lv["line"]]
    color = f"C{i}"
    ax.plot(
        c["theta"],
        c["M_G"],
        color=color,
        label=rf"{int(lv['line'])}: $M_G(\gamma U_{{nom}},\theta)$, $\gamma={lv['gamma']:g}$",
    )
    ax.axhline(lv["M_T"], color=color, ls="--", lw=0.9, label=rf"{int(lv['line'])}': $M_T(\mu_0)$")
    ax.plot([lv["theta_balance"]], [lv["M_T"]], "o", color=color, ms=3)
ax.set_xlabel(r"$\theta$ [rad]")
ax.set_ylabel(r"torque $M_G$, $M_T$ [model units]")
ax.set_xlim(0, 2 * np.pi)
ax.legend(ncol=2, fontsize=6.5, loc="lower left")
save_figure(fig, out.pic_statics[0], out.pic_statics[1])

fig, ax = figure()
ax.plot(bal["U"] / 1e3, bal["mu_0"], label=r"$\mu_0(U)$")
ax.set_xlabel(r"$U$ [kV]")
ax.set_ylabel(r"$\mu_0$ [p.u.]")
ax.legend()
save_figure(fig, out.mu_0U[0], out.mu_0U[1])

fig, ax = figure()
ax.plot(bal["U"] / 1e3, bal["theta"], label=r"$\theta = \theta_0 + \theta_\Delta^{st}$")
ax.set_xlabel(r"$U$ [kV]")
ax.set_ylabel(r"$\theta$ [rad]")
ax.legend()
save_figure(fig, out.pic_static[0], out.pic_static[1])

fig, ax = figure()
ax.plot(bal["U"] / 1e3, bal["P_park"], label=r"Park form $\frac{3}{2}(u_d i_d + u_q i_q)$ (generator output)")
ax.plot(
    bal["U"] / 1e3, bal["P_printed"], ls="--", label=r"printed form $-\frac{3}{2}(i_d U\sin\theta + i_q U\cos\theta)$"
)
ax.set_xlabel(r"$U$ [kV]")
ax.set_ylabel(r"$P(U, \theta_0)$ [model units]")
ax.legend()
save_figure(fig, out.PU[0], out.PU[1])
