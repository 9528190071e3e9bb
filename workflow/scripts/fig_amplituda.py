"""Fig. amplituda: peak-to-peak amplitude of s and theta_D of the cycles against gamma."""

from hpu.io import read_table
from hpu.report.plots import figure, save_figure
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821
REQUIRED = ("gamma", "amplitude_s", "amplitude_theta", "stable", "method", "status", "deadband")
df = read_table(snakemake.input[0], required=REQUIRED)  # noqa: F821
fig, axes = figure(ncols=2, figsize=(7.0, 3.0))
LABELS = {"amplitude_s": "peak-to-peak $s$ [p.u.]", "amplitude_theta": r"peak-to-peak $\theta_\Delta$ [rad]"}
for ax, (col, lab) in zip(axes, LABELS.items(), strict=True):
    for db in ("neglected", "respected"):
        c = df[(df["method"] == "continuation") & (df["status"] == "ok") & (df["deadband"] == db)].sort_values("gamma")
        if len(c) == 0:
            continue
        # keep continuation order within each branch piece: plot stable and unstable points separately
        st = c[c["stable"].astype(str) == "True"]
        un = c[c["stable"].astype(str) != "True"]
        ax.plot(
            st["gamma"],
            st[col],
            ".",
            ms=2.5,
            color="tab:blue" if db == "neglected" else "tab:green",
            label=f"cycles, deadband {db} (stable)",
        )
        if len(un):
            ax.plot(un["gamma"], un[col], "x", ms=3, color="tab:red", label=f"cycles, deadband {db} (unstable)")
    h = df[df["method"] == "hopf_point"]
    ax.plot(h["gamma"], h[col], "kD", ms=4, label="Hopf points")
    b = df[(df["method"] == "brute_force") & (df["status"] == "ok")]
    ax.plot(b["gamma"], b[col], "o", mfc="none", color="tab:orange", ms=7, label="long transients")
    ax.set_xlabel(r"$\gamma = U/U_{nom}$")
    ax.set_ylabel(lab)
axes[0].legend(loc="lower center", fontsize=6)
fig.tight_layout()
save_figure(fig, snakemake.output[0], snakemake.output[1])  # noqa: F821
