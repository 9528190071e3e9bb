"""The starts of the hidden-oscillation search (hpu.analysis.hidden), its typed settings and its
pole-slip class (against synthetic rotating angles and an independent SciPy LSODA run)."""

import copy

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

from hpu.analysis.ensemble import WINDOW_SAMPLES, run_to_answer
from hpu.analysis.hidden import (
    POLE_SLIP,
    HiddenSettings,
    classify_hidden,
    hidden_initial_conditions,
    hidden_tasks,
    is_rotating,
    rotation_turns,
)
from hpu.analysis.operating import operating_point
from hpu.analysis.transient import classify_end, equilibria
from hpu.model.equations import jacobian, pack, rhs


def test_settings_and_mapping_give_the_same_starts(base_config, params):
    """The typed settings and the plain mapping (how other analyses call it) name the same starts."""
    hs = HiddenSettings.from_config(base_config)
    mapping = {"s_offsets": list(hs.s_offsets), "slip_offsets": list(hs.slip_offsets),
               "manifold_offset": hs.manifold_offset, "state_scale": hs.state_scale,
               "residual_tol": hs.residual_tol}  # fmt: skip
    a = hidden_initial_conditions(0.92, params, hs, hs.paper_start, [])
    b = hidden_initial_conditions(0.92, params, mapping, hs.paper_start, [])
    assert [(n, near) for n, near, _ in a] == [(n, near) for n, near, _ in b]
    assert all(np.array_equal(x, y) for (_, _, x), (_, _, y) in zip(a, b, strict=True))
    assert hs.tasks() == hidden_tasks(base_config)


def _two_windows(theta_of_t, s_of_t, gap=500.0, width=4.0, n=WINDOW_SAMPLES):
    """A run's end as run_to_answer gives it: two windows ``gap`` s apart, 9 states (the others zero)."""
    t = np.concatenate([np.linspace(1000.0 - width, 1000.0, n), np.linspace(1000.0 + gap - width, 1000.0 + gap, n)])
    X = np.zeros((t.size, 9))
    X[:, 0], X[:, 1] = theta_of_t(t), s_of_t(t)
    return X


def test_a_rotating_angle_is_pole_slipping_and_a_libration_is_not():
    """Synthetic ends: theta_D = omega_0 s_m t (a uniform slip s_m) turns omega_0 s_m 500 / 2 pi times
    between the windows; a libration of 3 rad about a fixed angle (6 rad peak-to-peak) turns 0 times."""
    w0, s_m = 14.954, 2.0e-3
    rot = _two_windows(lambda t: w0 * s_m * t + 0.3 * np.sin(2.0 * t), lambda t: s_m + 0.01 * np.cos(2.0 * t))
    assert rotation_turns(rot) == pytest.approx(w0 * s_m * 500.0 / (2 * np.pi), rel=1e-3)
    assert is_rotating(rotation_turns(rot))
    lib = _two_windows(lambda t: 0.2 + 3.0 * np.sin(2 * np.pi * t / 1.7), lambda t: 0.05 * np.cos(2 * np.pi * t / 1.7))
    assert abs(rotation_turns(lib)) < 0.5 and not is_rotating(rotation_turns(lib))
    assert not is_rotating(rotation_turns(np.full((2 * WINDOW_SAMPLES, 9), np.nan)))


def test_the_search_names_rotating_runs_pole_slipping(base_config, monkeypatch):
    """hidden_chunk with every run ending on a rotating angle (run_to_answer replaced by the synthetic
    end): each row says pole slipping, never oscillation or undecided, and the class is its own."""
    from hpu.analysis import hidden

    w0 = 14.954
    rot = _two_windows(lambda t: w0 * 5e-3 * t, lambda t: 5e-3 + 0.02 * np.sin(3.0 * t))

    def fake(X0, *args, **kwargs):
        return [{"X": rot, "criterion": "t_end", "t_stop": 1500.0, "pole_slip_t": 100.0, "status": 0,
                 "reason": "ok", "n_steps": 1} for _ in X0]  # fmt: skip

    monkeypatch.setattr(hidden, "run_to_answer", fake)
    cfg = copy.deepcopy(base_config)
    cfg["analysis"]["cycles"]["hidden"].update(gamma_grid={"start": 0.92, "stop": 0.92, "num": 1}, chunks=1)
    cfg["analysis"]["cycles"]["hidden"]["deadbands"] = ["neglected"]
    df = pd.DataFrame(hidden.hidden_chunk(cfg, 0, {}))
    assert (df["settled"] == POLE_SLIP).all() and (df["rotation_turns"] > 1).all()
    cls = classify_hidden(df)
    assert cls["class"].tolist() == [POLE_SLIP]
    assert cls["n_starts"].iloc[0] == len(df)


def test_the_largest_speed_offset_does_not_slip_as_scipy_finds(base_config, params):
    """At gamma = 0.80 (the grid's first point, the operating equilibrium stable and quickly reached)
    the start with the largest speed offset of the search settles without a pole slip; SciPy's LSODA
    from the same start over 600 s keeps theta_D within one turn of its start and ends on the same
    winding of the operating equilibrium (a slip would leave it 2 pi away)."""
    hs = HiddenSettings.from_config(base_config)
    g, ds = hs.gammas[0], max(hs.slip_offsets)
    P = pack(params)
    op = operating_point(g, params)
    eqs = equilibria(g, params, P, residual_tol=hs.residual_tol)
    name, near, x0 = next(
        s
        for s in hidden_initial_conditions(g, params, hs, hs.paper_start, [])
        if s[0].endswith(f"_s{ds:+g}") and abs(s[2][0] - next(e for e in eqs if e["operating"])["x"][0]) < 1e-12
    )
    assert not near
    res = run_to_answer(x0[None], hs.t_end, op.U, op.mu_0, P, hs.rtol, hs.rtol * hs.state_scale,
                        [[(e["x"], e["max_re"]) for e in eqs]], hs.state_scale, params.theta_0, hs.osc_tol,
                        hs.eq_tol, events=hs.events.as_dict())[0]  # fmt: skip
    end = classify_end(res["X"], g, params, hs.state_scale, WINDOW_SAMPLES, hs.osc_tol, hs.eq_tol, eqs)
    assert end["settled"] == "equilibrium" and end["operating"]
    assert np.isnan(res["pole_slip_t"]) and not is_rotating(rotation_turns(res["X"]))
    sol = solve_ivp(lambda _t, x: rhs(x, op.U, op.mu_0, P), (0.0, 600.0), x0, method="LSODA",
                    jac=lambda _t, x: jacobian(x, op.U, op.mu_0, P), rtol=1e-8, atol=1e-8 * hs.state_scale)  # fmt: skip
    assert sol.status == 0
    assert np.max(np.abs(sol.y[0] - x0[0])) < 2 * np.pi  # never a whole turn away from the start
    x_op = next(e for e in eqs if e["operating"])["x"]
    assert abs(sol.y[0, -1] - x_op[0]) < 0.1  # back at the operating equilibrium, same winding
    assert abs(res["X"][-1, 0] - x_op[0]) < 0.1


def test_the_report_table_gives_each_outcome_as_ranges_of_the_grid():
    """A constructed search over five gammas: the compact table's ranges, counts and peaks, written out by hand."""
    from hpu.report.cycles import gamma_ranges, hidden_summary, pole_slip_phrase

    grid = [0.80, 0.81, 0.82, 0.83, 0.84]
    cls = [
        "none (equilibria only: theta = 0.9)",
        "self-excited",
        "self-excited",
        POLE_SLIP,
        "none (equilibria only: theta = 0.9)",
    ]
    df = pd.DataFrame({"deadband": "neglected", "gamma": grid, "class": cls, "ptp_s": [0.0, 0.1, 0.2, 0.05, 0.0],
                       "operating_locally_stable": [True, False, False, True, True]})  # fmt: skip
    assert gamma_ranges([0.80, 0.81, 0.83], grid) == "$0.8$--$0.81$, $0.83$"
    t = hidden_summary(df).set_index("outcome")
    assert t.loc["operating equilibrium locally stable", "where"] == "$0.8$, $0.83$--$0.84$"
    assert t.loc["equilibria only", "where"] == "$0.8$, $0.84$" and t.loc["equilibria only", "n_gammas"] == 2
    assert t.loc["self-excited", "where"] == "$0.81$--$0.82$" and t.loc["self-excited", "ptp_s"] == 0.2
    assert t.loc["hidden", "where"] == "none" and t.loc["hidden", "n_gammas"] == 0
    assert t.loc[POLE_SLIP, "where"] == "$0.83$"
    assert pole_slip_phrase(df) == r"runs end rotating (pole slipping) at $\gamma =$ $0.83$ with the deadband neglected"


def test_runs_that_did_not_settle_are_not_counted_as_equilibria_only():
    """At one gamma one run reached an equilibrium and one was still a decaying oscillation at t_end:
    the search does not call that gamma "equilibria only"; it names the run that did not settle, by
    kind, and the report table gives it its own outcome row. A gamma where every run reached an
    equilibrium stays "equilibria only"."""
    from hpu.report.cycles import hidden_summary

    base = {"deadband": "neglected", "start_near_equilibrium": False, "operating_locally_stable": True,
            "cycle_status": "", "cycle_ptp_rel_diff": np.nan, "cycle_amplitude_s": np.nan, "ptp_s": 0.0,
            "equilibrium_theta": 0.9}  # fmt: skip
    runs = [
        {**base, "gamma": 0.80, "start": "a", "settled": "equilibrium"},
        {**base, "gamma": 0.80, "start": "b", "settled": "decaying oscillation", "equilibrium_theta": np.nan},
        {**base, "gamma": 0.81, "start": "a", "settled": "equilibrium"},
        {**base, "gamma": 0.81, "start": "b", "settled": "equilibrium"},
    ]
    cls = classify_hidden(pd.DataFrame(runs))
    at = {g: sorted(c) for g, c in cls.groupby("gamma")["class"]}
    assert at[0.80] == ["not settled at t_end: decaying oscillation (1)"]
    assert at[0.81] == ["none (equilibria only: theta = 0.9000)"]
    t = hidden_summary(cls).set_index("outcome")
    assert t.loc["equilibria only", "where"] == "$0.81$"
    assert t.loc["not settled at t_end", "where"] == "$0.8$"
