"""One chunk of the readings map (results/stability/readings_map/chunk_{i}.csv). Thin: calls hpu.analysis.readings_map."""

import pandas as pd

from hpu.analysis.readings_map import case_overrides, map_cases, run_cases
from hpu.analysis.sweeps import chunk_indices, gamma_grid
from hpu.config import apply_overrides
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)
rm, gov = cfg["analysis"]["stability"]["readings_map"], cfg["parameters"]["governor"]
gammas = gamma_grid(rm["gamma_grid"])
default = {
    "T_c": float(gov["T_c"]["value"]),
    "sigma": float(gov["sigma"]["value"]),
    "derived": cfg["model"]["reading"]["derived"],
}
cases = map_cases(rm, include=default)  # the default reading is a row
mine = chunk_indices(len(cases), rm["chunks"], int(snakemake.wildcards.chunk), "analysis.stability.readings_map.chunks")


def parameters_of(case):
    return build_parameters(apply_overrides(cfg, case_overrides(case)))


rows = run_cases([cases[i] for i in mine], gammas, parameters_of, cfg["analysis"]["stability"]["residual_tol"],
                 (default["T_c"], default["sigma"]), rm["edge_xtol"])  # fmt: skip
write_csv(pd.DataFrame(rows), snakemake.output[0])
