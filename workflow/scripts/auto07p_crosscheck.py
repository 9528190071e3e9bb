"""Cross-check against AUTO-07p for each configured reading. Thin: calls hpu.crosscheck.auto07p."""

from pathlib import Path

from hpu.crosscheck import auto07p
from hpu.workflow import script_config, stdout_to_log

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
with stdout_to_log(snakemake):  # noqa: F821
    tables = auto07p.crosscheck_tables(config, Path(snakemake.output.work))  # noqa: F821
auto07p.write_crosscheck(tables, snakemake.output, config["analysis"]["auto07p"])  # noqa: F821
