# Validation of the configuration and the paths shared by all stages.
import glob
import os
import sys
from pathlib import Path

from hpu.config import ConfigError, layered_config
from hpu.fingerprint import CodeIndex, use_keyed_numba_cache, user_cache_dir

# hpu's sources and import graph, read once per invocation; the imports of each module are kept by its
# source hash in the user's cache (shared by checkouts, never written into one)
CODE = CodeIndex(imports_cache=user_cache_dir() / "imports.json")


WORKFLOW_CONFIG = "config.yaml"  # in the working directory, as a `configfile:` would read it


def _strict_config():
    """Read config.yaml, then each --configfile, with hpu's strict YAML 1.2 reader (duplicate keys
    refused), merge --config over them, and validate."""
    if sum(a.startswith(("set=", "--config=set=")) for a in sys.argv) > 1:
        raise ConfigError("--config set=... is given twice; join the overrides with ';' in one set=\"a=1;b=2\"")
    cli_files = [Path(f).absolute() for f in workflow.config_settings.configfiles]
    own = (  # the workflow's own config.yaml (the Snakefile has no `configfile:`), unless replaced or given again
        []
        if workflow.config_settings.replace_workflow_config
        else [f for f in [WORKFLOW_CONFIG] if Path(f).absolute() not in cli_files]
    )
    # a config validated before by the same code is read back from the user's cache (hpu.config.validated_cached)
    cache = (user_cache_dir() / "valid-configs", CODE.of_modules(["hpu.config"]))
    return layered_config(own + cli_files, dict(workflow.config_settings.config), cache)


try:
    _checked = _strict_config()  # --config set="parameters.governor.T_c=6;model.variant=consistent"
except ConfigError as err:  # one line on stderr, exit status 2 (as the hpu command line)
    print(f"hpu: invalid configuration: {err}", file=sys.stderr)
    sys.exit(2)
config.clear()
config.update(_checked)  # validated against hpu/data/config.schema.yaml by layered_config (not again by Snakemake's
# validate, whose pure-Python YAML read of the schema cost half a second of every `snakemake -n`)

RESULTS = "results"
TEX = f"{RESULTS}/tex"
FIG = f"{RESULTS}/figures"
REPORT_PDF = f"{RESULTS}/report/hpu-report.pdf"
# Every generated file the report \inputs; each stage's rule file appends to it (the report rule
# reads it through an input function, once every rule file is included, so their order does not matter).
REPORT_INPUTS = []

# What each rule depends on, passed as its params (Snakemake re-runs a job when one changes).
#   config=view("analysis.stability", "model", ...)   the keys its script reads (parameter
#                                                      entries as values; notes=True: with source/note)
#   parameters=PARAMETERS or built(...)                digests of the Parameters it builds
#   code=...                                           fingerprint of the hpu code the script imports,
#                                                      added to every script rule by add_code_fingerprints
# Scripts read them through hpu.workflow.script_config (a key not in the view is an error).
from hpu.crosscheck.optional import tool_status
from hpu.rule_params import (
    attribution_digest,
    comparison_digest,
    config_view,
    parameters_digest,
    table_entries,
)


def lazy(compute, *args, **kwargs):
    """A param that Snakemake computes when it first needs it (building the DAG), once, not while it
    parses the rule files, so that parsing stays light (a consistent-variant Parameters imports SciPy)."""
    done = []

    def param(wildcards):
        if not done:
            done.append(compute(*args, **kwargs))
        return done[0]

    return param


PARAMETERS = lazy(parameters_digest, config)  # the active readings
# the digests of the attribution's cases and of both variants, computed once for all the rules that share them
# (a consistent Parameters solves for its targets: once per `snakemake -n`, not once per rule)
ATTRIBUTION_DIGESTS = lazy(attribution_digest, config)
VARIANT_DIGESTS = lazy(comparison_digest, config)
use_keyed_numba_cache(CODE)  # NUMBA_CACHE_DIR keyed by the fingerprint of the compiled code and all it calls


def add_code_fingerprints(rules):
    """Add ``params.code``, the fingerprint of the hpu code its script imports, to each script rule.

    Called at the end of the Snakefile, so that every rule of every stage has one.
    """
    for r in rules:
        if r.script and "code" not in r.params.keys():
            script = r.basedir.join(r.script).get_path_or_uri(secret_free=True)
            r.set_params(code=CODE.of_script(script))


def view(*paths, notes=False):
    """The config restricted to the dotted ``paths`` (see hpu.workflow.config_view)."""
    return config_view(config, paths, notes=notes)


def built(**sweep):
    """Digests of the Parameters of the active readings and of each case of ``sweep``.

    Keys are dotted config keys with '.' written as '__' (model__reading__deadband=[...]).
    """
    return lazy(parameters_digest, config, {k.replace("__", "."): v for k, v in sweep.items()})


def built_cases(cases):
    """Digests of the Parameters of each named set of dotted overrides (``{name: {key: value}}``)."""
    return lazy(parameters_digest, config, cases=cases)


from hpu.report.html_captions import figure_captions

# the section of each figure of the report (its captions live in paper/sections/*.tex, once)
FIGURE_SECTIONS = {k: v["section"] for k, v in figure_captions(sorted(glob.glob("paper/sections/*.tex"))).items()}
HTML_CAPTIONS = f"{RESULTS}/report/captions"  # their reStructuredText, for Snakemake's HTML report


def figure(label, in_report=True):
    """The PDF and PNG outputs of a figure named after the paper's label.

    The PNG is marked for Snakemake's HTML report (``snakemake --report``), in the category of its
    section, with the caption of the PDF report (html_captions in report.smk); ``in_report=False`` for a
    figure the report does not include.
    """
    pdf, png = f"{FIG}/{label}.pdf", f"{FIG}/{label}.png"
    return [pdf, report_png(label) if in_report else png]


def report_png(label):
    """The PNG of a figure, marked for Snakemake's HTML report (its section's category, its caption)."""
    section = FIGURE_SECTIONS.get(label, "Other figures")
    caption = f"../../{HTML_CAPTIONS}/{label}.rst"  # relative to workflow/rules
    return report(f"{FIG}/{label}.png", caption=caption, category=section, labels={"figure": label, "section": section})


def report_figures():
    """The labels of the figures the report includes (its inputs results/figures/<label>.pdf; call it
    once every stage is included)."""
    return sorted(
        p[len(FIG) + 1 : -len(".pdf")] for p in REPORT_INPUTS if p.startswith(f"{FIG}/") and p.endswith(".pdf")
    )
