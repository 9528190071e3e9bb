"""Glue between ``workflow/`` and hpu: what each rule depends on, and the script's config.

A rule's ``params`` are what Snakemake compares to decide a re-run, so they hold exactly
what the rule's script reads, and nothing else (``workflow/rules/common.smk``):

- ``config``: a *view* of the config with the script's keys only (:func:`config_view`),
  parameter entries reduced to their ``value`` unless the rule prints sources and notes;
- ``parameters``: digests of the built :class:`~hpu.model.params.Parameters`
  (:func:`parameters_digest`), for rules that call ``build_parameters``; a value the
  active readings do not use (``T_q_pp`` under ``derived: published``) does not change it;
- ``code``: the fingerprint of the hpu code the script runs (:mod:`hpu.fingerprint`).

Scripts stay thin: they call :func:`script_config`, then hpu functions, then the writers
of :mod:`hpu.io`.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import itertools
import json
import logging
import os
import sys
from collections.abc import Iterable, Mapping

from hpu.config import apply_overrides
from hpu.fingerprint import RULE_FINGERPRINT_ENV
from hpu.model.params import build_parameters

#: Keys of a parameter entry that are text for the reader, not numbers for the model.
TEXT_KEYS = ("source", "note", "unit")


class UndeclaredConfigKey(KeyError):
    """A script read a config key its rule does not pass (so a change of it would not re-run the rule)."""


class _Declared(dict):
    """A config view whose missing keys say how to declare them."""

    def __init__(self, data: Mapping, path: str = ""):
        super().__init__(
            {k: _Declared(v, f"{path}{k}.") if isinstance(v, dict) else v for k, v in data.items()}
        )
        self._path = path

    def __missing__(self, key):
        raise UndeclaredConfigKey(
            f"config key {self._path}{key} is not in this rule's params.config; "
            "declare it in the rule's view(...) in workflow/rules/*.smk"
        )

    def __deepcopy__(self, memo):
        return {k: copy.deepcopy(v, memo) for k, v in self.items()}


def _values_only(node):
    """A parameters subtree with each entry reduced to ``{"value": ...}``."""
    if isinstance(node, dict) and "value" in node:
        return {"value": node["value"]}
    if isinstance(node, dict):
        return {k: _values_only(v) for k, v in node.items()}
    return node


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
            node = _values_only(node)
        dst[keys[-1]] = node
    return out


def _digest(obj) -> str:
    blob = json.dumps(obj, sort_keys=True, separators=(",", ":"), default=repr).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def parameters_digest(
    config: dict, sweep: Mapping[str, Iterable] | None = None, cases: Mapping[str, Mapping] | None = None
) -> dict[str, str]:
    """Digests of the :class:`Parameters` a rule builds: the active readings, and each case of ``sweep``.

    ``sweep`` maps dotted config keys to the values a rule runs through (e.g. the readings
    map's ``{"model.reading.flux": [...], ...}``); every combination is built. ``cases``
    names sets of dotted overrides (the AUTO-07p readings). Only the
    built numbers and readings enter a digest, so a change that ``build_parameters`` does
    not see (a ``note``, an unused value) leaves it unchanged.
    """
    out = {"active": _digest(build_parameters(config).to_dict())}
    if sweep:
        keys = list(sweep)
        for combo in itertools.product(*(list(sweep[k]) for k in keys)):
            case = dict(zip(keys, combo, strict=True))
            label = ";".join(f"{k}={v}" for k, v in case.items())
            out[label] = _digest(build_parameters(apply_overrides(config, case)).to_dict())
    for name, overrides in (cases or {}).items():
        out[f"case {name}"] = _digest(build_parameters(apply_overrides(config, dict(overrides))).to_dict())
    return out


def script_config(snakemake) -> dict:
    """The config a script may read: its rule's ``params.config`` view, plus the parameter values if the
    rule declares ``params.parameters`` (the digest of what the values build).

    Checks that the parameters built from the values are the ones whose digest the rule
    recorded, so a script can only use what its rule depends on. Keys outside the view raise
    :class:`UndeclaredConfigKey`. Also sends Python warnings and logging of the script to
    the rule's log file, and exports the rule's code fingerprint for :mod:`hpu.io`.
    """
    if snakemake.log:
        handler = logging.FileHandler(snakemake.log[0], mode="w")
        logging.basicConfig(level=logging.INFO, handlers=[handler], force=True)
        logging.captureWarnings(True)
    params = snakemake.params
    code = _param(params, "code")
    if code:
        os.environ[RULE_FINGERPRINT_ENV] = str(code)
    cfg = copy.deepcopy(dict(_param(params, "config") or {}))
    digest = _param(params, "parameters")
    if digest:
        values = _values_only(snakemake.config["parameters"])
        for group, entries in values.items():
            cfg.setdefault("parameters", {}).setdefault(group, {})
            for name, entry in entries.items():
                cfg["parameters"][group].setdefault(name, entry)
        built = _digest(build_parameters(cfg).to_dict())
        if built != digest["active"]:
            raise RuntimeError(
                f"rule {snakemake.rule}: the parameters built from the config ({built}) differ from the "
                f"ones its params recorded ({digest['active']}); re-run snakemake"
            )
    return _Declared(cfg)


def _param(params, name: str):
    """A named rule param, or None (``snakemake.params`` is a Namedlist)."""
    try:
        return getattr(params, name)
    except AttributeError:
        return None


@contextlib.contextmanager
def stdout_to_log(snakemake):
    """Redirect stdout and stderr to the rule's log within the block."""
    if not snakemake.log:
        yield
        return
    with open(snakemake.log[0], "a") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        yield
    sys.stdout.flush()
