"""The scenario A -> B -> C started from the operating equilibrium: s and theta_D over time."""

from hpu.io import read_table
from hpu.report.plots import figure, save_figure
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821
df = read_table(snakemake.input.series, required=("t", "phase", "gamma", "s", "theta_D"))  # noqa: F821
fig, axes = figure(nrows=2, figsize=(7.0, 3.8), sharex=True)
for phase, d in df.groupby("phase", sort=False):
    lab = f"phase {phase}, $\\gamma = {float(d['gamma'].iloc[0]):g}$"
    axes[0].plot(d["t"], d["s"], lw=0.3, label=lab)
    axes[1].plot(d["t"], d["theta_D"], lw=0.3)
axes[0].set_ylabel("$s$ [p.u.]")
axes[1].set_ylabel(r"$\theta_\Delta$ [rad]")
axes[1].set_xlabel("$t$ [s]")
axes[0].legend(loc="upper right")
save_figure(fig, snakemake.output[0], snakemake.output[1])  # noqa: F821
