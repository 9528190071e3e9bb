"""What a workflow rule depends on: the params that make Snakemake re-run exactly what changed.

A rule's ``params`` are what Snakemake compares to decide a re-run, so they hold what the
rule's script reads, and nothing else (``workflow/rules/common.smk`` calls these):

- ``config``: a *view* of the config with the script's keys only (:func:`config_view`),
  parameter entries reduced to their ``value`` unless the rule prints sources and notes;
- ``parameters``: digests of the built :class:`~hpu.model.params.Parameters`
  (:func:`parameters_digest`), for rules that call ``build_parameters``: a value the active
  readings do not use (``S_b`` under ``inertia: J``) does not change them. A rule that builds
  other cases (the attribution's, the codim-2 readings, both variants) has the digests of
  exactly those cases (:func:`attribution_digest`, :func:`comparison_digest`);
- the parameter tables view only the entries they print (:func:`table_entries`);
- ``code``: the fingerprint of the hpu code the script runs (:mod:`hpu.fingerprint`).

The scripts read them back through :func:`hpu.workflow.script_config`.

Snakemake computes them at every invocation (``snakemake -n`` too), so this module imports the
config and the model layer only: no analysis, no numba, no SciPy. A digest covers what the
Parameters of a rule's cases are built from; how an analysis combines them is its code, which
its ``code`` fingerprint covers.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
from collections.abc import Iterable, Mapping

from hpu.config import apply_overrides, parameter_values
from hpu.model.consistent import consistent_inputs, variant_config
from hpu.model.params import build_parameters, faithful_parameters
from hpu.workflow import values_only


def config_view(config: Mapping, paths: Iterable[str], notes: bool = False) -> dict:
    """The config restricted to the dotted ``paths`` (``"analysis.stability"``, ``"parameters.governor.T_c"``).

    Parameter entries keep only their ``value`` unless ``notes`` is true (the rules that
    print sources and notes). The result has the shape of the config, so scripts index it
    as before.
    """
    out: dict = {}
    for path in paths:
        src, dst = config, out
        keys = path.split(".")
        for k in keys[:-1]:
            src = src[k]
            dst = dst.setdefault(k, {})
        node = copy.deepcopy(src[keys[-1]])
        if keys[0] == "parameters" and not notes:
            node = values_only(node)
        dst[keys[-1]] = node
    return out


def table_entries(config: Mapping, groups: Iterable[str], assumed: bool) -> list[str]:
    """Dotted keys of the parameter entries of ``groups`` that a parameter table prints.

    ``assumed``: the entries the paper leaves open (the assumptions table), else the printed
    ones (Tables 1 and 2); see :func:`hpu.report.tables.group_table`.
    """
    return [
        f"parameters.{g}.{name}"
        for g in groups
        for name, entry in config["parameters"][g].items()
        if entry["source"].lower().startswith("assumption") == assumed  # hpu.report.tables.is_assumption
    ]


def _digest(obj) -> str:
    blob = json.dumps(obj, sort_keys=True, separators=(",", ":"), default=repr).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def _built(config: dict) -> dict:
    """What the Parameters of ``config`` are: the built faithful Parameters, or for the consistent variant
    what it is built from (the faithful dict and :func:`hpu.model.consistent.consistent_inputs`; building it
    solves for the rated point, which would import SciPy at every `snakemake -n`)."""
    if config["model"].get("variant", "faithful") == "consistent":
        return {"faithful": faithful_parameters(config), "consistent": consistent_inputs(config)}
    return build_parameters(config).to_dict()


def parameters_digest(
    config: dict, sweep: Mapping[str, Iterable] | None = None, cases: Mapping[str, Mapping] | None = None
) -> dict[str, str]:
    """Digests of the :class:`Parameters` a rule builds: the active readings, and each case of ``sweep``.

    ``sweep`` maps dotted config keys to the values a rule runs through (e.g. the readings
    map's ``{"model.reading.flux": [...], ...}``); every combination is built. ``cases``
    names sets of dotted overrides (the AUTO-07p readings). Only the
    built numbers and readings enter a digest, so a change that ``build_parameters`` does
    not see (a ``note``, an unused value) leaves it unchanged; a consistent case's digest is
    that of what it is built from (:func:`_built`).
    """
    out = {"active": _digest(_built(config))}
    if sweep:
        keys = list(sweep)
        for combo in itertools.product(*(list(sweep[k]) for k in keys)):
            case = dict(zip(keys, combo, strict=True))
            label = ";".join(f"{k}={v}" for k, v in case.items())
            out[label] = _digest(_built(apply_overrides(config, case)))
    for name, overrides in (cases or {}).items():
        out[f"case {name}"] = _digest(_built(apply_overrides(config, dict(overrides))))
    return out


def attribution_digest(config: dict) -> dict[str, str]:
    """Digests of what the attribution's cases are built from (:func:`hpu.analysis.attribution.case_parameters`).

    Each case is the faithful Parameters of a reading (none, or one of ``analysis.attribution.readings``)
    with changes of the consistent mapping applied (:func:`hpu.model.consistent.apply_changes`): its
    inputs are, per reading, the built Parameters, the faithful parameter dict and what the consistent
    targets are computed from (:func:`hpu.model.consistent.consistent_inputs`). Which changes each case
    applies is the analysis's code.
    """
    out = {}
    extra = config["analysis"]["attribution"]["readings"]
    for label, reading in [("none", {}), *((f"{k}={v}", {k: v}) for k, v in extra.items())]:
        cfg = copy.deepcopy(config)
        cfg["model"]["variant"] = "faithful"
        cfg["model"]["reading"].update(reading)
        built = {
            "parameters": build_parameters(cfg).to_dict(),
            "faithful": faithful_parameters(cfg),
            "targets": consistent_inputs(cfg),
        }
        out[f"reading {label}"] = _digest(built)
    return out


def comparison_digest(config: dict) -> dict[str, str]:
    """Digests of what the comparison of the variants builds: both Parameters and the inputs of the
    consistent summary (:func:`hpu.analysis.consistent.consistent_summary`: the consistent targets' inputs,
    the generator's and the derived values, the ``derived`` reading)."""
    out = {v: _digest(_built(variant_config(config, v))) for v in ("faithful", "consistent")}
    cfg = variant_config(config, "consistent")
    summary = {
        "targets": consistent_inputs(cfg),
        "generator": parameter_values(cfg, "generator"),
        "derived": parameter_values(cfg, "derived"),
        "reading": cfg["model"]["reading"]["derived"],
    }
    return out | {"summary": _digest(summary)}
