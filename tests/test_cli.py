"""The hpu console script: answers against the library, JSON, and one-line errors with exit status 2."""

import json

import numpy as np
import pytest

from hpu.analysis.balance import solve_balance
from hpu.analysis.equilibria import find_equilibria
from hpu.cli import main

from .conftest import RESIDUAL_TOL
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
    (["eig", "--gamma", "3"], "out of range; allowed: 0.01 <= gamma <= 2"),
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


def test_equilibria_matches_library(capsys, params):
    code, out, _ = run(capsys, "equilibria", "--gamma", "0.89", "--json")
    got = json.loads(out)["equilibria"]
    ref = find_equilibria(0.89, params, tol=RESIDUAL_TOL)
    assert code == 0 and [r["theta"] for r in got] == pytest.approx([e.theta for e in ref], abs=1e-12)
    assert [r["stable"] for r in got] == [e.stable for e in ref]


def test_hopf_bad_range(capsys):
    code, _, err = run(capsys, "hopf", "--gamma-min", "0.9", "--gamma-max", "0.8")
    assert code == 2 and "--gamma-min 0.9 must be < --gamma-max 0.8" in err


def test_hopf_points_bracket_a_sign_change(capsys, params):
    """Independent check: the critical real part changes sign across each reported gamma."""
    from hpu.analysis.hopf import critical_real_part

    code, out, _ = run(capsys, "hopf", "--gamma-min", "0.8", "--gamma-max", "0.95", "--num", "31", "--json")
    pts = json.loads(out)["hopf_points"]
    assert code == 0 and pts
    for h in pts:
        lo = critical_real_part(h["gamma"] - 1e-4, params, residual_tol=RESIDUAL_TOL)[0]
        hi = critical_real_part(h["gamma"] + 1e-4, params, residual_tol=RESIDUAL_TOL)[0]
        assert lo * hi < 0


def test_simulate_plot_and_json(capsys, tmp_path):
    png = tmp_path / "sim.png"
    code, out, _ = run(capsys, "simulate", "--gamma", "1.0", "--t-end", "20", "--plot", str(png), "--json")
    got = json.loads(out)
    assert (
        code == 0 and png.read_bytes()[:4] == b"\x89PNG" and not png.with_suffix(".pdf").exists()
    )  # only the file given
    assert got["t_end"] == pytest.approx(20.0)
    assert np.isfinite(list(got["final_state"].values())).all()


def test_simulate_rejects_negative_time(capsys):
    with pytest.raises(SystemExit) as info:
        main(["simulate", "--t-end", "-5"])
    assert info.value.code == 2
    assert "--t-end: value -5.0 is out of range" in capsys.readouterr().err


def test_cycle_shows_progress_on_a_terminal(monkeypatch, tmp_path):
    """`hpu cycle` counts the branch orbits on stderr when it is a terminal (as hopf and simulate do)."""
    import io
    import shutil
    import sys
    from pathlib import Path

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    def three_orbits(p, solver, cont, gammas, callback=None):  # stands for the continuation: 3 orbits converge
        for _ in range(3):
            callback(None)
        return [None]

    shutil.copy2(Path(__file__).resolve().parents[1] / "config.yaml", tmp_path / "config.yaml")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("hpu.analysis.cycle_branch.cycles_at_gammas", three_orbits)
    err = Terminal()
    monkeypatch.setattr(sys, "stderr", err)
    assert main(["cycle", "--gamma", "0.88"]) == 2  # no orbit: one line, exit 2
    text = err.getvalue()
    assert "cycle: 3 orbits" in text and "no periodic orbit at gamma = 0.88" in text
