"""The cycles section: amplitude curve, hidden search gathered, Figs. amplituda and cycle_B, macros, table,
and the amplitude under each definition in use. Thin."""

from hpu.analysis.cycle_branch import orbit_samples
from hpu.analysis.cycles import Solver
from hpu.io import read_table, write_csv
from hpu.model.params import build_parameters
from hpu.report.sections.cycles import write_amplitude_definitions, write_cycle_B, write_section
from hpu.workflow import script_config

cfg, inp, out = script_config(snakemake), snakemake.input, snakemake.output  # (injected by Snakemake)
write_section(cfg, inp, out)
p, solver = build_parameters(cfg), Solver.from_config(cfg["analysis"]["solver"])
portrait = cfg["analysis"]["cycles"]["portrait"]  # point B
write_csv(
    orbit_samples(
        read_table(inp.orbits), snakemake.params.gamma_B, p, solver, portrait["periods"], portrait["samples"]
    ),
    out.cycle_B,
)
write_cycle_B(out.cycle_B, out.cycle_B_figure)
write_amplitude_definitions(cfg, p, solver, inp, out)
