# Validation of the configuration and the paths shared by all stages.
import glob
import sys
from pathlib import Path

from snakemake.utils import validate

from hpu.config import ConfigError, layered_config, schema_path


def _strict_config():
    """Re-read the files Snakemake loaded (config.yaml, then each --configfile) with hpu's strict
    YAML 1.2 reader (duplicate keys refused), merge --config over them, and validate."""
    if sum(a.startswith(("set=", "--config=set=")) for a in sys.argv) > 1:
        raise ConfigError("--config set=... is given twice; join the overrides with ';' in one set=\"a=1;b=2\"")
    cli_files = [Path(f).absolute() for f in workflow.config_settings.configfiles]
    own = [] if workflow.config_settings.replace_workflow_config else [
        f for f in workflow.configfiles if Path(f).absolute() not in cli_files
    ]
    return layered_config(own + cli_files, dict(workflow.config_settings.config))


try:
    _checked = _strict_config()  # --config set="parameters.governor.T_c=6;model.variant=consistent"
except ConfigError as err:  # one line on stderr, exit status 2 (as the hpu command line)
    print(f"hpu: invalid configuration: {err}", file=sys.stderr)
    sys.exit(2)
config.clear()
config.update(_checked)
validate(config, schema=str(schema_path()))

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
