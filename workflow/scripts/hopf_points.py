"""Hopf points of the operating equilibrium and the critical real part over gamma. Thin: calls hpu.analysis.stability_tables."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.analysis.cycles import Solver
from hpu.analysis.stability_tables import hopf_table, reading_labels
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
p = build_parameters(cfg)
solver = Solver.from_config(cfg["analysis"]["solver"])
hopf, scan = hopf_table(p, solver, cfg["analysis"]["stability"]["hopf"], reading_labels(cfg, p))
write_csv(hopf, snakemake.output.hopf)  # noqa: F821
write_csv(scan, snakemake.output.scan)  # noqa: F821
