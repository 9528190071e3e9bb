"""The attribution section: its macros, table and Fig. attribution."""

from __future__ import annotations

from hpu.io import read_table, write_text
from hpu.report.attribution import attribution_figure, attribution_macros, box_macros, box_table, table
from hpu.report.plots import save_figure
from hpu.report.tex import macros, tabular

COLUMNS = {"change": "change", "applied": "applied alone to faithful", "f_a": "$f$ [Hz]", "v_a": "",
           "removed": "removed alone from consistent", "f_r": "$f$ [Hz]", "v_r": ""}  # fmt: skip
_P = r">{\raggedright\arraybackslash}p"  # ragged-right paragraph columns: the table fits the text width
ALIGN = rf"@{{}}{_P}{{0.22\linewidth}}{_P}{{0.17\linewidth}}lr{_P}{{0.17\linewidth}}lr@{{}}"
BOX_COLUMNS = {"change": "change applied alone", "removes": "removes it", "keeps": "keeps one",
               "ratio": "$T_c/\\sigma$ [s] where kept", "unstable": "unstable", "creates": "creates one"}  # fmt: skip


def write_section(config: dict, inp, out) -> None:
    """Write ``out.macros``, ``out.table``, ``out.box_table`` and Fig. attribution from ``inp.attribution`` and
    ``inp.box`` (the attribution over the governor box)."""
    ana = config["analysis"]
    g = ana["attribution"]["gamma_grid"]
    df = read_table(inp.attribution, ("direction", "change", "n_intervals", "n_failed"))
    box = read_table(inp.box, ("T_c", "sigma", "case", "n_hopf", "gamma_1", "gamma_2", "stable_at_ends"))
    m = attribution_macros(df, g["start"], g["stop"])
    m |= box_macros(box, ana["attribution"]["governor_box"], ana["codim2"]["uncertainty"])
    write_text(macros(m), out.macros)
    raw = ("change", "ratio")
    write_text(tabular(box_table(box), BOX_COLUMNS, align="@{}lrrrrr@{}", raw_cols=raw), out.box_table)
    tab = table(df, g["start"], g["stop"])
    tab["change"] = tab["change"].str.replace(r"^\$\\text\{(.*)\}\$$", r"\1", regex=True)  # words, so they can wrap
    body = tabular(tab, COLUMNS, align=ALIGN, raw_cols=("change", "applied", "f_a", "removed", "f_r"))
    write_text(body, out.table)
    cols = ("direction", "change", "n_intervals", "gamma_1", "gamma_2", "mid_crit_freq_Hz")
    save_figure(attribution_figure(read_table(inp.attribution, cols), g["start"], g["stop"]), *out.figure)
