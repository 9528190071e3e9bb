"""Macros and tables of the stability sections (operating modes, local analysis) of the report.

:func:`stability_tex` reads the stability stage's results files and returns the text of
``macros_stability.tex`` and of the Hopf, printed-Jacobian, linearization and readings tables.
The default reading is the configured one (``config["model"]["reading"]``), never a literal.
"""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pandas as pd

from hpu.analysis.readings_map import interval_error
from hpu.io import read_table
from hpu.model.readings import MAP_AXES, default_mask
from hpu.report.manifest import published_claims
from hpu.report.stability_figures import INERTIA_TEX, METHOD_WORDS
from hpu.report.tables import texify
from hpu.report.tex import TeX, count_noun, escape, fmt, macros, tabular

#: the flux readings in words (the codes are config.yaml's)
FLUX_WORDS = {"closed_form": "closed-form", "printed": "printed"}
#: the reading axes of the readings map besides ``derived`` (which the map evaluates at fewer points)
MAP_READINGS = tuple(a for a in MAP_AXES if a != "derived")


def _interval_text(value) -> str:
    return "[" + ", ".join(f"{float(x):.2f}" for x in value) + "]"


def _derived_axis_macros(rm_all: pd.DataFrame, reading: dict, T0: float, S0: float, tol: float) -> dict:
    """Macros of the readings map's derived axis (model.reading.derived): the case counts of each
    derived reading and, for the other derived reading at the configured flux, deadband and inertia
    (refined equilibrium, eig), its interval at the configured T_c and sigma and the largest unstable T_c/sigma."""
    v = {}
    own = rm_all["derived"] == reading["derived"]
    other = rm_all[~own]
    v["rm_n_cases_all"] = int(rm_all["case"].nunique())
    v["rm_n_cases_other_derived"] = int(other["case"].nunique())
    v["rm_other_derived"] = "none" if other.empty else ", ".join(sorted(other["derived"].unique()))
    v["rm_other_derived_points"] = ", ".join(sorted(other["point"].unique())) or "none"
    same = np.ones(len(other), dtype=bool)
    for key in MAP_READINGS:
        same &= (other[key].astype(str) == str(reading[key])).to_numpy()
    d = other[same & (other["point"] == "refined").to_numpy() & (other["method"] == "eig").to_numpy()]
    at = d[np.isclose(d["T_c"], T0) & np.isclose(d["sigma"], S0)]
    v["rm_od_one"] = float(at["gamma_1"].iloc[0]) if len(at) else float("nan")
    v["rm_od_two"] = float(at["gamma_2"].iloc[0]) if len(at) else float("nan")
    unst = d[np.isfinite(d["gamma_1"])]
    v["rm_od_ratio_max"] = f"{(unst['T_c'] / unst['sigma']).max():g}" if len(unst) else "--"
    v["rm_ratio_grid_max"] = f"{(rm_all['T_c'] / rm_all['sigma']).max():g}"
    # the other deadband treatment (flux and inertia as configured), other derived reading, refined, eig
    same_fi = np.ones(len(other), dtype=bool)
    for key in ("flux", "inertia"):
        same_fi &= (other[key].astype(str) == str(reading[key])).to_numpy()
    e = other[same_fi & (other["deadband"] != reading["deadband"]).to_numpy() & (other["point"] == "refined").to_numpy()
              & (other["method"] == "eig").to_numpy()]  # fmt: skip
    e = e[np.isclose(e["T_c"], T0) & np.isclose(e["sigma"], S0)]
    one, two = (float(e["gamma_1"].iloc[0]), float(e["gamma_2"].iloc[0])) if len(e) else (np.nan, np.nan)
    v["rm_od_db_sentence"] = (
        f"With the deadband {e['deadband'].iloc[0]} instead it is still unstable, on [{fmt(one)}, {fmt(two)}]."
        if np.isfinite(one)
        else "With the other deadband treatment it is stable."
    )
    groups = other[(other["point"] == "refined") & (other["method"] == "eig")].groupby(list(MAP_READINGS))
    v["rm_od_n_readings"] = int(groups.ngroups)
    v["rm_od_n_unstable_readings"] = int(groups["gamma_1"].apply(lambda g: bool(np.isfinite(g).any())).sum())
    v["rm_od_n_hits"] = int(((other["err_lsq"] <= tol) | (other["err_raw"] <= tol)).sum())
    n = v["rm_od_n_hits"]
    v["rm_od_hits_sentence"] = (
        "None of its rows is within tolerance of a published interval."
        if n == 0
        else f"{count_noun(n, 'row', 'rows').capitalize()} of it {'is' if n == 1 else 'are'} within tolerance "
        "of a published interval (listed in the readings table)."
    )
    return v


def _settings_macros(cfg: dict, lsq: tuple, raw: tuple, tol: float) -> dict:
    """The settings the section quotes and the published intervals with their tolerance."""
    v = {}
    st = cfg["analysis"]["stability"]
    v["set_residual_tol"] = st["residual_tol"]
    v["set_xtol"] = st["hopf"]["xtol"]
    v["set_control_eps"] = st["linearization"]["control_eps"]
    v["set_h_forms"] = st["hopf"]["h_forms"]
    v["set_rm_gamma_start"] = st["readings_map"]["gamma_grid"]["start"]
    v["set_rm_gamma_stop"] = st["readings_map"]["gamma_grid"]["stop"]
    v["set_rm_gamma_step"] = (
        st["readings_map"]["gamma_grid"]["stop"] - st["readings_map"]["gamma_grid"]["start"]
    ) / max(st["readings_map"]["gamma_grid"]["num"] - 1, 1)
    v["set_rm_edge_xtol"] = st["readings_map"]["edge_xtol"]
    v["set_Tc"] = cfg["parameters"]["governor"]["T_c"]["value"]
    v["set_sigma"] = cfg["parameters"]["governor"]["sigma"]["value"]
    v["set_chunks"] = st["readings_map"]["chunks"]
    v["pub_lsq_one"], v["pub_lsq_two"] = lsq
    v["pub_raw_one"], v["pub_raw_two"] = raw
    v["pub_tol"] = tol
    return v


def _equilibria_macros(eq: pd.DataFrame, put: pd.DataFrame) -> dict:
    """The equilibria over gamma (refined) and the putative ones of the printed closed form."""
    v = {}
    ok = eq[eq["status"] == "ok"]
    counts = ok.groupby("gamma").size().reindex(sorted(eq["gamma"].unique()), fill_value=0)
    v["eq_n_gamma"] = int(len(counts))
    v["eq_count_min"], v["eq_count_max"] = int(counts.min()), int(counts.max())
    four = counts[counts == 4]
    v["eq_four_from"] = float(four.index.min()) if len(four) else float("nan")
    v["eq_max_residual"] = float(ok["residual"].max())
    v["eq_n_not_converged"] = int((eq["status"] == "not_converged").sum())
    v["eq_op_unstable_n"] = int(((ok["index"] == 0) & (ok["stability"] == "unstable")).sum())
    others = ok[ok["index"] > 0]
    v["eq_others_n"] = int(len(others))
    v["eq_others_stable_n"] = int((others["stability"] == "stable").sum())
    stab_others = others[others["stability"] == "stable"]
    v["eq_others_stable_theta_min"] = float(stab_others["theta"].min()) if len(stab_others) else float("nan")
    v["eq_others_stable_theta_max"] = float(stab_others["theta"].max()) if len(stab_others) else float("nan")
    # the putative (printed closed-form) equilibria
    put_others = put[put["index"] > 0]
    v["put_n"] = int(len(put))
    v["put_others_n"] = int(len(put_others))
    v["put_others_stable_n"] = int((put_others["stability"] == "stable").sum())
    v["put_residual_min"] = float(put["residual"].min()) if len(put) else float("nan")
    put_op = put[put["index"] == 0]
    v["put_op_unstable_n"] = int((put_op["stability"] == "unstable").sum())
    v["put_count_sentence"] = _count_difference(counts, put.groupby("gamma").size())
    return v


def _count_difference(refined: pd.Series, putative: pd.Series) -> str:
    """The sentence that says where the printed closed forms give another number of points than the model."""
    putative = putative.reindex(refined.index, fill_value=0)
    differ = refined[refined != putative].index
    if not len(differ):
        return TeX("They are as many as the model's equilibria at every $\\gamma$.")
    n = int((refined - putative).sum())
    where = "; ".join(
        f"{int(putative[g])} at $\\gamma={fmt(g)}$, where the model has {int(refined[g])}" for g in differ
    )
    more = "fewer" if n > 0 else "more"
    return TeX(f"The printed closed forms give {count_noun(abs(n), 'point', 'points')} {more} than the model: {where}.")


def _hopf_macros(hopf: pd.DataFrame, no_hopf: str, cfg: dict, lsq: tuple, tol: float) -> dict:
    """The Hopf points of the grid, their participation and the interval against the published one."""
    v = {}
    v["hopf_n"] = int(len(hopf))
    for i in (1, 2):  # defaults where fewer Hopf points exist
        for k in ("gamma", "omega", "period", "dre", "lone"):
            v[f"hopf_{i}_{k}"] = float("nan")
        v[f"hopf_{i}_crit"] = "--"
        v[f"hopf_{i}_amp_ratio"], v[f"hopf_{i}_amp_alpha"] = float("nan"), float("nan")
    v["hopf_err"], v["hopf_reproduced"] = float("nan"), "not reproduced (fewer than two Hopf points)"
    if not len(hopf):
        v["hopf_reproduced"] = f"not reproduced: no Hopf point ({no_hopf})"
    # one sentence on the Hopf points of the grid, for any count
    v["hopf_sentence"] = (
        f"No Hopf point: {no_hopf}." if not len(hopf)
        else "One Hopf point." if len(hopf) == 1 else f"{len(hopf)} Hopf points."
    )  # fmt: skip
    for i, (_, h) in enumerate(hopf.iterrows(), start=1):
        v[f"hopf_{i}_gamma"], v[f"hopf_{i}_omega"], v[f"hopf_{i}_period"] = h["gamma"], h["omega"], h["period"]
        v[f"hopf_{i}_dre"], v[f"hopf_{i}_lone"], v[f"hopf_{i}_crit"] = h["dRe_dgamma"], h["l1"], h["criticality"]
        if "amp_check_ratio" in hopf.columns:  # normal-form / shooting peak-to-peak s at small alpha
            v[f"hopf_{i}_amp_ratio"], v[f"hopf_{i}_amp_alpha"] = h["amp_check_ratio"], h["amp_check_alpha"]
    if len(hopf) and "pf_theta_D" in hopf.columns:
        h0 = hopf.iloc[0]
        for n in ("theta_D", "s", "psi_d", "psi_q", "mu_D"):
            v[f"hopf_pf_{n}"] = float(h0[f"pf_{n}"])
    v["omega_0"] = (
        float(cfg["parameters"]["generator"]["f"]["value"])
        * 2
        * np.pi
        / float(cfg["parameters"]["generator"]["p"]["value"])
    )
    v["pub_lsq_centre"] = 0.5 * (float(lsq[0]) + float(lsq[1]))
    v["pub_lsq_width"] = float(lsq[1]) - float(lsq[0])
    v["hopf_centre"], v["hopf_width_err"] = float("nan"), float("nan")
    if len(hopf) >= 2:
        g1, g2 = float(hopf["gamma"].iloc[0]), float(hopf["gamma"].iloc[-1])
        v["hopf_err"] = interval_error(g1, g2, lsq)
        v["hopf_reproduced"] = "reproduced" if v["hopf_err"] <= tol else "not reproduced"
        # the fit of T_c sets the width (its distance from the published width); the centre is what it leaves free
        v["hopf_centre"], v["hopf_width_err"] = 0.5 * (g1 + g2), abs((g2 - g1) - v["pub_lsq_width"])
    return v


def _linearization_macros(lin: pd.DataFrame, pj: pd.DataFrame) -> dict:
    """The linearizations against the Jacobian and the printed Jacobian entry by entry."""
    v = {}
    for name, key in (
        ("control.linearize", "ctrl"),
        ("control.linearize scaled", "ctrlscaled"),
        ("printed j_ik (S J S)", "printed"),
    ):
        d = lin[lin["method"] == name]
        v[f"lin_{key}_re_err_max"] = float(d["lambda_re_error"].max())
        v[f"lin_{key}_entry_err_max"] = float(d["max_rel_entry_error"].max())
    ref = lin[lin["method"] == "control.linearize"]
    v["lin_crit_re_abs_min"] = float(ref["lambda_ref_re"].abs().min())
    v["pj_n_entries"] = int(len(pj))
    v["pj_n_sign"] = int((pj["status"] == "sign").sum())
    v["pj_n_differs"] = int(pj["status"].isin(["differs", "missing_in_paper", "extra_in_paper"]).sum())
    v["pj_equal_max_rel"] = float(pj.loc[pj["status"] == "equal", "rel_diff"].max())
    v["pj_gamma"] = float(pj["gamma"].iloc[0])
    return v


def _routh_macros(rh: pd.DataFrame, boundaries) -> dict:
    """Routh--Hurwitz against the eigenvalues: verdicts and boundaries."""
    v = {}
    v["rh_n"] = int(len(rh))
    v["rh_decades_max"] = float(rh["coeff_decades"].max())
    v["rh_float_disagree"] = int((rh["eig_unstable"] != rh["rh_float_unstable"]).sum())
    v["rh_exact_disagree"] = int((rh["eig_unstable"] != rh["rh_exact_unstable"]).sum())
    v["rh_coeff_rel_diff_max"] = float(rh["coeff_max_rel_diff"].max())
    bd = read_table(boundaries, ("gamma_eig", "diff_rh_float_vs_eig", "diff_rh_exact_vs_eig"))
    v["rh_boundary_diff_max"] = (
        float(bd[["diff_rh_float_vs_eig", "diff_rh_exact_vs_eig"]].to_numpy().max()) if len(bd) else float("nan")
    )
    v["rh_boundary_eig_vs_brent_max"] = float(bd["diff_eig_vs_brent"].max()) if len(bd) else float("nan")
    spread = v["rh_boundary_diff_max"]
    v["rh_boundary_placement"] = TeX(
        r"at the same $\gamma$, bit for bit" if spread == 0 else rf"within ${fmt(spread)}$ of each other in $\gamma$"
    )
    return v


def _candidate_macros(cand: pd.DataFrame, raw: tuple, tol: float) -> dict:
    """The sign-flip candidates of the printed Jacobian."""
    v = {}
    ce = cand[cand["method"] == "eig"]
    v["cand_n"] = int((ce["flipped_entry"] != "none").sum())
    v["cand_all_unstable_n"] = int(((ce["verdict"] == "all_unstable") & (ce["flipped_entry"] != "none")).sum())
    cand["err_raw"] = [interval_error(a, b, raw) for a, b in zip(cand["gamma_1"], cand["gamma_2"], strict=True)]
    best = cand[cand["flipped_entry"] != "none"].sort_values("err_raw").iloc[0]
    v["cand_best_raw_entry"] = "$" + best["flipped_entry"].replace("j_", "j_{") + "}$"
    v["cand_best_raw_one"], v["cand_best_raw_two"], v["cand_best_raw_err"] = (
        best["gamma_1"],
        best["gamma_2"],
        best["err_raw"],
    )
    v["cand_raw_reproduced_n"] = int((cand["err_raw"] <= tol).sum())
    return v


def _readings_map_macros(rm: pd.DataFrame, cfg: dict, lsq: tuple, raw: tuple, tol: float, T0, S0) -> tuple:
    """The readings map: the configured derived reading at every point, the others at fewer points.

    Returns the macros and the map with the errors against both published intervals."""
    v = {}
    reading = cfg["model"]["reading"]
    rm_all = rm.copy()
    rm_all["err_lsq"] = [interval_error(a, b, lsq) for a, b in zip(rm_all["gamma_1"], rm_all["gamma_2"], strict=True)]
    rm_all["err_raw"] = [interval_error(a, b, raw) for a, b in zip(rm_all["gamma_1"], rm_all["gamma_2"], strict=True)]
    rm = rm_all[rm_all["derived"] == reading["derived"]]
    v.update(_derived_axis_macros(rm_all, reading, T0, S0, tol))
    v["rm_n_cases"] = int(rm["case"].nunique())
    v["rm_n_rows"] = int(len(rm))
    v["rm_n_unstable"] = int(np.isfinite(rm["gamma_1"]).sum())
    v["rm_n_all_unstable"] = int((rm["verdict"] == "all_unstable").sum())
    v["rm_n_lsq"] = int((rm["err_lsq"] <= tol).sum())
    v["rm_n_raw"] = int((rm["err_raw"] <= tol).sum())
    v["rm_n_failed"] = int((rm["status"] != "ok").sum())
    unstable_readings = rm[np.isfinite(rm["gamma_1"])].groupby(["flux", "deadband", "inertia"]).size()
    v["rm_unstable_readings"] = "; ".join(f"{a}/{b}/{c}" for a, b, c in unstable_readings.index) or "none"
    lsq_hits = rm[rm["err_lsq"] <= tol]
    ratio = lsq_hits["T_c"] / lsq_hits["sigma"]
    v["rm_lsq_ratio_min"] = float(ratio.min()) if len(ratio) else float("nan")
    v["rm_lsq_ratio_max"] = float(ratio.max()) if len(ratio) else float("nan")
    ref_unst = rm[(rm["point"] == "refined") & (rm["method"] == "eig") & np.isfinite(rm["gamma_1"])]
    is_default = default_mask(ref_unst, cfg)
    v["rm_default_ratio_max"] = float((ref_unst[is_default]["T_c"] / ref_unst[is_default]["sigma"]).max())
    other = ref_unst[~is_default]
    parts = []
    for (fl, db, inn), d in other.groupby(["flux", "deadband", "inertia"]):
        r = d["T_c"] / d["sigma"]
        intervals = re.sub(r"\d+\.\d+", lambda m: fmt(float(m.group())), str(d["intervals"].iloc[0])).replace(
            "; ", r" \cup "
        )
        parts.append(
            rf"$\text{{{FLUX_WORDS.get(fl, fl)} flux, deadband {db}, }}T_J={INERTIA_TEX.get(inn, inn)}$ only at "
            rf"$T_c/\sigma\le {r.max():g}$\,s (unstable on $\gamma\in{intervals}$, "
            rf"$\omega={d['omega_at_max_alpha'].iloc[0]:.1f}$\,rad/s)"
        )
    v["rm_other_unstable"] = "; ".join(parts) if parts else "none"
    v["rm_other_unstable_n"] = int(other.groupby(["flux", "deadband", "inertia"]).ngroups)
    for k in ("one", "two", "Tc", "sigma", "err"):
        v[f"rm_pc_best_{k}"] = float("nan")
    pc = rm[(rm["point"] == "printed_currents") & (rm["method"] == "eig") & np.isfinite(rm["gamma_1"])]
    if len(pc):
        bestpc = pc.sort_values("err_raw").iloc[0]
        v["rm_pc_best_one"], v["rm_pc_best_two"] = bestpc["gamma_1"], bestpc["gamma_2"]
        v["rm_pc_best_Tc"], v["rm_pc_best_sigma"], v["rm_pc_best_err"] = (
            bestpc["T_c"],
            bestpc["sigma"],
            bestpc["err_raw"],
        )
    at_sigma = rm["sigma"] == S0
    dflt = rm[default_mask(rm, cfg) & (rm["point"] == "refined") & (rm["method"] == "eig") & at_sigma].sort_values(
        "T_c"
    )
    for T in (4.0, 6.0, 8.0, 10.0):  # the values the text quotes; "--" where the map lacks them
        r = dflt[dflt["T_c"] == T]
        tag = f"{T:g}"
        v[f"rm_tc_{tag}"] = T
        v[f"rm_tc_{tag}_one"] = float(r["gamma_1"].iloc[0]) if len(r) else float("nan")
        v[f"rm_tc_{tag}_two"] = float(r["gamma_2"].iloc[0]) if len(r) else float("nan")
    # the default reading at each evaluation point, at the map T_c nearest the configured T_c (configured sigma)
    base = rm[default_mask(rm, cfg) & at_sigma]
    if len(base):
        T_near = float(base["T_c"].iloc[(base["T_c"] - T0).abs().argmin()])
        v["pt_Tc"] = T_near
        for point in ("refined", "printed_mg", "printed_currents", "printed_both", "printed_psi_rq", "printed_all"):
            for method, mtag in (("eig", "eig"), ("routh_hurwitz", "rh")):
                r = base[(base["T_c"] == T_near) & (base["point"] == point) & (base["method"] == method)]
                tag = f"pt_{point.replace('printed_', 'p_')}_{mtag}"
                v[f"{tag}_one"] = float(r["gamma_1"].iloc[0]) if len(r) else float("nan")
                v[f"{tag}_two"] = float(r["gamma_2"].iloc[0]) if len(r) else float("nan")
                v[f"{tag}_err"] = float(r["err_raw"].iloc[0]) if len(r) else float("nan")
    pa = rm[(rm["point"] == "printed_all") & (rm["method"] == "eig") & np.isfinite(rm["gamma_1"])]
    pa_def = pa[(pa["flux"] == reading["flux"]) & (pa["inertia"] == reading["inertia"])]
    v["pa_one_min"] = float(pa_def["gamma_1"].min()) if len(pa_def) else float("nan")
    v["pa_one_max"] = float(pa_def["gamma_1"].max()) if len(pa_def) else float("nan")
    v["pa_two_min"] = float(pa_def["gamma_2"].min()) if len(pa_def) else float("nan")
    v["pa_two_max"] = float(pa_def["gamma_2"].max()) if len(pa_def) else float("nan")
    pa_hit = rm[(rm["point"] == "printed_all") & (rm["err_raw"] <= tol)]
    v["pa_n_raw"] = int(len(pa_hit))
    v["pa_raw_deadbands"] = ", ".join(sorted(pa_hit["deadband"].unique())) or "none"
    return v, rm_all


def _calibration_macros(cal: pd.DataFrame) -> dict:
    """The calibration of T_c."""
    v = {}
    b = cal[cal["kind"] == "best"].iloc[0]
    v["cal_Tc"], v["cal_one"], v["cal_two"], v["cal_err"] = b["T_c"], b["gamma_1"], b["gamma_2"], b["error"]
    sc = cal[cal["kind"] == "scan"]
    van = cal[cal["kind"] == "vanish"]
    v["cal_Tc_vanish"] = float(van["T_c"].iloc[0]) if len(van) else float("nan")
    v["cal_Tc_resolution"] = float(b["resolution"]) if "resolution" in cal.columns else float("nan")
    v["cal_Tc_min"], v["cal_Tc_max"] = float(sc["T_c"].min()), float(sc["T_c"].max())
    return v


def _sentences(v: dict) -> dict:
    """Sentences whose counts may be zero, from the macros ``v``."""
    out = {}
    n_all = v["rm_n_all_unstable"]
    out["rm_all_unstable_phrase"] = (
        "no map row is unstable on the whole grid"
        if n_all == 0
        else f"{count_noun(n_all, 'map row', 'map rows')} {'is' if n_all == 1 else 'are'} unstable on the whole grid"
    )
    k, n_put = v["put_others_stable_n"], v["put_others_n"]
    out["put_others_stable_phrase"] = (
        f"none of the {n_put} non-operating points is stable"
        if k == 0
        else f"{k} of the {n_put} non-operating points {'is' if k == 1 else 'are'} stable"
    )
    n = v["eq_n_not_converged"]
    out["eq_convergence_sentence"] = (
        "Every point converged." if n == 0 else f"At {count_noun(n, 'point', 'points')} the iteration did not converge."
    )
    nf, ne = v["rh_float_disagree"], v["rh_exact_disagree"]
    out["rh_disagree_sentence"] = (
        "the Routh--Hurwitz verdict agrees with the eigenvalues at every point, in floating point and in exact "
        "arithmetic"
        if nf == 0 and ne == 0
        else f"the Routh--Hurwitz verdict disagrees with the eigenvalues at {count_noun(nf, 'point', 'points')} "
        f"in floating point and at {count_noun(ne, 'point', 'points')} in exact arithmetic"
    )
    out["pa_raw_sentence"] = (
        "No map row at this point is within tolerance of the published interval."
        if v["pa_n_raw"] == 0
        else f"{count_noun(v['pa_n_raw'], 'map row', 'map rows').capitalize()} at this point "
        f"{'is' if v['pa_n_raw'] == 1 else 'are'} within tolerance of the published interval "
        f"(deadband {v['pa_raw_deadbands']})."
    )
    return out


def _as_given(v: dict) -> None:
    """Settings and printed values as given (0.86, not 0.8600), in place."""
    AS_GIVEN = ("pub_lsq_one", "pub_lsq_two", "pub_raw_one", "pub_raw_two", "pub_tol", "set_Tc", "set_sigma", "pt_Tc",
                "set_rm_gamma_start", "set_rm_gamma_stop", "rm_lsq_ratio_min", "rm_lsq_ratio_max",
                "rm_default_ratio_max", "rm_pc_best_Tc", "rm_pc_best_sigma", "pj_gamma")  # fmt: skip
    for key in AS_GIVEN:
        if key in v and isinstance(v[key], float) and np.isfinite(v[key]):
            v[key] = f"{v[key]:g}"


def _tables(hopf, no_hopf: str, pj, lin, rm_all, lsq: tuple, raw: tuple, tol: float) -> dict[str, str]:
    """The Hopf, printed-Jacobian, linearization and readings tables."""
    texts = {}
    hp = hopf.copy()
    if not len(hp):  # one row saying why, instead of an empty table
        hp = pd.DataFrame(
            [{"gamma": "none", "omega": "", "period": "", "dRe_dgamma": "", "l1": "", "criticality": no_hopf}]
        )
    else:  # four digits of the derivative and of l1: their difference steps (h_transversal, h_forms) limit them
        hp = hp.assign(**{c: hp[c].map(lambda x: fmt(float(x), 4)) for c in ("dRe_dgamma", "l1")})
    texts["hopf_table"] = tabular(
        hp,
        {
            "gamma": r"$\gamma_*$",
            "omega": r"$\omega$ [rad/s]",
            "period": "period [s]",
            "dRe_dgamma": r"$d\,\mathrm{Re}\lambda/d\gamma$",
            "l1": "$l_1$",
            "criticality": "type",
        },
        align="rrrrrl",
        digits=6,
    )
    d = pj[pj["status"] != "equal"]
    d = d.assign(entry=d["entry"].map(lambda e: texify(str(e))), reason=d["reason"].map(lambda r: texify(str(r))))
    texts["jacobian_table"] = tabular(
        d,
        {"entry": "entry", "ours": "ours", "printed": "printed", "status": "status", "reason": "reason"},
        align="lrrlp{0.45\\linewidth}",
        raw_cols=("entry", "reason"),
    )
    lt = (
        lin.assign(method=lin["method"].map(lambda m: texify(str(m)).replace("(S J S)", "($SJS$)")))
        .groupby("method", sort=False)
        .agg(entry=("max_rel_entry_error", "max"), re=("lambda_re_error", "max"))
        .reset_index()
    )
    texts["linearization_table"] = tabular(
        lt,
        {"method": "A-matrix", "entry": "max rel.\\ entry error", "re": r"max $|\Delta\,\mathrm{Re}\lambda_c|$"},
        align="lrr",
        raw_cols=("method",),
        digits=3,
    )
    rm = rm_all  # the table lists every row within tolerance, of either derived reading
    lsq_rows = rm[rm["err_lsq"] <= tol].sort_values("err_lsq").head(12).assign(matches=_interval_text(lsq))
    raw_rows = rm[rm["err_raw"] <= tol].sort_values("err_raw").head(12).assign(matches=_interval_text(raw))
    hits = pd.concat([lsq_rows, raw_rows], ignore_index=True)
    hits = hits.assign(
        flux=hits["flux"].map(lambda f: FLUX_WORDS.get(f, f)),
        inertia=hits["inertia"].map(lambda i: f"${INERTIA_TEX.get(i, i)}$"),
        method=hits["method"].map(lambda m: METHOD_WORDS.get(m, m)),
        point=hits["point"].map(lambda t: rf"\texttt{{{escape(t)}}}"),
    )
    texts["readings_table"] = tabular(
        hits,
        {
            "flux": "flux",
            "deadband": "deadband",
            "inertia": "$T_J$",
            "derived": "derived",
            "T_c": "$T_c$",
            "sigma": r"$\sigma$",
            "point": "point",
            "method": "test",
            "gamma_1": r"$\gamma_1$",
            "gamma_2": r"$\gamma_2$",
            "matches": "matches",
        },
        align="llllrrllrrl",
        digits=3,
        raw_cols=("point", "inertia"),
    )
    return texts


def stability_tex(inputs: dict, cfg: dict) -> dict[str, str]:
    """The stability section's generated files, by output name (``macros``, ``hopf_table``,
    ``jacobian_table``, ``linearization_table``, ``readings_table``).

    ``inputs`` maps the names of the rule's inputs (published, equilibria, hopf, linearization,
    printed_jacobian, routh, candidates, readings_map, calibration) to paths; ``cfg`` is the
    stage's configuration (parameters, model, analysis.stability).
    """
    inp = SimpleNamespace(**inputs)
    pub = published_claims(inp.published)
    lsq = tuple(pub["interval_lsq_rh"]["value"])
    raw = tuple(pub["interval_rh_raw"]["value"])
    # the stricter of the manifest's per-endpoint tolerances: this section never calls
    # reproduced what the audit (paper/published.yaml) does not
    tol = float(min(pub["interval_lsq_rh"]["tolerance"]))

    eq_all = read_table(inp.equilibria, ("gamma", "index", "theta", "stability", "status", "residual", "point"))
    eq = eq_all[eq_all["point"] == "refined"]
    put = eq_all[eq_all["point"] == "printed_all"]
    hopf = read_table(inp.hopf, ("gamma", "omega", "period", "dRe_dgamma", "l1", "criticality", "status", "reason"))
    # a grid without a Hopf point has one status row saying why (hpu.analysis.stability_tables.hopf_table)
    no_hopf = "; ".join(hopf.loc[hopf["status"] != "ok", "reason"].astype(str))
    hopf = hopf[hopf["status"] == "ok"]
    lin = read_table(inp.linearization, ("gamma", "method", "lambda_re_error", "max_rel_entry_error"))
    pj = read_table(inp.printed_jacobian, ("entry", "status", "rel_diff", "reason"))
    rh = read_table(inp.routh, ("gamma", "eig_unstable", "rh_float_unstable", "rh_exact_unstable", "coeff_decades"))
    cand = read_table(inp.candidates, ("flipped_entry", "method", "verdict", "gamma_1", "gamma_2"))
    rm = read_table(
        inp.readings_map,
        (
            "case",
            "flux",
            "deadband",
            "inertia",
            "derived",
            "T_c",
            "sigma",
            "point",
            "method",
            "gamma_1",
            "gamma_2",
            "verdict",
            "status",
        ),
    )
    cal = read_table(inp.calibration, ("T_c", "gamma_1", "gamma_2", "error", "kind"))

    v = _settings_macros(cfg, lsq, raw, tol)
    v |= _equilibria_macros(eq, put)
    v |= _hopf_macros(hopf, no_hopf, cfg, lsq, tol)
    v |= _linearization_macros(lin, pj)
    v |= _routh_macros(rh, inp.boundaries)
    v |= _candidate_macros(cand, raw, tol)
    rm_v, rm_all = _readings_map_macros(rm, cfg, lsq, raw, tol, v["set_Tc"], v["set_sigma"])
    v |= rm_v
    v |= _calibration_macros(cal)
    v |= _sentences(v)
    _as_given(v)
    return {"macros": macros(v)} | _tables(hopf, no_hopf, pj, lin, rm_all, lsq, raw, tol)
