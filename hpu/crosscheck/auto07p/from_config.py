"""The AUTO-07p cross-check of every reading of ``analysis.auto07p``, from the config."""

from __future__ import annotations

import os
from pathlib import Path

import pandas as pd

from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.crosscheck.auto07p.continuation import AutoSettings
from hpu.crosscheck.auto07p.crosscheck import CrossCheckSettings, crosscheck_tables
from hpu.model.params import build_parameters


def crosscheck_config(config: dict, work: str | os.PathLike) -> dict[str, pd.DataFrame]:
    """:func:`crosscheck_tables` for the readings and settings of ``config["analysis"]["auto07p"]``.

    ``work`` is AUTO-07p's working directory (one subdirectory per reading); hpu's Hopf points are
    searched on ``analysis.stability.hopf`` (its gamma grid and xtol), on equilibria refined to
    ``analysis.stability.residual_tol``.
    """
    sec = config["analysis"]["auto07p"]
    params = {name: build_parameters(apply_overrides(config, ov)) for name, ov in sec["readings"].items()}
    hopf = config["analysis"]["stability"]["hopf"]
    settings = CrossCheckSettings(AutoSettings.from_config(sec), sec["n_gammas"], sec["n_shooting"],
                                  gamma_grid(hopf["gamma_grid"]), hopf["xtol"], dict(sec["shooting"]),
                                  config["analysis"]["stability"]["residual_tol"], dict(sec["agreement"]),
                                  sec["match_gamma"])  # fmt: skip
    return crosscheck_tables(sec["readings"], params, settings, Path(work))
