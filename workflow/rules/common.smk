# Validation of the configuration and the paths shared by all stages.
import glob
import sys

from snakemake.utils import validate

from hpu.config import ConfigError, expand_set_key, validate_config

try:
    expand_set_key(config)  # --config set="parameters.governor.T_c=6;model.variant=consistent"
except ConfigError as err:
    sys.exit(f"hpu: invalid configuration: {err}")
try:
    validate(config, schema="../schemas/config.schema.yaml")
except Exception:
    try:
        validate_config(config)
    except ConfigError as err:
        sys.exit(f"hpu: invalid configuration: {err}")
    raise
try:
    validate_config(config)  # cross-field rules (mu_min < mu_max, ...)
except ConfigError as err:
    sys.exit(f"hpu: invalid configuration: {err}")

RESULTS = "results"
TEX = f"{RESULTS}/tex"
FIG = f"{RESULTS}/figures"
REPORT_PDF = f"{RESULTS}/report/hpu-report.pdf"
# Every generated file the report \inputs; each stage's rule file appends to it.
REPORT_INPUTS = []


def stage_config(*stages):
    """The parts of the config a rule depends on.

    Rules pass this as ``params: config=...`` and scripts read
    ``snakemake.params.config`` (never ``snakemake.config``), so that a changed
    value re-runs exactly the rules that depend on it.
    """
    return {
        "parameters": config["parameters"],
        "model": config["model"],
        "analysis": {s: config["analysis"][s] for s in stages},
    }


def figure(label):
    """The PDF and PNG outputs of a figure named after the paper's label."""
    return multiext(f"{FIG}/{label}", ".pdf", ".png")
