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


def config_subset(*paths):
    """The config restricted to the given dotted paths, e.g. ``"parameters.generator"``."""
    out = {}
    for path in paths:
        src, dst = config, out
        keys = path.split(".")
        for k in keys[:-1]:
            src = src[k]
            dst = dst.setdefault(k, {})
        dst[keys[-1]] = src[keys[-1]]
    return out


def stage_config(*stages):
    """The parts of the config that an analysis step depends on (the model and its stages).

    Rules pass this (or a narrower :func:`config_subset`) as ``params: config=...``
    and scripts read ``snakemake.params.config`` (never ``snakemake.config``), so
    that a changed value re-runs exactly the rules that depend on it.
    """
    return config_subset("parameters", "model", *(f"analysis.{s}" for s in stages))


def figure(label):
    """The PDF and PNG outputs of a figure named after the paper's label."""
    return multiext(f"{FIG}/{label}", ".pdf", ".png")
