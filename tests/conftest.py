"""Shared fixtures: the default config and its parameters."""

from __future__ import annotations

import copy

import pytest

from hpu.config import load_config
from hpu.model.params import build_parameters


@pytest.fixture(scope="session")
def base_config() -> dict:
    """The repository's config.yaml, validated (do not mutate: use ``config``)."""
    return load_config()


@pytest.fixture()
def config(base_config) -> dict:
    """A fresh, mutable copy of the default config."""
    return copy.deepcopy(base_config)


@pytest.fixture(scope="session")
def params(base_config):
    """Parameters of the default readings."""
    return build_parameters(base_config)


def with_reading(config: dict, **reading) -> dict:
    """A copy of ``config`` with some ``model.reading`` entries changed."""
    c = copy.deepcopy(config)
    c["model"]["reading"].update(reading)
    return c


def cli_run(capsys, *argv):
    """Run the hpu console script in-process: (exit code, stdout, stderr)."""
    from hpu.cli import main

    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err
