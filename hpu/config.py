"""Loading and validating ``config.yaml``.

The schema lives in ``workflow/schemas/config.schema.yaml`` and is shared by the
Snakemake workflow (``snakemake.utils.validate``) and by the command line and the
tests (:func:`validate_config`). Errors are one line naming the key, the bad value
and what is allowed.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import jsonschema
import yaml

from hpu.model.readings import schema_fragment

REPO_ROOT = Path(__file__).resolve().parents[1]
SCHEMA_PATH = REPO_ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT_CONFIG = REPO_ROOT / "config.yaml"


class ConfigError(ValueError):
    """A configuration value is missing, of the wrong type, or out of range."""


def load_schema() -> dict:
    """The JSON schema of the configuration; ``model.reading`` comes from the readings registry (hpu.model.readings)."""
    with open(SCHEMA_PATH) as fh:
        schema = yaml.safe_load(fh)
    schema["properties"]["model"]["properties"]["reading"] = schema_fragment()
    return schema


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "<config>"


def _allowed(error: jsonschema.ValidationError) -> str:
    s = error.schema
    v = error.validator
    if v == "type":
        return f"a value of type {s['type']}"
    if v == "enum":
        return "one of " + ", ".join(repr(x) for x in s["enum"])
    if v == "exclusiveMinimum":
        return f"a number > {s['exclusiveMinimum']}"
    if v == "minimum":
        return f"a number >= {s['minimum']}"
    if v == "exclusiveMaximum":
        return f"a number < {s['exclusiveMaximum']}"
    if v == "maximum":
        return f"a number <= {s['maximum']}"
    if v == "minItems":
        return f"a list with at least {s['minItems']} item(s)"
    if v == "additionalProperties":
        return "only the keys " + ", ".join(sorted(s.get("properties", {})))
    if v == "required":
        return "the keys " + ", ".join(s["required"])
    return f"a value satisfying {v}={json.dumps(error.validator_value)}"


def explain(error: jsonschema.ValidationError) -> str:
    """One line naming the key, the bad value and what is allowed."""
    path = list(error.absolute_path)
    if error.validator == "additionalProperties":
        known = set(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - known)
        return f"config key {_key(path + [extra[0]])!s}: unknown key; allowed here: {_allowed(error)}"
    if error.validator == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        return f"config key {_key(path + [missing[0]])}: missing; required here: {_allowed(error)}"
    value = (
        json.dumps(error.instance)
        if not isinstance(error.instance, (dict, list)) or len(str(error.instance)) < 60
        else "..."
    )
    return f"config key {_key(path)}: value {value} is invalid; allowed: {_allowed(error)}"


def validate_config(config: dict) -> dict:
    """Validate ``config`` against the schema and the cross-field rules.

    Returns the config unchanged. Raises :class:`ConfigError` with a one-line
    message on the first problem found (the most specific error first).
    """
    validator = jsonschema.Draft202012Validator(load_schema())
    errors = sorted(validator.iter_errors(config), key=lambda e: (-len(e.absolute_path), str(e.absolute_path)))
    if errors:
        raise ConfigError(explain(errors[0]))
    _check_cross_field(config)
    return config


def _check_cross_field(config: dict) -> None:
    gov = parameter_values(config, "governor")
    if not gov["mu_min"] < gov["mu_max"]:
        raise ConfigError(
            f"config key parameters.governor.mu_min: value {gov['mu_min']} "
            f"must be < parameters.governor.mu_max = {gov['mu_max']}"
        )
    if not gov["rho_o"] < 0.0 < gov["rho_c"]:
        raise ConfigError(
            f"config key parameters.governor.rho_o/rho_c: values {gov['rho_o']}, {gov['rho_c']} "
            "must satisfy rho_o < 0 < rho_c"
        )
    if "consistent" in config["parameters"]:
        con = parameter_values(config, "consistent")
        if not con["mu_min"] < con["mu_max"]:
            raise ConfigError(
                f"config key parameters.consistent.mu_min: value {con['mu_min']} must be < "
                f"parameters.consistent.mu_max = {con['mu_max']}"
            )
    tur = parameter_values(config, "turbine")
    if not tur["p_u"] > tur["p_l"]:
        raise ConfigError(
            f"config key parameters.turbine.p_u: value {tur['p_u']} must be > parameters.turbine.p_l = {tur['p_l']}"
        )


def load_config(path: str | Path | None = None, overrides: dict | None = None) -> dict:
    """Read, override and validate a config file.

    Parameters
    ----------
    path : path-like, optional
        The YAML file; ``config.yaml`` of the repository by default.
    overrides : dict, optional
        Dotted keys and values, e.g. ``{"model.reading.deadband": "respected"}``;
        see :func:`apply_overrides`.
    """
    path = Path(path) if path is not None else DEFAULT_CONFIG
    try:
        with open(path) as fh:
            config = yaml.safe_load(fh)
    except FileNotFoundError:
        raise ConfigError(f"config file {str(path)!r} does not exist") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {str(path)!r} is not valid YAML: {str(exc).splitlines()[0]}") from None
    if not isinstance(config, dict):
        raise ConfigError(f"config file {str(path)!r}: the top level must be a mapping")
    if overrides:
        config = apply_overrides(config, overrides)
    return validate_config(config)


def apply_overrides(config: dict, overrides: dict) -> dict:
    """Return a copy of ``config`` with dotted-key overrides applied.

    A key naming a parameter entry (``parameters.governor.T_c``) sets its ``value``.
    Values given as strings are parsed as YAML scalars (``"8"`` -> 8).
    """
    config = copy.deepcopy(config)
    for dotted, value in overrides.items():
        if isinstance(value, str):
            value = yaml.safe_load(value)
        keys = dotted.split(".")
        node = config
        for depth, k in enumerate(keys):
            if not isinstance(node, dict) or k not in node:
                allowed = ", ".join(sorted(node)) if isinstance(node, dict) else "none (not a mapping)"
                raise ConfigError(f"config key {'.'.join(keys[: depth + 1])}: unknown key; allowed here: {allowed}")
            if depth < len(keys) - 1:
                node = node[k]
        last = keys[-1]
        if isinstance(node[last], dict) and "value" in node[last] and not isinstance(value, dict):
            node[last]["value"] = value
        else:
            node[last] = value
    return config


def expand_set_key(config: dict) -> dict:
    """Apply the ``set`` key of ``snakemake --config set="a.b=1;c.d=x"`` in place.

    Snakemake's ``--config`` accepts top-level identifiers only and parses nested
    values as strings, so dotted overrides travel in one ``set`` entry: ``;``-separated
    ``dotted.key=value`` pairs, applied with :func:`apply_overrides` (a key naming a
    parameter entry sets its ``value``; values are parsed as YAML). Returns ``config``.
    """
    spec = config.pop("set", None)
    if spec is None:
        return config
    pairs = {}
    for item in filter(None, (s.strip() for s in str(spec).split(";"))):
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"config key set: entry {item!r} is not of the form dotted.key=value")
        pairs[key.strip()] = value.strip()
    merged = apply_overrides(config, pairs)
    config.clear()
    config.update(merged)
    return config


def parameter_values(config: dict, group: str) -> dict[str, float]:
    """The ``value`` of every entry in ``config["parameters"][group]``."""
    return {name: entry["value"] for name, entry in config["parameters"][group].items()}
