"""Calibrate T_c (sigma fixed) to the published interval [0.86, 0.90]. Thin: calls hpu.analysis.readings_map."""

import numpy as np
import pandas as pd

from hpu.report.audit import published_claims
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.analysis.readings_map import calibrate_T_c, vanishing_T_c
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
st = cfg["analysis"]["stability"]
target = tuple(published_claims(snakemake.input.published)["interval_lsq_rh"]["value"])  # noqa: F821
p = build_parameters(cfg)
rm = st["readings_map"]["gamma_grid"]
gammas = np.linspace(rm["start"], rm["stop"], rm["num"])
res = calibrate_T_c(p, target, st["calibration"]["T_c_grid"], gammas)
rows = [dict(r, kind="scan") for r in res["scan"]]
rows.append(
    {"T_c": res["T_c"], "gamma_1": res["gamma_1"], "gamma_2": res["gamma_2"], "error": res["error"], "kind": "best"}
)
scan = pd.DataFrame(res["scan"])
unstable = scan[np.isfinite(scan["gamma_1"])]
stable = (
    scan[~np.isfinite(scan["gamma_1"]) & (scan["T_c"] > unstable["T_c"].max())] if len(unstable) else scan.iloc[0:0]
)
if len(unstable) and len(stable):
    fine = np.linspace(gammas[0], gammas[-1], 4 * len(gammas) - 3)
    T_v = vanishing_T_c(p, fine, unstable["T_c"].max(), stable["T_c"].min())
    rows.append({"T_c": T_v, "gamma_1": np.nan, "gamma_2": np.nan, "error": np.nan, "kind": "vanish"})
df = pd.DataFrame(rows)
df["sigma"] = p.sigma
df["target_1"], df["target_2"] = target
write_csv(df, snakemake.output[0])  # noqa: F821
