"""The mechanism section's model-only studies: the printed J read as GD^2, the equilibrium near
theta_0 + pi, the T_c/sigma dependence, the root loci of both variants and the faithful model with a
quasi-steady stator (tables, macros, figures)."""

from __future__ import annotations

import pandas as pd

from hpu.analysis.extra_readings import antipodal_rows, gd2_rows
from hpu.analysis.governor_ratio import ratio_tables
from hpu.analysis.quasi_steady import quasi_steady_tables
from hpu.analysis.root_locus import root_locus_tables
from hpu.analysis.sweeps import gamma_grid
from hpu.io import read_table, write_csv, write_text
from hpu.report.mechanism import (
    extra_readings_macros,
    quasi_steady_macros,
    ratio_macros,
    root_locus_figure,
    root_locus_macros,
    unstable_window,
)
from hpu.report.plots import save_figure
from hpu.report.tex import macros


def write_extra_readings(config: dict, out) -> None:
    """Write ``out.gd2``, ``out.antipodal``, ``out.ratio``, ``out.closing`` and ``out.extra_macros``
    (config ``analysis.extra_readings`` and ``model``)."""
    xr = config["analysis"]["extra_readings"]
    write_csv(pd.DataFrame(gd2_rows(config, gamma_grid(xr["gamma_grid"]), xr["xtol"])), out.gd2)
    write_csv(pd.DataFrame(antipodal_rows(config, gamma_grid(xr["antipodal_gammas"]), xr["near"])), out.antipodal)
    for name, rows in ratio_tables(config).items():
        write_csv(pd.DataFrame(rows), out[name])
    t = {name: read_table(out[name]) for name in ("gd2", "antipodal", "ratio", "closing")}
    m = extra_readings_macros(t["gd2"], t["antipodal"]) | ratio_macros(t["ratio"], t["closing"])
    write_text(macros(m), out.extra_macros)


def write_root_locus(config: dict, out) -> None:
    """Write ``out.rows``, ``out.events``, the quasi-steady stator's ``out.qs_scan``, ``out.qs_hopf``,
    ``out.root_locus_macros`` (both studies) and the figures ``out.faithful``, ``out.consistent``
    (PDF, PNG) (config ``analysis.root_locus``, ``analysis.stability.hopf`` and ``model``)."""
    tables = root_locus_tables(config)
    write_csv(pd.DataFrame(tables["rows"]), out.rows)
    write_csv(pd.DataFrame(tables["events"]), out.events)
    qs = quasi_steady_tables(config)
    write_csv(pd.DataFrame(qs["scan"]), out.qs_scan)
    write_csv(pd.DataFrame(qs["hopf"], columns=["model", "gamma", "freq_Hz", "direction"]), out.qs_hopf)
    df, ev = read_table(out.rows), read_table(out.events)
    windows = {v: unstable_window(d) for v, d in df.groupby("variant")}
    f_max = config["analysis"]["root_locus"]["freq_max_Hz"]
    m = root_locus_macros(df, ev, windows, f_max) | quasi_steady_macros(
        read_table(out.qs_scan), read_table(out.qs_hopf)
    )
    write_text(macros(m), out.root_locus_macros)
    for v in ("faithful", "consistent"):
        save_figure(root_locus_figure(df[df["variant"] == v], ev[ev["variant"] == v], windows[v], f_max), *out[v])
