"""The hpu console script: answers, JSON, and one-line errors with exit status 2."""

import json

import numpy as np
import pytest

from hpu.analysis.balance import solve_balance
from hpu.cli import main

from .conftest import cli_run as run


def test_balance_json_matches_library(capsys, params):
    code, out, _ = run(capsys, "balance", "--gamma", "0.9", "--json")
    assert code == 0
    got = json.loads(out)
    assert got["mu_0"] == pytest.approx(solve_balance(0.9 * params.U_nom, params).mu_0, rel=1e-15)


def test_eig_reports_stability_consistently(capsys):
    code, out, _ = run(capsys, "eig", "--gamma", "1.0", "--json")
    got = json.loads(out)
    re = np.array(got["eigenvalues"])[:, 0]
    assert code == 0 and got["stable"] == bool(re.max() < 0)


def test_set_override_is_validated(capsys):
    code, _, err = run(capsys, "eig", "--set", "parameters.governor.T_c=-1")
    assert code == 2
    assert (
        err.strip() == "hpu eig: config key parameters.governor.T_c.value: value -1 is invalid; allowed: a number > 0"
    )


def test_set_override_changes_the_answer(capsys):
    _, a, _ = run(capsys, "eig", "--gamma", "0.88", "--json")
    _, b, _ = run(capsys, "eig", "--gamma", "0.88", "--json", "--set", "model.reading.deadband=respected")
    assert json.loads(a)["eigenvalues"] != json.loads(b)["eigenvalues"]


@pytest.mark.parametrize("argv, fragment", [
    (["eig", "--gamma", "3"], "out of range; allowed: 0 < gamma <= 2"),
    (["eig", "--gamma", "abc"], "'abc' is not a number"),
    (["eig", "--set", "nokey"], "--set: 'nokey' is not of the form key=value"),
    (["eig", "--config", "/nonexistent.yaml"], "does not exist"),
])  # fmt: skip
def test_bad_arguments(capsys, argv, fragment):
    try:
        code = main(argv)  # errors found by hpu itself
    except SystemExit as exc:  # errors found by argparse
        code = exc.code
    _, err = capsys.readouterr()
    assert code == 2
    assert fragment in err
