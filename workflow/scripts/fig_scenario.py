"""Figs. U2, 0.9U2, 0.8U2 (time series of the states) and U3, 0.9U3, 0.8U3 (projection onto (theta_D, mu_D, s))."""

from hpu.io import read_table
from hpu.model.equations import STATE_NAMES, STATE_TEX, STATE_UNITS
from hpu.report.plots import figure, save_figure
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821
phase, kind = snakemake.params.phase, snakemake.params.kind  # noqa: F821
df = read_table(snakemake.input.series, required=("t", "phase", "gamma", *STATE_NAMES))  # noqa: F821
d = df[df["phase"] == phase]
gamma = float(d["gamma"].iloc[0])
title = f"phase {phase}: $U = {gamma:g}\\,U_{{nom}}$"
if kind == "timeseries":
    fig, axes = figure(nrows=3, ncols=3, figsize=(7.0, 5.4), sharex=True)
    for ax, name, tex, unit in zip(axes.ravel(), STATE_NAMES, STATE_TEX, STATE_UNITS, strict=True):
        ax.plot(d["t"], d[name], lw=0.6)
        ax.set_ylabel(f"${tex}$ [{unit}]")
    for ax in axes[-1]:
        ax.set_xlabel("$t$ [s]")
    fig.suptitle(title)
    fig.tight_layout()
else:
    fig, ax = figure(subplot_kw={"projection": "3d"}, figsize=(5.0, 4.2))
    ax.plot(d["theta_D"], d["mu_D"], d["s"], lw=0.5)
    ax.set_xlabel(r"$\theta_\Delta$ [rad]")
    ax.set_ylabel(r"$\mu_\Delta$ [p.u.]")
    ax.set_zlabel("$s$ [p.u.]")
    ax.set_title(title)
save_figure(fig, snakemake.output[0], snakemake.output[1])  # noqa: F821
