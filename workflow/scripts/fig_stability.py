"""Figures eq_lsqnonlin, readings_map and hopf_alpha from the stability results. Thin: reads CSV, plots."""

import numpy as np

from hpu.io import read_table
from hpu.report.audit import published_claims
from hpu.report.plots import STABLE_STYLE, UNSTABLE_STYLE, figure, save_figure
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
inp = snakemake.input  # noqa: F821
out = snakemake.output  # noqa: F821
pub = published_claims(inp.published)

# --- eq_lsqnonlin: gamma against theta for every equilibrium
eq = read_table(inp.equilibria, ("gamma", "theta", "stability", "status", "point"))
eq = eq[(eq["status"] == "ok") & (eq["point"] == "refined")]
fig, ax = figure()
for kind, style in (("stable", STABLE_STYLE), ("unstable", UNSTABLE_STYLE)):
    d = eq[eq["stability"] == kind]
    ax.plot(d["theta"], d["gamma"], **{**style, "label": f"{kind} ({len(d)})"})
ax.set_xlabel(r"$\theta = \theta_0 + \theta_\Delta^{st}$ [rad]")
ax.set_ylabel(r"$\gamma = U/U_{nom}$")
ax.set_xlim(0, 2 * np.pi)
ax.legend(loc="upper right")
save_figure(fig, out.eq_lsqnonlin[0], out.eq_lsqnonlin[1])

# --- hopf_alpha: real part of the critical pair against gamma, Hopf points marked
scan = read_table(inp.scan, ("gamma", "crit_re"))
hopf = read_table(inp.hopf, ("gamma", "omega"))
fig, ax = figure()
ax.plot(scan["gamma"], scan["crit_re"], label=r"$\mathrm{Re}\,\lambda$ of the rightmost complex pair")
ax.plot(hopf["gamma"], np.zeros(len(hopf)), "o", color="k", ms=3, label="Hopf points")
lo, hi = pub["interval_lsq_rh"]["value"]
ax.axvspan(lo, hi, color="0.85", label=f"published [{lo}, {hi}]")
ax.axhline(0, color="k", lw=0.5)
ax.set_xlabel(r"$\gamma = U/U_{nom}$")
ax.set_ylabel(r"$\mathrm{Re}\,\lambda$ [1/s]")
ax.set_ylim(max(scan["crit_re"].min(), -0.02), scan["crit_re"].max() * 1.5 + 1e-4)
ax.legend(loc="lower left")
save_figure(fig, out.hopf_alpha[0], out.hopf_alpha[1])

# --- readings_map: intervals against T_c for each sigma (refined point, eig), and the evaluation points
rm = read_table(
    inp.readings_map, ("flux", "deadband", "inertia", "T_c", "sigma", "point", "method", "gamma_1", "gamma_2")
)
fig, (a1, a2) = figure(ncols=2, figsize=(7.6, 3.6), gridspec_kw={"wspace": 0.55})
sub = rm[(rm["point"] == "refined") & (rm["method"] == "eig")]
n_any = 0
for (flux, db, inertia, sigma), d in sub.groupby(["flux", "deadband", "inertia", "sigma"], sort=True):
    d = d[np.isfinite(d["gamma_1"])]
    if d.empty:
        continue
    n_any += 1
    x = d["T_c"] / d["sigma"]
    a1.vlines(
        x + 0.05 * (n_any - 1),
        d["gamma_1"],
        d["gamma_2"],
        color=f"C{n_any - 1}",
        lw=2,
        label=rf"{flux}, {db}, {inertia}, $\sigma$={sigma:g}",
    )
a1.axhspan(lo, hi, color="0.85", zorder=0, label="published")
a1.set_xlabel(r"$T_c/\sigma$ [s]")
a1.set_ylabel(r"unstable $\gamma$ (eig, refined point)")
a1.legend(fontsize=5.5, loc="upper right", ncol=1, framealpha=0.8)
a1.set_ylim(0.55, 1.45)
a1.set_title(
    f"{sub.groupby(['flux', 'deadband', 'inertia']).ngroups - 0} reading combinations; "
    f"{int(np.isfinite(sub['gamma_1']).sum())}/{len(sub)} cases unstable",
    fontsize=7,
)
ref = rm[(rm["flux"] == "closed_form") & (rm["deadband"] == "neglected") & (rm["inertia"] == "J")]
# the configured (default) T_c and sigma: always rows of the map (hpu.analysis.readings_map.map_cases include)
T0 = float(cfg["parameters"]["governor"]["T_c"]["value"])
S0 = float(cfg["parameters"]["governor"]["sigma"]["value"])
ref = ref[np.isclose(ref["sigma"], S0) & np.isclose(ref["T_c"], T0)]
labels = []
for k, (_, r) in enumerate(ref.iterrows()):
    if np.isfinite(r["gamma_1"]):
        a2.hlines(k, r["gamma_1"], r["gamma_2"], color="C1" if r["method"] == "eig" else "C2", lw=3, zorder=3)
    labels.append(f"{r['point']}, {r['method']}")
for key, color, z in (("interval_rh_raw", "0.92", 0), ("interval_lsq_rh", "0.7", 1)):
    a, b = pub[key]["value"]
    a2.axvspan(a, b, color=color, zorder=z, label=f"published [{a}, {b}]")
a2.set_yticks(range(len(labels)))
a2.set_yticklabels(labels, fontsize=6)
a2.set_xlabel(r"unstable $\gamma$")
a2.set_title(rf"closed_form, neglected, J, $T_c$={T0:g} s, $\sigma$={S0:g} (default)", fontsize=7)
a2.legend(fontsize=6, loc="upper right")
a2.set_ylim(-0.5, len(labels) + 1.5)
save_figure(fig, out.readings_map[0], out.readings_map[1])
