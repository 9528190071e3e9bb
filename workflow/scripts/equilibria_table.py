"""All equilibria per gamma (results/stability/equilibria.csv). Thin: calls hpu.analysis.equilibria."""

import numpy as np
import pandas as pd

from hpu.analysis.equilibria import (
    equilibrium_row,
    find_equilibria,
    no_equilibrium_row,
    printed_putative_equilibria,
    putative_row,
)
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
st = cfg["analysis"]["stability"]
p = build_parameters(cfg)
labels = {
    "variant": cfg["model"].get("variant", "faithful"),
    **{f"reading_{k}": v for k, v in cfg["model"]["reading"].items()},
}
grid = st["gamma_grid"]
rows = []
for g in np.linspace(grid["start"], grid["stop"], grid["num"]):
    try:
        eqs = find_equilibria(float(g), p, tol=st["residual_tol"])
    except (ValueError, np.linalg.LinAlgError) as exc:  # a per-point failure is a row, not a crash
        rows.append(no_equilibrium_row(float(g), p, labels, f"{type(exc).__name__}: {exc}"))
        continue
    refined = {**labels, "point": "refined"}
    if not eqs:
        rows.append(no_equilibrium_row(float(g), p, refined, "no theta in [0, 2 pi) balances M_T(mu_0)"))
    rows.extend(equilibrium_row(e, refined) for e in eqs)
    # the same equilibria as the printed closed forms alone give them (unrefined; the footnote's "putative" points)
    rows.extend(
        putative_row(e, float(g), {**labels, "point": "printed_all"}) for e in printed_putative_equilibria(float(g), p)
    )
write_csv(pd.DataFrame(rows), snakemake.output[0])  # noqa: F821
