"""The readings map: intervals, chunking, cases."""

import numpy as np
import pytest
from scipy.optimize import brentq

from hpu.analysis.operating import instability_intervals
from hpu.analysis.readings_map import (
    DYNAMICS_ONLY,
    POINTS,
    case_overrides,
    evaluation_point,
    map_cases,
    run_case,
    run_cases,
    summarize,
)
from hpu.config import load_config

from .conftest import HOPF_STEPS, RESIDUAL_TOL

SPEC = {
    "flux": ["printed", "closed_form"],
    "deadband": ["respected", "neglected"],
    "inertia": ["J", "base_power"],
    "derived": ["published"],
    "T_c": [6.0, 8.0],
    "sigma": [1.0],
    "points": list(POINTS),
}


def _parameters_of(cfg):
    from hpu.config import apply_overrides
    from hpu.model.params import build_parameters

    return lambda case: build_parameters(apply_overrides(cfg, case_overrides(case)))


def test_instability_intervals_from_alpha():
    g = np.linspace(0.0, 1.0, 11)
    alpha = -(g - 0.25) * (g - 0.55)  # positive on (0.25, 0.55)
    ((lo, hi),) = instability_intervals(g, alpha)
    assert lo == pytest.approx(0.25, abs=0.01) and hi == pytest.approx(0.55, abs=0.01)
    # with the function itself, the endpoints are its roots
    ((lo, hi),) = instability_intervals(
        g, alpha, root=lambda a, b: brentq(lambda x: -(x - 0.25) * (x - 0.55), a, b, xtol=1e-12)
    )
    assert lo == pytest.approx(0.25, abs=1e-10) and hi == pytest.approx(0.55, abs=1e-10)
    assert instability_intervals(g, -np.ones(11)) == []
    assert summarize(instability_intervals(g, np.ones(11)), g)["verdict"] == "all_unstable"


def test_instability_intervals_from_flags():
    g = np.linspace(0.0, 1.0, 11)
    f = (g > 0.25) & (g < 0.55)
    assert instability_intervals(g, f) == [(pytest.approx(0.25), pytest.approx(0.55))]


def test_every_combination_is_one_case():
    cases = map_cases(SPEC)
    combos = {(c["flux"], c["deadband"], c["inertia"], c["T_c"], c["sigma"], c["point"]) for c in cases}
    assert len(combos) == len(cases)
    assert len(cases) == np.prod([len(v) for v in SPEC.values()])
    assert [c["case"] for c in cases] == list(range(len(cases)))


def test_other_derived_readings_only_at_their_points():
    """The configured derived reading at every point, the other at derived_points only: 16 x 6 + 16 x 1 cases."""
    spec = {**SPEC, "derived": ["published", "recomputed"], "derived_points": ["refined"]}
    cases = map_cases(spec, include={"derived": "published"})
    other = [c for c in cases if c["derived"] == "recomputed"]
    assert {c["point"] for c in other} == {"refined"}
    assert len(other) == 16 and len(cases) == 16 * len(POINTS) + 16
    # the configured reading decides which one is complete
    flipped = map_cases(spec, include={"derived": "recomputed"})
    assert {c["point"] for c in flipped if c["derived"] == "published"} == {"refined"}


def test_empty_list():
    with pytest.raises(ValueError, match="readings_map.T_c"):
        map_cases({**SPEC, "T_c": []})


def test_default_case_matches_hopf_points():
    from hpu.analysis.hopf import find_hopf_points
    from hpu.model.params import build_parameters

    cfg = load_config()
    g = np.linspace(0.84, 0.92, 17)
    case = {
        "flux": "closed_form",
        "deadband": "neglected",
        "inertia": "J",
        "derived": "published",
        "case": 0,
        "point": "refined",
        "T_c": cfg["parameters"]["governor"]["T_c"]["value"],
        "sigma": cfg["parameters"]["governor"]["sigma"]["value"],
    }
    row = next(r for r in run_case(case, g, _parameters_of(cfg), RESIDUAL_TOL) if r["method"] == "eig")
    hps = find_hopf_points(build_parameters(cfg), g, xtol=1e-6, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    # linear interpolation on a grid of step 0.005 against Brent to 1e-6
    assert row["gamma_1"] == pytest.approx(hps[0].gamma, abs=5e-4)
    assert row["gamma_2"] == pytest.approx(hps[1].gamma, abs=5e-4)


def test_printed_closed_forms_give_one_wide_interval_by_both_methods():
    """The footnote's "Routh-Hurwitz on the raw Jacobian": at the point built from every printed
    closed form, eig and Routh-Hurwitz give the same single interval (to the grid step), which
    overlaps the published [0.84, 1.17]. Whether it matches to the printed digits is the audit's
    verdict (claim interval_rh_raw of paper/published.yaml), not asserted here."""
    from pathlib import Path

    from hpu.report.audit import published_claims

    raw = published_claims(Path(__file__).resolve().parents[1] / "paper" / "published.yaml")["interval_rh_raw"]
    cfg = load_config()
    g = np.linspace(0.80, 1.20, 81)
    case = {
        "flux": "closed_form", "deadband": "neglected", "inertia": "J", "derived": "published", "case": 0,
        "point": "printed_all",
        "T_c": cfg["parameters"]["governor"]["T_c"]["value"], "sigma": cfg["parameters"]["governor"]["sigma"]["value"],
    }  # fmt: skip
    rows = run_case(case, g, _parameters_of(cfg), RESIDUAL_TOL)
    step = g[1] - g[0]
    for row in rows:
        assert row["n_intervals"] == 1
        assert row["gamma_1"] < raw["value"][1] and row["gamma_2"] > raw["value"][0]
    assert abs(rows[0]["gamma_1"] - rows[1]["gamma_1"]) <= step
    assert abs(rows[0]["gamma_2"] - rows[1]["gamma_2"]) <= step


def test_unrefined_points_do_not_read_the_dynamics_only_parameters():
    """What lets the map share its unrefined evaluation points: changing T_c, sigma and the inertia
    reading (T_J) changes none of them, bit for bit, at gammas inside and outside the balance's range."""
    from hpu.config import apply_overrides
    from hpu.model.params import build_parameters

    cfg = load_config()
    p = build_parameters(cfg)
    q = build_parameters(apply_overrides(cfg, {"parameters.governor.T_c": 1.0, "parameters.governor.sigma": 2.0,
                                               "model.reading.inertia": "base_power"}))  # fmt: skip
    assert {k for k, v in p.to_dict().items() if q.to_dict()[k] != v} == set(DYNAMICS_ONLY)
    for point in set(POINTS) - {"refined"}:
        for g in (0.3, 0.6, 0.88, 1.0, 1.25, 2.0):
            (x, U, mu_0, st), (y, V, nu_0, su) = (
                evaluation_point(g, p, point, RESIDUAL_TOL),
                evaluation_point(g, q, point, RESIDUAL_TOL),
            )
            assert (st, U, mu_0) == (su, V, nu_0) and x.tobytes() == y.tobytes(), (point, g)


def test_shared_evaluation_points_give_the_rows_of_separate_cases():
    cfg = load_config()
    cases = map_cases(SPEC)
    g = np.linspace(0.8, 1.0, 9)
    separate = [row for case in cases for row in run_case(case, g, _parameters_of(cfg), RESIDUAL_TOL)]
    # no case at the governor (0, 0): no end is refined, as in the separate runs
    assert repr(run_cases(cases, g, _parameters_of(cfg), RESIDUAL_TOL, (0.0, 0.0), 1e-6)) == repr(separate)


def test_refined_ends_at_the_configured_governor_are_the_hopf_points():
    """At the configured governor the map's ends of the refined point are bisected on each method's
    verdict; they must agree with the Hopf points that Brent's method finds on the critical real
    part (hpu.analysis.hopf, an independent root finder), to the bisection's bracket. The other
    governor keeps the grid's ends, which miss them by up to half a grid step."""
    from hpu.analysis.hopf import find_hopf_points
    from hpu.model.params import build_parameters

    cfg = load_config()
    gov = cfg["parameters"]["governor"]
    T_c, sigma = float(gov["T_c"]["value"]), float(gov["sigma"]["value"])
    xtol = float(cfg["analysis"]["stability"]["readings_map"]["edge_xtol"])
    case = {"flux": "closed_form", "deadband": "neglected", "inertia": "J", "derived": "published",
            "point": "refined"}  # fmt: skip
    cases = [dict(case, T_c=T_c, sigma=sigma, case=0), dict(case, T_c=T_c * 1.001, sigma=sigma, case=1)]
    g = np.linspace(0.80, 0.96, 33)
    rows = run_cases(cases, g, _parameters_of(cfg), RESIDUAL_TOL, (T_c, sigma), xtol)
    hopf = sorted(
        h.gamma for h in find_hopf_points(build_parameters(cfg), g, xtol=1e-12, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    )
    assert len(hopf) == 2
    for r in rows:
        if r["case"] == 0:
            assert r["edges"] == "bisection"
            assert r["gamma_1"] == pytest.approx(hopf[0], abs=xtol) and r["gamma_2"] == pytest.approx(hopf[1], abs=xtol)
        else:
            assert r["edges"] in ("midpoint", "interpolated")
    rh = next(r for r in rows if r["case"] == 1 and r["method"] == "routh_hurwitz")
    assert max(abs(rh["gamma_1"] - hopf[0]), abs(rh["gamma_2"] - hopf[1])) > 10 * xtol
