"""Macros and the hidden-search table of the cycles section of the report.

The numbers are those of :func:`cycle_macros`, from the stage's results files; :func:`cycles_macros` adds the
sentences whose counts may be zero (:func:`hpu.report.tex.count_noun`) and the extent of the
deadband-kept cycle found by the search, and typesets the search table.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from hpu.analysis.hidden import CYCLE_CLASSES, HIDDEN, NOT_SETTLED, POLE_SLIP, SELF_EXCITED
from hpu.report.plots import COLORS, figure
from hpu.report.tables import texify
from hpu.report.tex import TeX, count_noun, count_phrases, fmt, macros, tabular

HIDDEN_COLUMNS = {
    "deadband": "deadband",
    "outcome": "outcome",
    "where": r"at $\gamma$",
    "n_gammas": r"no.\ of $\gamma$",
    "ptp_s": "max p-p $s$",
}
#: the outcomes of the search, in the table's order (the first: where the operating equilibrium is locally stable)
EQ_STABLE, NONE, UNCONFIRMED = "operating equilibrium locally stable", "equilibria only", "oscillating, unconfirmed"
OUTCOMES = (EQ_STABLE, NONE, SELF_EXCITED, HIDDEN, POLE_SLIP, UNCONFIRMED, NOT_SETTLED)
#: the outcomes that get a row only where they occur (the others have theirs even where they never do)
ONLY_WHERE_FOUND = (UNCONFIRMED, NOT_SETTLED)


def outcome_of(cls: str) -> str:
    """The outcome of one class row of the search (``hidden_search.csv``): the class, the equilibria-only
    row without its list of angles, and the still-oscillating one shortened."""
    cls = str(cls)
    if cls.startswith(NOT_SETTLED):
        return NOT_SETTLED
    return NONE if cls.startswith("none") else UNCONFIRMED if cls.startswith("still oscillating") else cls


def floquet_phrase(mu: float) -> TeX:
    """A Floquet multiplier's modulus that shows on which side of 1 it lies: ``$1-2.1\\times 10^{-5}$``
    below 1 (a modulus 0.99998 would print as 1.000 to four digits), ``$1+...$`` above it."""
    if not np.isfinite(mu):
        return TeX("--")
    gap = abs(1.0 - mu)
    return TeX(f"$1{'-' if mu < 1.0 else '+'}{fmt(gap, 2)}$") if gap else TeX("$1$")


def gamma_ranges(gammas, grid) -> str:
    """The points ``gammas`` of ``grid`` as runs of consecutive grid points, in LaTeX
    ("$0.8$--$0.855$, $0.9$"); "none" when empty."""
    grid = sorted(float(g) for g in grid)
    idx = sorted({grid.index(float(g)) for g in gammas})
    runs: list[list[int]] = []
    for i in idx:
        if runs and i == runs[-1][-1] + 1:
            runs[-1].append(i)
        else:
            runs.append([i])
    parts = [f"${grid[r[0]]:g}$" if len(r) == 1 else f"${grid[r[0]]:g}$--${grid[r[-1]]:g}$" for r in runs]
    return ", ".join(parts) if parts else "none"


def hidden_summary(hidden: pd.DataFrame) -> pd.DataFrame:
    """Per deadband reading and outcome (:data:`OUTCOMES`): the gammas where it occurs, as ranges of the
    searched grid, their number and the largest peak-to-peak of s. Every outcome but those of
    :data:`ONLY_WHERE_FOUND` has its row even where it never occurs (the search looked for it)."""
    rows = []
    for db, grp in hidden.groupby("deadband", sort=False):
        grid = sorted(set(grp["gamma"].astype(float)))
        out = grp["class"].map(outcome_of)
        stable = grp.loc[grp["operating_locally_stable"].astype(str) == "True", "gamma"]
        for o in OUTCOMES:
            sel = grp[out == o] if o != EQ_STABLE else grp[grp["gamma"].isin(stable)]
            if o in ONLY_WHERE_FOUND and sel.empty:
                continue
            gs = sorted(set(sel["gamma"].astype(float)))
            ptp = pd.to_numeric(sel["ptp_s"], errors="coerce").max() if o in (*CYCLE_CLASSES, POLE_SLIP) else None
            rows.append({"deadband": db, "outcome": o, "where": gamma_ranges(gs, grid), "n_gammas": len(gs),
                         "ptp_s": "" if ptp is None or pd.isna(ptp) else float(ptp)})  # fmt: skip
    return pd.DataFrame(rows, columns=list(HIDDEN_COLUMNS))


def cycle_macros(amp, conv, hidden, runs) -> dict:
    """Numbers of the cycles section from amplitude.csv, convergence.csv and the hidden search."""
    nan = float("nan")
    out: dict[str, object] = {
        k: nan
        for k in (
            "cycles hopf 1 gamma",
            "cycles hopf 1 period",
            "cycles hopf 2 gamma",
            "cycles hopf 2 period",
            "peak gamma",
            "peak amp s",
            "peak amp theta",
            "peak period",
            "peak floquet",
            "cont gamma lo",
            "cont gamma hi",
            "max residual",
            "max trivial err",
            "max floquet",
            "min floquet",
            "resp gamma lo",
            "resp gamma hi",
            "resp peak amp s",
            "brute max rel diff",
            "brute max t",
            "brute min t",
            "conv max rel",
            "conv rtol",
        )
    }
    out.update({"n stable": 0, "resp n stable": 0, "resp n unstable": 0, "max floquet phrase": TeX("--")})
    hp = amp[amp["method"] == "hopf_point"].sort_values("gamma")
    for k, (_, r) in enumerate(hp.iterrows(), start=1):
        out[f"cycles hopf {k} gamma"] = float(r["gamma"])
        out[f"cycles hopf {k} period"] = float(r["period"])
    out["n hopf"] = int(len(hp))
    c = amp[(amp["method"] == "continuation") & (amp["deadband"] == "neglected")]
    ok = c[c["status"] == "ok"]
    none = c[c["status"] == "no branch"]  # the status row of a grid without a Hopf point
    out["branch sentence"] = (
        f"No cycle branch: {'; '.join(none['reason'].astype(str))}." if len(none) and not len(ok)
        else f"{len(ok)} converged cycle{'' if len(ok) == 1 else 's'} on the branch."
    )  # fmt: skip
    out["n cont"] = int(len(c))
    out["n cont ok"] = int(len(ok))
    out["n cont failed"] = int(len(c) - len(ok))
    if len(ok):
        pk = ok.loc[ok["amplitude_s"].idxmax()]
        out["peak gamma"] = float(pk["gamma"])
        out["peak amp s"] = float(pk["amplitude_s"])
        out["peak amp theta"] = float(pk["amplitude_theta"])
        out["peak period"] = float(pk["period"])
        out["peak floquet"] = float(pk["max_abs_floquet"])
        out["cont gamma lo"] = float(ok["gamma"].min())
        out["cont gamma hi"] = float(ok["gamma"].max())
        out["max residual"] = float(ok["residual"].max())
        out["max trivial err"] = float(ok["trivial_multiplier_error"].max())
        out["n stable"] = int((ok["stable"].astype(str) == "True").sum())
        out["max floquet"] = float(ok["max_abs_floquet"].max())
        out["min floquet"] = float(ok["max_abs_floquet"].min())
        out["max floquet phrase"] = floquet_phrase(out["max floquet"])
    r = amp[(amp["method"] == "continuation") & (amp["deadband"] == "respected") & (amp["status"] == "ok")]
    out["n respected"] = int(len(r))
    if len(r):
        out["resp gamma lo"] = float(r["gamma"].min())
        out["resp gamma hi"] = float(r["gamma"].max())
        out["resp peak amp s"] = float(r["amplitude_s"].max())
        out["resp n stable"] = int((r["stable"].astype(str) == "True").sum())
        out["resp n unstable"] = int((r["stable"].astype(str) != "True").sum())
    b = amp[amp["method"] == "brute_force"]
    out["n brute"] = int(len(b))
    out["n brute ok"] = int((b["status"] == "ok").sum())
    if len(b) and len(conv):
        # shooting at exactly the brute-force gammas (convergence.csv) against the long transients
        errs = []
        for _, rb in b[b["status"] == "ok"].iterrows():
            # 1e-12: the same gamma up to round-off, not a setting
            same = conv[(conv["gamma"] - rb["gamma"]).abs() < 1e-12]
            if len(same):
                errs.append(abs(rb["amplitude_s"] - same["amplitude_s"].iloc[0]) / same["amplitude_s"].iloc[0])
        out["brute max rel diff"] = float(max(errs)) if errs else float("nan")
        out["brute max t"] = float(b["t_used"].max()) if "t_used" in b else float("nan")
        out["brute min t"] = float(b["t_used"].min()) if "t_used" in b else float("nan")
    if len(conv):
        out["conv max rel"] = float(max(conv["rel_change_s"].max(), conv["rel_change_theta"].max()))
        out["conv rtol"] = float(conv["rtol"].iloc[0])
    out["hidden n runs"] = int(len(runs))
    out["hidden n hidden"] = int((hidden["class"] == HIDDEN).sum())
    out["hidden n self"] = int((hidden["class"] == SELF_EXCITED).sum())
    stable_osc = hidden[
        (hidden["class"].isin(CYCLE_CLASSES)) & (hidden["operating_locally_stable"].astype(str) == "True")
    ]
    out["hidden n coexist"] = int(len(stable_osc))
    out["hidden n gammas"] = int(hidden["gamma"].nunique()) if len(hidden) else 0
    out["hidden gamma lo"] = float(hidden["gamma"].min()) if len(hidden) else nan
    out["hidden gamma hi"] = float(hidden["gamma"].max()) if len(hidden) else nan
    out["hidden n readings"] = int(hidden["deadband"].nunique()) if len(hidden) else 0
    out["hidden n pole slip"] = int((hidden["class"] == POLE_SLIP).sum())
    slip_t = pd.to_numeric(runs["pole_slip_t"], errors="coerce") if "pole_slip_t" in runs else pd.Series(dtype=float)
    out["hidden n slipped on the way"] = int(slip_t.notna().sum())
    out["hidden n speed starts"] = int(runs["start"].astype(str).str.startswith("speed_").sum())
    return out


def cycles_macros(values: dict, hidden: pd.DataFrame) -> str:
    """The cycles section's macro file: ``values`` and the count phrases of the hidden search.

    ``hidden_coexist_cases`` ("two cases", "no case"), ``hidden_hidden_oscillations`` and
    ``hidden_self_oscillations``; ``resp_search_gamma_max``: the largest gamma at which the search
    finds a self-excited cycle with the deadband kept (NaN if none).
    """
    v = dict(values)
    v["hidden coexist cases"] = count_noun(v["hidden n coexist"], "case", "cases")
    v["hidden hidden oscillations"] = count_noun(v["hidden n hidden"], "oscillation", "oscillations")
    v["hidden self oscillations"] = count_noun(v["hidden n self"], "oscillation", "oscillations")
    n_neglected = int(((hidden["deadband"] == "neglected") & (hidden["class"] == HIDDEN)).sum()) if len(hidden) else 0
    v["hidden neglected hidden"] = ("this search finds no hidden oscillation" if n_neglected == 0 else
                                    f"{count_noun(n_neglected, 'oscillation', 'oscillations')} {'is' if n_neglected == 1 else 'are'} hidden")  # fmt: skip
    v.update(count_phrases(v, ("n cont failed",), ("failure", "failures")))
    n_st, n_un = int(v.get("resp n stable", 0)), int(v.get("resp n unstable", 0))
    v["resp stability phrase"] = (
        f"all {count_noun(n_st, 'cycle', 'cycles')} of this branch are stable"
        if n_un == 0
        else f"this branch has {count_noun(n_st, 'stable cycle', 'stable cycles')} and "
        f"{count_noun(n_un, 'unstable cycle', 'unstable cycles')}"
    )
    v["hidden readings"] = count_noun(v.get("hidden n readings", 0), "deadband treatment", "deadband treatments")
    v["hidden pole slip phrase"] = TeX(pole_slip_phrase(hidden))
    v["hidden slipped on the way"] = count_noun(v.get("hidden n slipped on the way", 0), "run", "runs")
    kept = hidden[(hidden["deadband"] == "respected") & hidden["class"].isin(CYCLE_CLASSES)]
    v["resp search gamma max"] = float(kept["gamma"].max()) if len(kept) else float("nan")
    parts = []
    for cls in CYCLE_CLASSES:
        gs = sorted(float(g) for g in kept.loc[kept["class"] == cls, "gamma"])
        if gs:  # as ranges of the searched grid (:func:`gamma_ranges`)
            grid = hidden.loc[hidden["deadband"] == "respected", "gamma"].unique()
            parts.append(rf"\emph{{{cls}}} at $\gamma =$ {gamma_ranges(gs, grid)}")
    v["resp search class phrase"] = TeX(" and ".join(parts) if parts else r"at no tested $\gamma$")
    return macros(v)


#: the deadband readings as the text names them
READING_WORDS = {"neglected": "with the deadband neglected", "respected": "with the deadband kept"}


def pole_slip_phrase(hidden: pd.DataFrame) -> str:
    """Where runs end rotating (the class :data:`POLE_SLIP`), per deadband reading, or that none does."""
    parts = []
    for db, grp in hidden.groupby("deadband", sort=False):
        gs = grp.loc[grp["class"] == POLE_SLIP, "gamma"]
        if len(gs):
            parts.append(f"at $\\gamma =$ {gamma_ranges(gs, grp['gamma'].unique())} {READING_WORDS.get(db, db)}")
    if not parts:
        return "no run ends rotating (pole slipping) under any deadband reading searched"
    return "runs end rotating (pole slipping) " + " and ".join(parts)


def hidden_table(hidden: pd.DataFrame) -> str:
    """The search for coexisting attractors as a compact ``tabular``: per deadband reading, each outcome
    and the gammas where it occurs (:func:`hidden_summary`); the per-(gamma, reading) rows stay in
    ``hidden_search.csv``."""
    df = hidden_summary(hidden)
    df["outcome"] = df["outcome"].map(lambda t: texify(str(t)))
    return tabular(df, HIDDEN_COLUMNS, align="lp{0.3\\linewidth}p{0.3\\linewidth}rr", raw_cols=("outcome", "where"))


AMPLITUDE_LABELS = {"amplitude_s": r"peak-to-peak $s$", "amplitude_theta": r"peak-to-peak $\theta_\Delta$ [rad]"}
DEADBAND_COLORS = {"neglected": COLORS["blue"], "respected": COLORS["orange"]}


def amplitude_figure(amp: pd.DataFrame, hidden: pd.DataFrame):
    """Fig. amplituda: peak-to-peak amplitude of s and theta_D of the cycles of the paper's model
    (deadband neglected) against gamma: the continuation branch as a line with its points, the Hopf
    points and the long transients. The deadband-kept family has its own figure (the deadband
    study), so the two are not drawn on top of each other. The legend sits above the panels."""
    fig, axes = figure(ncols=2, figsize=(6.5, 2.7))
    for ax, (col, lab) in zip(axes, AMPLITUDE_LABELS.items(), strict=True):
        c = amp[(amp["method"] == "continuation") & (amp["status"] == "ok") & (amp["deadband"] == "neglected")]
        c = c.sort_values("gamma")
        stable = c["stable"].astype(str) == "True"
        ax.plot(c["gamma"], c[col], "-", lw=0.8, color=DEADBAND_COLORS["neglected"], zorder=1)
        ax.plot(c.loc[stable, "gamma"], c.loc[stable, col], ".", ms=2.5, color=DEADBAND_COLORS["neglected"],
                zorder=2, label="stable cycles (shooting, continuation)")  # fmt: skip
        if (~stable).any():
            ax.plot(c.loc[~stable, "gamma"], c.loc[~stable, col], "x", ms=3, color=COLORS["vermillion"],
                    label="unstable cycles")  # fmt: skip
        h = amp[amp["method"] == "hopf_point"]
        ax.plot(h["gamma"], h[col], "kD", ms=4, label="Hopf points")
        b = amp[(amp["method"] == "brute_force") & (amp["status"] == "ok")]
        ax.plot(b["gamma"], b[col], "o", mfc="none", color=COLORS["orange"], mew=1.2, ms=7, label="long transients")
        ax.set_xlabel(r"$\gamma = U/U_{nom}$")
        ax.set_ylabel(lab)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, fontsize=7.5)
    fig.tight_layout()
    return fig
