"""Start-vector readings, the mu_0 reading of the scenario and the basin map.

Against independent computations: a basin point by a direct SciPy LSODA run, the equilibria at a
kept mu_0 by the residual of the model and by the balance's own equilibria, and the per-reading
audit against the paper's outcomes of the manifest.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

from hpu.analysis.operating import operating_point
from hpu.analysis.start_vector import phase_a_basin_map, start_state
from hpu.analysis.transient import ScenarioSettings, equilibria, equilibria_at_mu_0
from hpu.config import ConfigError, load_config
from hpu.model.equations import jacobian, pack, rhs
from hpu.model.params import build_parameters
from hpu.report.audit import load_manifest
from hpu.report.start_vector import start_audit

from .conftest import RESIDUAL_TOL


@pytest.fixture(scope="module")
def model():
    config = load_config()
    return (
        config,
        build_parameters(config),
        ScenarioSettings.from_config(config["analysis"]["transients"], RESIDUAL_TOL),
    )


def test_a_start_of_the_wrong_length_is_named(model):
    _, p, _ = model
    with pytest.raises(ValueError, match=r"analysis\.start_vector\.readings\.short\.state"):
        start_state("short", {"state": [0.0, 1.0]}, 1.0, p)


def test_an_unknown_mu_0_reading_is_refused_naming_the_key():
    with pytest.raises(ConfigError, match=r"model\.reading\.mu_0_phase"):
        load_config(overrides={"model.reading.mu_0_phase": "frozen"})


def test_the_absolute_reading_puts_the_rotor_at_theta_zero(model):
    _, p, _ = model
    x = start_state("absolute", {"state": [0.0] * 9, "angle": "absolute"}, 1.0, p)
    assert p.theta_0 + x[0] == pytest.approx(0.0, abs=1e-15)
    assert x[1] == 0.0


@pytest.mark.parametrize("theta_D0, s0", [(0.0, 1.0), (0.0, 0.0)])
def test_a_basin_point_agrees_with_a_direct_lsoda_run(model, theta_D0, s0):
    """Phase A from (theta_D0, s0, 0, ..., 0): the equilibrium the ensemble names is where SciPy's LSODA ends."""
    config, p, sc = model
    scale = np.asarray(config["analysis"]["solver"]["state_scale"], float)
    _, gamma, duration = sc.phases[0]
    op = operating_point(gamma, p)
    P = pack(p)
    x0 = np.zeros(9)
    x0[:2] = theta_D0, s0
    sol = solve_ivp(lambda _t, x: rhs(x, op.U, op.mu_0, P), (0.0, duration), x0, method="LSODA",
                    jac=lambda _t, x: jacobian(x, op.U, op.mu_0, P), rtol=1e-8, atol=1e-8 * scale)  # fmt: skip
    assert sol.status == 0
    theta_lsoda = float(np.mod(p.theta_0 + sol.y[0, -1], 2 * np.pi))
    point = {"start": theta_D0, "stop": theta_D0, "num": 1}
    row = phase_a_basin_map(p, scale, sc, {"theta_D": point, "s": {"start": s0, "stop": s0, "num": 1}}).iloc[0]
    assert row["settled"] == "equilibrium"
    assert row["equilibrium_theta"] == pytest.approx(theta_lsoda, abs=1e-5)
    assert row["operating"] == (abs(theta_lsoda - p.theta_0) < 1e-3)


def test_a_start_at_or_below_zero_speed_is_refused(model):
    config, p, sc = model
    grid = {"theta_D": {"start": 0.0, "stop": 1.0, "num": 2}, "s": {"start": -1.0, "stop": 0.0, "num": 2}}
    with pytest.raises(ValueError, match=r"analysis\.start_vector\.basin\.s"):
        phase_a_basin_map(p, config["analysis"]["solver"]["state_scale"], sc, grid)


def test_equilibria_at_a_kept_mu_0_solve_the_model(model):
    """At U = 0.89 U_nom with phase A's mu_0: every equilibrium has rhs = 0 at that (U, mu_0); one is the operating branch."""
    _, p, _ = model
    mu_kept = operating_point(1.0, p).mu_0
    U = operating_point(0.89, p).U
    eqs = equilibria_at_mu_0(0.89, mu_kept, p, residual_tol=RESIDUAL_TOL)
    assert eqs
    for e in eqs:
        f = rhs(e["x"], U, mu_kept, pack(p))
        assert np.max(np.abs(f)) < 1e-8 * max(1.0, np.max(np.abs(e["x"])))
    assert sum(e["operating"] for e in eqs) == 1


def test_equilibria_at_the_balance_mu_0_are_the_balances(model):
    _, p, _ = model
    op = operating_point(0.89, p)
    ours = equilibria_at_mu_0(0.89, op.mu_0, p, residual_tol=RESIDUAL_TOL)
    theirs = equilibria(0.89, p, residual_tol=RESIDUAL_TOL)
    assert [e["theta"] for e in ours] == pytest.approx([e["theta"] for e in theirs], abs=1e-9)
    assert [e["operating"] for e in ours] == [e["operating"] for e in theirs]


def test_the_per_reading_audit_counts_only_the_operating_equilibrium():
    """Published outcomes from the manifest (A, C: equilibrium; B: cycle)."""
    manifest = load_manifest("paper/published.yaml")
    df = pd.DataFrame(
        [("printed", "resolved", "A", "equilibrium", False), ("printed", "resolved", "B", "decaying oscillation", False),
         ("printed", "resolved", "C", "equilibrium", False), ("s_zero", "resolved", "A", "equilibrium", True),
         ("s_zero", "resolved", "B", "oscillation", False), ("s_zero", "resolved", "C", "equilibrium", True)],
        columns=["reading", "mu_0_phase", "phase", "settled", "operating"],
    )  # fmt: skip
    audit = start_audit(df, manifest).set_index("reading")
    assert audit.loc["printed", "A"] == "other equilibrium"
    assert audit.loc["printed", "B"] == "decaying oscillation"
    assert not audit.loc["printed", "holds"]
    assert list(audit.loc["s_zero", ["A", "B", "C"]]) == ["equilibrium", "cycle", "equilibrium"]
    assert audit.loc["s_zero", "holds"]


def test_basin_figure_is_legible_at_its_printed_width(tmp_path):
    """Drawn from a small table, no font of the basin figure is below the report's minimum at full width."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from test_figure_style import MIN_PRINTED_PT, includes, printed_min_pt

    from hpu.report.plots import save_figure
    from hpu.report.start_vector import phase_a_basin_figure

    th, ss = np.meshgrid(np.linspace(-3.1, 3.1, 7), np.linspace(-0.5, 1.5, 5), indexing="ij")
    basin = pd.DataFrame({"theta_D0": th.ravel(), "s0": ss.ravel(), "settled": "equilibrium",
                          "operating": (th.ravel() + ss.ravel()) < 0.5})  # fmt: skip
    pdf = tmp_path / "start_vector_basin.pdf"
    save_figure(phase_a_basin_figure(basin, {"printed": (0.0, 1.0), "s_zero": (0.0, 0.0)}), pdf, tmp_path / "b.png")
    assert printed_min_pt(pdf, includes()["start_vector_basin"]) >= MIN_PRINTED_PT - 1e-6
