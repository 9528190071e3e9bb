"""Bad input: a non-physical parameter, and corrupt results files given to figure and audit steps.

(Bad types, out-of-range values, unknown keys and empty grids: tests/test_config.py; the same
through snakemake --config: tests/test_e2e.py; bad CLI arguments: tests/test_cli*.py.)
"""

import numpy as np
import pandas as pd
import pytest

from hpu.analysis.balance import balance_table, solve_balance
from hpu.io import ResultsFileError, read_table


def test_unsolvable_balance_is_a_status_row_not_a_crash(params):
    """k a million times larger with mu_min = 0.5: M_T(mu_min) exceeds every M_G(U, theta)."""
    p = params.replace(k=params.k * 1e6, mu_min=0.5)
    sol = solve_balance(p.U_nom, p)
    assert sol.status == "no theta balances M_T(mu clamped)" and sol.saturated == "mu_min"
    assert np.isnan(sol.theta)
    df = balance_table([0.5, 1.0], p)
    assert len(df) == 2 and (df["status"] != "ok").all()


def test_figure_script_rejects_corrupt_results(tmp_path):
    """A figure reads its results through hpu.io.read_table, which names the file and the problem."""
    bad = tmp_path / "amplitude.csv"
    bad.write_text("gamma,period\n0.88,\n\x00\x00garbage")
    with pytest.raises(ResultsFileError, match=r"amplitude\.csv.*lacks column\(s\) \['amplitude_s'\]"):
        read_table(bad, required=("gamma", "amplitude_s"))
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    with pytest.raises(ResultsFileError, match=r"empty\.csv' is unreadable"):
        read_table(empty)


def test_truncated_parquet_is_reported(tmp_path):
    good = tmp_path / "ts.parquet"
    pd.DataFrame({"t": [0.0, 1.0], "s": [0.0, 1e-3]}).to_parquet(good)
    cut = tmp_path / "cut.parquet"
    cut.write_bytes(good.read_bytes()[:20])
    with pytest.raises(ResultsFileError, match=r"cut\.parquet' is unreadable"):
        read_table(cut)
