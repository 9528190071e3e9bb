"""The Hopf interval at the ends of the plausible ranges of the unpublished values, each alone (the
governor values together: the attribution's governor box), and at each printed input -+ half a unit of
its last digit. Thin: calls hpu.analysis.uncertainty."""

import pandas as pd

from hpu.analysis.uncertainty import interval_at_digits, interval_at_ends
from hpu.io import write_csv
from hpu.report.manifest import load_manifest, printed_inputs
from hpu.workflow import script_config

config = script_config(snakemake)  # (injected by Snakemake)
write_csv(pd.DataFrame(interval_at_ends(config)), snakemake.output.ends)
inputs = printed_inputs(load_manifest(snakemake.input.manifest))
write_csv(pd.DataFrame(interval_at_digits(config, inputs)), snakemake.output.digits)
