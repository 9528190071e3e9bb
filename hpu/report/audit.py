"""The reproduction audit: every number of the paper against our results.

The published values live in one manifest, ``paper/published.yaml``. Each claim there names
a check function of this module (``check.function``), the results files it reads
(``check.inputs``, name -> path) and its arguments (``check.args``). :func:`run_audit`
evaluates every claim and returns one row per claim with the columns of
:data:`AUDIT_COLUMNS`; the workflow writes them to ``results/reproduction.csv`` and a LaTeX
table.

Statuses (:data:`STATUSES`):

``reproduced``
    our value under the default readings is within the claim's tolerance, and no
    unpublished value was calibrated to this claim;
``depends on reading``
    within tolerance only under a non-default reading, or under the default only because
    an unpublished value (T_c, sigma) was calibrated to this very claim;
``deviates``
    outside the tolerance under every reading we examined;
``not computed``
    an input file is not available in this build (the stage that makes it is missing).

Results-file contracts
----------------------
The checks need only these columns (other columns are ignored). A ``status`` column, where
present, selects the rows with ``status == "ok"``. Where a file holds several readings,
:func:`default_rows` keeps the configured one (a ``default`` column, or the reading columns
``flux``/``reading_flux`` ..., ``variant``, ``T_c``, ``sigma`` matched against the config).
The paths are the manifest's; the columns are those the stages wrote when this was written.

``results/tables/derived_parameters.csv``
    name, computed (``hpu.report.tables.derived_parameters``).
``results/stability/hopf_points.csv``
    gamma (one row per Hopf point), l1 (first Lyapunov coefficient).
``results/stability/readings_map.csv``
    method, gamma_1, gamma_2 (NaN if no interval), verdict (``all_unstable`` ...) or
    all_unstable (bool), the reading columns; ``where`` in the manifest selects point/method.
``results/stability/equilibria.csv``
    gamma, theta, stability (stable/unstable) or stable (bool).
``results/balance/balance.csv``
    gamma, mu_0, saturated (empty, ``mu_min`` or ``mu_max``).
``results/transients/stability_test.csv``
    gamma, a boolean column named by ``args.column`` (e.g. grows_after_100s), deadband.
``results/transients/scenario_summary.csv``
    phase (A | B | C), gamma, a column named by ``args.column`` (settled: equilibrium |
    oscillation | ...), optional operating (bool) and equilibrium_theta.
``results/cycles/hidden_search.csv``
    gamma, class or classification (``self-excited`` | ``hidden`` | ...).
``results/cycles/amplitude.csv``
    gamma, period, amplitude_s, amplitude_theta, max_abs_floquet, stable, method, status.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from hpu.io import ResultsFileError, read_table
from hpu.report.tex import longtable_head

STATUSES = ("reproduced", "depends on reading", "deviates", "not computed")
AUDIT_COLUMNS = [
    "id",
    "group",
    "claim",
    "location",
    "published",
    "ours",
    "unit",
    "tolerance",
    "status",
    "reason",
    "value",
]


class ManifestError(ValueError):
    """The published-values manifest is malformed (names the claim and the key)."""


@dataclass(frozen=True)
class Outcome:
    """What a check found: our value (text and number), the status and a one-line reason."""

    ours: str
    status: str
    reason: str
    value: float = float("nan")  # our number, for the tests' recomputation (NaN if not a number)


# --------------------------------------------------------------------------- manifest


def load_manifest(path: str | Path) -> dict:
    """Read and check the manifest: every claim has id, claim, location, value, unit, tolerance, check."""
    with open(path) as fh:
        manifest = yaml.safe_load(fh)
    if not isinstance(manifest, dict) or "claims" not in manifest:
        raise ManifestError(f"manifest {str(path)!r}: top level must be a mapping with a 'claims' list")
    seen = set()
    for i, c in enumerate(manifest["claims"]):
        cid = c.get("id", f"#{i}")
        for key in ("id", "claim", "location", "value", "unit", "tolerance", "check"):
            if key not in c:
                raise ManifestError(f"manifest claim {cid}: missing key {key!r}")
        if cid in seen:
            raise ManifestError(f"manifest claim {cid}: duplicate id")
        seen.add(cid)
        fn = c["check"].get("function")
        if fn not in CHECKS:
            raise ManifestError(f"manifest claim {cid}: check.function {fn!r} is not one of {sorted(CHECKS)}")
    return manifest


def published_claims(path: str | Path = "paper/published.yaml") -> dict[str, dict]:
    """The manifest's claims by id (value, tolerance, location, ...), for stages that plot or quote them."""
    return {c["id"]: c for c in load_manifest(path)["claims"]}


def manifest_inputs(manifest: dict) -> list[str]:
    """Every results file named by a check (sorted, unique)."""
    return sorted({p for c in manifest["claims"] for p in c["check"].get("inputs", {}).values()})


# --------------------------------------------------------------------------- comparison helpers


def within(published: float, ours: float, tolerance: float) -> bool:
    """|ours - published| <= tolerance (with a 1e-9 relative allowance for round-off)."""
    return bool(np.isfinite(ours)) and abs(ours - published) <= tolerance * (1 + 1e-9)


def tolerance_of(claim: dict, index: int | None = None) -> float:
    """The absolute tolerance of a claim (``tolerance: 0.005`` or a list, one per interval end)."""
    tol = claim["tolerance"]
    if isinstance(tol, list):
        return float(tol[index or 0])
    if isinstance(tol, dict):
        if "abs" in tol:
            return float(tol["abs"])
        if "rel" in tol:
            return float(tol["rel"]) * abs(float(claim["value"] if index is None else claim["value"][index]))
    return float(tol)


def num(x: float, digits: int = 4) -> str:
    """A number for the audit table: ``digits`` significant digits, trailing zeros dropped."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    x = float(x)
    if x == 0:
        return "0"
    exp = int(math.floor(math.log10(abs(x))))
    if -3 <= exp < 6:
        text = f"{x:.{max(digits - 1 - exp, 0)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    mant = f"{x / 10**exp:.{digits - 1}f}".rstrip("0").rstrip(".")
    return f"{mant}e{exp}"


def _ok_rows(df: pd.DataFrame) -> pd.DataFrame:
    return df[df["status"].astype(str) == "ok"] if "status" in df.columns else df


def _bool(series: pd.Series) -> pd.Series:
    return series.map(lambda v: str(v).strip().lower() in ("true", "1", "yes")) if series.dtype != bool else series


def _where(df: pd.DataFrame, where: dict | None) -> pd.DataFrame:
    for col, val in (where or {}).items():
        if col not in df.columns:
            raise ResultsFileError(f"filter column {col!r} is not in the results file; it has {list(df.columns)}")
        allowed = [str(v) for v in val] if isinstance(val, list) else [str(val)]
        df = df[df[col].astype(str).isin(allowed)]
    return df


#: reading columns of the other stages' results files and the config keys they mirror
_READING_KEYS = ("flux", "deadband", "inertia", "derived", "omega_0", "penstock_length", "governor_form")


def default_rows(df: pd.DataFrame, config: dict) -> pd.DataFrame:
    """The rows of ``df`` that belong to the configured (default) reading.

    A boolean ``default`` column decides if present. Otherwise every reading column
    (``flux`` or ``reading_flux`` ..., ``variant``) must equal config.model, and ``T_c`` and
    ``sigma`` columns the governor values (relative 1e-9).
    """
    if "default" in df.columns:
        return df[_bool(df["default"]).to_numpy()]
    mask = np.ones(len(df), dtype=bool)
    reading = config["model"]["reading"]
    for key in _READING_KEYS:
        for col in (key, f"reading_{key}"):
            if col in df.columns:
                mask &= (df[col].astype(str) == str(reading[key])).to_numpy()
    if "variant" in df.columns and "variant" in config["model"]:
        mask &= (df["variant"].astype(str) == str(config["model"]["variant"])).to_numpy()
    for key in ("T_c", "sigma"):
        if key in df.columns:
            val = float(config["parameters"]["governor"][key]["value"])
            mask &= np.isclose(df[key].to_numpy(dtype=float), val, rtol=1e-9, atol=0)
    return df[mask]


def _stable_flags(df: pd.DataFrame) -> pd.Series:
    """Stability per row from a boolean ``stable`` or a text ``stability`` (stable/unstable) column."""
    if "stable" in df.columns:
        return _bool(df["stable"])
    if "stability" in df.columns:
        return df["stability"].astype(str) == "stable"
    raise ResultsFileError(f"no 'stable' or 'stability' column; the file has {list(df.columns)}")


def _numeric(
    claim,
    ours: float,
    text: str | None = None,
    *,
    calibrated: bool = False,
    reason_ok: str = "",
    reason_bad: str = "",
    unit: str = "",
) -> Outcome:
    pub = float(claim["value"])
    tol = tolerance_of(claim)
    text = text or num(ours, 5)
    if within(pub, ours, tol):
        if calibrated or claim.get("calibrated"):
            return Outcome(
                text, "depends on reading", reason_ok or "within tolerance, but a value was calibrated to it", ours
            )
        return Outcome(
            text, "reproduced", reason_ok or f"|ours - published| = {num(abs(ours - pub), 2)} {unit}".strip(), ours
        )
    return Outcome(
        text, "deviates", reason_bad or f"|ours - published| = {num(abs(ours - pub), 3)} > {num(tol, 2)}", ours
    )


def _interval_outcome(claim, g1: float, g2: float, calibrated: bool, what: str) -> Outcome:
    pub = claim["value"]
    ok = within(float(pub[0]), g1, tolerance_of(claim, 0)) and within(float(pub[1]), g2, tolerance_of(claim, 1))
    text = f"[{num(g1, 4)}, {num(g2, 4)}]"
    value = g2 - g1
    if ok and (calibrated or claim.get("calibrated")):
        return Outcome(
            text, "depends on reading", f"{what}; within tolerance because T_c, sigma were calibrated to it", value
        )
    if ok:
        return Outcome(text, "reproduced", what, value)
    return Outcome(text, "deviates", f"{what}; an end is outside the tolerance", value)


# --------------------------------------------------------------------------- checks
# Each check: (claim, inputs: dict name -> Path, config) -> Outcome.


def check_config_value(claim, inputs, config) -> Outcome:
    """An input parameter: config.yaml must hold the printed value (``args: {group, name}``)."""
    a = claim["check"]["args"]
    ours = float(config["parameters"][a["group"]][a["name"]]["value"])
    return _numeric(
        claim,
        ours,
        reason_ok="input: config.yaml holds the printed value",
        reason_bad="config.yaml no longer holds the printed value",
    )


def check_derived_parameter(claim, inputs, config) -> Outcome:
    """A derived parameter from ``derived_parameters.csv`` (``args: {name, variants: [...]}``).

    ``variants`` name other rows of the table (e.g. the x_d'' variant of r_rd) that are
    reported in the reason when the printed formula deviates.
    """
    df = read_table(inputs["derived"], required=("name", "computed"))
    a = claim["check"]["args"]
    rows = df[df["name"] == a["name"]]
    if rows.empty:
        raise ResultsFileError(f"derived_parameters.csv has no row {a['name']!r}")
    ours = float(rows["computed"].iloc[0])
    out = _numeric(claim, ours)
    if out.status == "deviates" and a.get("variants"):
        notes = []
        for v in a["variants"]:
            vr = df[df["name"] == v]
            if not vr.empty:
                vv = float(vr["computed"].iloc[0])
                hit = "within" if within(float(claim["value"]), vv, tolerance_of(claim)) else "outside"
                notes.append((hit, f"{v}: {num(vv, 5)} ({hit} tol.)"))
        status = "depends on reading" if any(h == "within" for h, _ in notes) else "deviates"
        return Outcome(out.ours, status, "printed formula misses; " + "; ".join(n for _, n in notes), ours)
    if a.get("assumes"):
        return Outcome(out.ours, out.status, f"{out.reason}; needs the assumed {a['assumes']}", ours)
    return out


def check_omega_0(claim, inputs, config) -> Outcome:
    """omega_0 in the unit of the claim: ``args: {form: rpm_rad_s | f_over_p | rev_per_min | table1}``."""
    g = {k: e["value"] for k, e in config["parameters"]["generator"].items()}
    form = claim["check"]["args"]["form"]
    if form == "f_over_p":  # omega_0 = 2 pi f / p = 2 pi * (f/p); the claim is f/p in 1/s
        return _numeric(claim, g["f"] / g["p"], reason_ok=f"2 pi f/p = {num(2 * math.pi * g['f'] / g['p'], 5)} rad/s")
    if form == "rev_per_min":  # 2 pi 3000/21 rad/min: the claim is 60 f / p
        ours = 60.0 * g["f"] / g["p"]
        return _numeric(claim, ours, reason_bad=f"60 f/p = {num(ours, 6)}: printed truncated, not rounded")
    ours = 2.0 * math.pi * g["n_0"] / 60.0
    if form == "table1":  # Table 1 labels 142.8 as rad/s
        return Outcome(
            f"{num(ours, 5)} rad/s",
            "deviates",
            "142.8 is the speed in rpm (2 pi 142.8/60 = 14.954 rad/s is what the paper uses)",
            ours,
        )
    return _numeric(claim, ours, reason_ok="2 pi n_0/60 with n_0 = 142.8 rpm")


def check_theta_0(claim, inputs, config) -> Outcome:
    """theta_0 = arccos(cos_theta_0) [rad]."""
    ours = math.acos(config["parameters"]["generator"]["cos_theta_0"]["value"])
    return _numeric(claim, ours, reason_ok=f"arccos 0.9 = {num(math.degrees(ours), 4)} deg")


def check_deadband_frequency(claim, inputs, config) -> Outcome:
    """The deadband in mHz implied by z and f: z f (the paper says 30 mHz for z = 0.002)."""
    z = config["parameters"]["governor"]["z"]["value"]
    f = config["parameters"]["generator"]["f"]["value"]
    ours = 1e3 * z * f
    return _numeric(claim, ours, reason_bad=f"z f = {num(ours, 3)} mHz; 30 mHz would be z = {num(0.03 / f, 2)}")


def check_penstock_area(claim, inputs, config) -> Outcome:
    """S = pi/4 D^2 [m^2]."""
    D = config["parameters"]["turbine"]["D"]["value"]
    return _numeric(claim, math.pi / 4 * D**2, reason_ok="pi/4 D^2 with D = 7.5 m")


def check_C_from_S(claim, inputs, config) -> Outcome:
    """C = S / sqrt(rho) as defined in the turbine section, against the printed C = 0.27."""
    t = {k: e["value"] for k, e in config["parameters"]["turbine"].items()}
    ours = math.pi / 4 * t["D"] ** 2 / math.sqrt(t["rho"])
    return _numeric(claim, ours, reason_bad=f"S/sqrt(rho) = {num(ours, 4)}; the model uses the printed C")


def check_head_from_pressures(claim, inputs, config) -> Outcome:
    """The head (p_u - p_l)/(rho g) [m] the model's pressures imply, against the printed head."""
    t = {k: e["value"] for k, e in config["parameters"]["turbine"].items()}
    ours = (t["p_u"] - t["p_l"]) / (t["rho"] * 9.80665)
    return _numeric(claim, ours, reason_bad=f"(p_u - p_l)/(rho g) = {num(ours, 4)} m")


def check_penstock_length(claim, inputs, config) -> Outcome:
    """The penstock length the model uses under the default reading, against a printed one."""
    t = config["parameters"]["turbine"]
    reading = config["model"]["reading"]["penstock_length"]
    ours = t["l_list"]["value"] if reading == "list" else t["l_table"]["value"]
    other = t["l_table"]["value"] if reading == "list" else t["l_list"]["value"]
    pub = float(claim["value"])
    if within(pub, ours, tolerance_of(claim)):
        return Outcome(f"{num(ours)} m", "reproduced", f"default reading penstock_length={reading}", ours)
    if within(pub, other, tolerance_of(claim)):
        return Outcome(f"{num(ours)} m", "depends on reading", "the other penstock_length reading uses it", ours)
    return Outcome(f"{num(ours)} m", "deviates", "neither reading uses it", ours)


def check_operating_power(claim, inputs, config) -> Outcome:
    """Turbine power (p_u - p_l) Q^st [MW] at the rated point A, against 475 MW before the accident.

    mu_0 solves the balance equation at U = U_nom (hpu.analysis.balance); Q^st = C mu_0 sqrt(p_u - p_l).
    Also reports the hydraulic power rho g H Q_nom at the printed head.
    """
    from hpu.analysis.balance import solve_balance
    from hpu.model.params import build_parameters

    p = build_parameters(config)
    sol = solve_balance(p.U_nom, p)
    Q = p.C * sol.mu_0 * math.sqrt(p.p_u - p.p_l)
    ours = (p.p_u - p.p_l) * Q / 1e6
    t = config["parameters"]["turbine"]
    hyd = t["rho"]["value"] * 9.80665 * 212.0 * t["Q_nom"]["value"] / 1e6
    return _numeric(
        claim,
        ours,
        f"{num(ours, 4)} MW",
        reason_bad=f"model at U_nom: Q = {num(Q, 3)} m^3/s; rho g 212 m Q_nom = {num(hyd, 3)} MW",
    )


def check_hopf_interval(claim, inputs, config) -> Outcome:
    """The instability interval of theta_0 from the Hopf points of the default reading."""
    df = _ok_rows(read_table(inputs["hopf"], required=("gamma",)))
    g = np.sort(df["gamma"].to_numpy(dtype=float))
    if g.size < 2:
        return Outcome("no interval", "deviates", f"{g.size} Hopf point(s) under the default reading", float("nan"))
    return _interval_outcome(
        claim, g[0], g[-1], bool(claim.get("calibrated")), f"{g.size} Hopf points, default reading"
    )


def check_hopf_supercritical(claim, inputs, config) -> Outcome:
    """'a small stable limit cycle is born': every Hopf point supercritical (l1 < 0)."""
    df = _ok_rows(read_table(inputs["hopf"], required=("gamma", "l1")))
    l1 = df["l1"].to_numpy(dtype=float)
    n_sup = int(np.sum(l1 < 0))
    text = f"{n_sup} of {l1.size} supercritical"
    ok = l1.size > 0 and n_sup == l1.size
    return Outcome(text, "reproduced" if ok else "deviates", "sign of the first Lyapunov coefficient l1", float(n_sup))


def _readings(claim, inputs):
    df = _ok_rows(read_table(inputs["readings"], required=("method", "gamma_1", "gamma_2")))
    df = _where(df, claim["check"].get("args", {}).get("where"))
    if df.empty:
        raise ResultsFileError(f"readings_map has no rows for {claim['check'].get('args', {}).get('where')}")
    skip = {
        "method",
        "default",
        "gamma_1",
        "gamma_2",
        "all_unstable",
        "status",
        "reason",
        "verdict",
        "n_intervals",
        "intervals",
        "max_alpha",
        "gamma_at_max_alpha",
        "omega_at_max_alpha",
        "n_gamma",
        "n_failed",
        "case",
    }
    return df, [c for c in df.columns if c not in skip]


def _describe(row, cols) -> str:
    return ", ".join(f"{c}={row[c]}" for c in cols)


def check_readings_interval(claim, inputs, config) -> Outcome:
    """An instability interval over the readings map (``args: {where: {column: value(s)}}``).

    Reproduced if the default reading's row gives it; depends on reading if another row does.
    """
    df, cols = _readings(claim, inputs)
    pub = claim["value"]
    t0, t1 = tolerance_of(claim, 0), tolerance_of(claim, 1)

    def hit(r):
        return within(float(pub[0]), float(r["gamma_1"]), t0) and within(float(pub[1]), float(r["gamma_2"]), t1)

    default = default_rows(df, config)
    hits = df[df.apply(hit, axis=1)] if len(df) else df
    if len(default):
        d = default.iloc[0]
        g1, g2 = float(d["gamma_1"]), float(d["gamma_2"])
        text = f"[{num(g1, 4)}, {num(g2, 4)}]" if np.isfinite(g1) else "no interval"
        if hit(d):
            if claim.get("calibrated"):
                return Outcome(
                    text,
                    "depends on reading",
                    "default reading; within tolerance because T_c, sigma were calibrated to it",
                    g2 - g1,
                )
            return Outcome(text, "reproduced", "default reading", g2 - g1)
    else:
        text, g1, g2 = "default not in map", float("nan"), float("nan")
    if len(hits):
        h = hits.iloc[0]
        return Outcome(
            f"[{num(h['gamma_1'], 4)}, {num(h['gamma_2'], 4)}]" if not len(default) else text,
            "depends on reading",
            f"{len(hits)} of {len(df)} readings, e.g. {_describe(h, cols)}",
            g2 - g1,
        )
    dist = np.maximum(
        np.abs(df["gamma_1"].astype(float) - float(pub[0])), np.abs(df["gamma_2"].astype(float) - float(pub[1]))
    )
    if dist.notna().any():
        n = df.loc[dist.idxmin()]
        return Outcome(
            f"[{num(n['gamma_1'], 4)}, {num(n['gamma_2'], 4)}]",
            "deviates",
            f"none of {len(df)} readings within tolerance; nearest: {_describe(n, cols)}",
            g2 - g1,
        )
    return Outcome(text, "deviates", f"none of {len(df)} readings gives it", g2 - g1)


def check_readings_all_unstable(claim, inputs, config) -> Outcome:
    """'all equilibria unstable for all gamma': ``all_unstable`` (bool) or ``verdict == all_unstable``."""
    df, cols = _readings(claim, inputs)
    if "all_unstable" in df.columns:
        flag = _bool(df["all_unstable"])
    elif "verdict" in df.columns:
        flag = df["verdict"].astype(str) == "all_unstable"
    else:
        raise ResultsFileError("readings_map lacks 'all_unstable' and 'verdict'")
    default = default_rows(df, config)
    if len(default) and bool(flag[default.index].iloc[0]):
        return Outcome("all unstable", "reproduced", "default reading", 1.0)
    verdicts = ", ".join(sorted(set(df["verdict"].astype(str)))) if "verdict" in df.columns else ""
    if flag.any():
        return Outcome(
            "not all unstable",
            "depends on reading",
            f"{int(flag.sum())} of {len(df)} readings, e.g. {_describe(df[flag].iloc[0], cols)}",
            0.0,
        )
    return Outcome("not all unstable", "deviates", f"none of {len(df)} readings ({verdicts})".replace(" ()", ""), 0.0)


def check_transient_interval(claim, inputs, config) -> Outcome:
    """The instability interval of the 1000 s transient test.

    ``args: {where: {...}, column: <bool column, default 'unstable'>}``: the gammas whose
    trajectory leaves the neighbourhood.
    """
    a = claim["check"].get("args", {})
    col = a.get("column", "unstable")
    df = default_rows(_where(_ok_rows(read_table(inputs["scan"], required=("gamma", col))), a.get("where")), config)
    g = df["gamma"].to_numpy(dtype=float)[_bool(df[col]).to_numpy()]
    if g.size == 0:
        return Outcome("stable", "deviates", f"no gamma of {len(df)} leaves the neighbourhood", float("nan"))
    return _interval_outcome(
        claim, g.min(), g.max(), bool(claim.get("calibrated")), f"{len(df)} gammas scanned ({col})"
    )


def _equilibria(inputs, config):
    df = _ok_rows(read_table(inputs["equilibria"], required=("gamma", "theta")))
    return default_rows(df, config)


def check_equilibria_count(claim, inputs, config) -> Outcome:
    """'0, 1, 2, 3 or 4 equilibria on [0, 2 pi)': the counts per gamma lie in the published set."""
    df = _equilibria(inputs, config)
    counts = df.groupby("gamma").size()
    allowed = set(int(v) for v in claim["value"])
    seen = sorted(set(int(c) for c in counts))
    text = "counts " + ", ".join(str(c) for c in seen)
    ok = len(seen) > 0 and set(seen) <= allowed
    return Outcome(text, "reproduced" if ok else "deviates", f"over {len(counts)} gammas", float(max(seen, default=0)))


def check_other_equilibria_unstable(claim, inputs, config) -> Outcome:
    """'the rest three equilibria are always unstable': all but the one nearest theta_0 are unstable."""
    df = _equilibria(inputs, config)
    theta_0 = math.acos(config["parameters"]["generator"]["cos_theta_0"]["value"])
    n_other = n_stable = 0
    for _, grp in df.groupby("gamma"):
        dist = np.abs(np.angle(np.exp(1j * (grp["theta"].to_numpy(dtype=float) - theta_0))))
        others = grp.iloc[np.argsort(dist)[1:]]
        n_other += len(others)
        n_stable += int(_stable_flags(others).sum())
    ok = n_stable == 0 and n_other > 0
    return Outcome(
        f"{n_stable} of {n_other} stable",
        "reproduced" if ok else "deviates",
        "equilibria other than the one nearest theta_0",
        float(n_stable),
    )


def check_mu0_not_saturated(claim, inputs, config) -> Outcome:
    """'for the allowed U, mu_0(U) does not saturate' on ``args: {gamma_min, gamma_max}``."""
    a = claim["check"]["args"]
    df = _ok_rows(read_table(inputs["mu_0"], required=("gamma", "mu_0", "saturated")))
    sel = df[(df["gamma"] >= a["gamma_min"] - 1e-12) & (df["gamma"] <= a["gamma_max"] + 1e-12)]
    sat = sel["saturated"].fillna("").astype(str).str.strip()
    n_sat = int((sat != "").sum())
    rng = f"mu_0 in [{num(sel['mu_0'].min(), 3)}, {num(sel['mu_0'].max(), 3)}]" if len(sel) else "no rows"
    ok = len(sel) > 0 and n_sat == 0
    return Outcome(
        f"{n_sat} of {len(sel)} saturated",
        "reproduced" if ok else "deviates",
        f"gamma in [{a['gamma_min']}, {a['gamma_max']}]: {rng}",
        float(n_sat),
    )


#: words of the transient stage for what a trajectory does, mapped to the paper's outcomes
OUTCOME_WORDS = {
    "equilibrium": "equilibrium",
    "stable": "equilibrium",
    "cycle": "cycle",
    "oscillation": "cycle",
    "limit cycle": "cycle",
}


def check_scenario_outcome(claim, inputs, config) -> Outcome:
    """The outcome of one phase of the A -> B -> C scenario (``args: {phase, column}``).

    ``column`` (default ``outcome``; the transient stage writes ``settled``) holds
    equilibrium / oscillation / ...; with an ``operating`` column an equilibrium must be the
    operating one (the paper: "the equilibrium state, which corresponds to operating mode").
    """
    a = claim["check"]["args"]
    col = a.get("column", "outcome")
    df = read_table(inputs["scenario"], required=("phase", col))
    rows = df[df["phase"].astype(str) == a["phase"]]
    if rows.empty:
        raise ResultsFileError(f"scenario file has no phase {a['phase']!r}")
    r = rows.iloc[0]
    word = str(r[col])
    outcome = OUTCOME_WORDS.get(word, word)
    extra = f" at gamma = {num(r['gamma'], 3)}" if "gamma" in rows.columns else ""
    if (
        outcome == "equilibrium"
        and "operating" in rows.columns
        and not bool(_bool(pd.Series([r["operating"]])).iloc[0])
    ):
        theta = f" theta = {num(r['equilibrium_theta'], 4)}" if "equilibrium_theta" in rows.columns else ""
        return Outcome(
            "other equilibrium",
            "deviates",
            f"phase {a['phase']}{extra}: settles on a non-operating equilibrium{theta}",
            0.0,
        )
    ok = outcome == str(claim["value"])
    return Outcome(word, "reproduced" if ok else "deviates", f"phase {a['phase']}{extra}", float(ok))


def check_amplitude_peak(claim, inputs, config) -> Outcome:
    """The gamma of the largest oscillation amplitude (``args: {column}``, default amplitude_s)."""
    col = claim["check"].get("args", {}).get("column", "amplitude_s")
    df = _ok_rows(read_table(inputs["amplitude"], required=("gamma", col)))
    df = df[np.isfinite(df[col].to_numpy(dtype=float))]
    if df.empty:
        return Outcome("no cycles", "deviates", "no computed cycle", float("nan"))
    peak = float(df.loc[df[col].astype(float).idxmax(), "gamma"])
    return _numeric(
        claim,
        peak,
        reason_ok=f"argmax of {col} over {len(df)} cycles",
        reason_bad=f"argmax of {col} over {len(df)} cycles",
    )


def check_cycle_stable(claim, inputs, config) -> Outcome:
    """'stable limit cycle' at ``args: {gamma}``: the nearest computed cycle is orbitally stable."""
    df = _ok_rows(read_table(inputs["amplitude"], required=("gamma", "stable", "max_abs_floquet")))
    if df.empty:
        return Outcome("no cycles", "deviates", "no computed cycle", float("nan"))
    g = claim["check"]["args"]["gamma"]
    row = df.iloc[int(np.argmin(np.abs(df["gamma"].to_numpy(dtype=float) - g)))]
    stable = bool(_bool(pd.Series([row["stable"]])).iloc[0])
    return Outcome(
        "stable" if stable else "unstable",
        "reproduced" if stable == bool(claim["value"]) else "deviates",
        f"gamma = {num(row['gamma'], 4)}, max |Floquet| = {num(row['max_abs_floquet'], 6)}",
        float(stable),
    )


def check_no_hidden(claim, inputs, config) -> Outcome:
    """'hidden oscillations are not found numerically'.

    With a ``classification`` column: no row says ``hidden``. Otherwise (the transient
    stage's search) an oscillation is hidden by the paper's definition when it is reached
    while the operating equilibrium is locally stable (``operating_locally_stable``) and
    the run ends in an oscillation (``settled``).
    """
    df = _ok_rows(read_table(inputs["attractors"], required=("gamma",)))
    cls = next((c for c in ("classification", "class") if c in df.columns), None)
    if cls:
        hidden = df[cls].astype(str) == "hidden"
    elif {"operating_locally_stable", "settled"} <= set(df.columns):
        hidden = _bool(df["operating_locally_stable"]) & (df["settled"].astype(str).map(OUTCOME_WORDS) == "cycle")
    else:
        raise ResultsFileError("attractors file lacks 'classification'/'class' (or operating_locally_stable + settled)")
    n_hidden = int(hidden.sum())
    where = f" at gamma = {num(df.loc[hidden, 'gamma'].iloc[0], 4)}" if n_hidden else ""
    return Outcome(
        f"{n_hidden} hidden",
        "reproduced" if n_hidden == 0 else "deviates",
        f"{len(df)} searches{where}",
        float(n_hidden),
    )


CHECKS: dict[str, Callable] = {
    "config_value": check_config_value,
    "derived_parameter": check_derived_parameter,
    "omega_0": check_omega_0,
    "theta_0": check_theta_0,
    "deadband_frequency": check_deadband_frequency,
    "penstock_area": check_penstock_area,
    "C_from_S": check_C_from_S,
    "head_from_pressures": check_head_from_pressures,
    "penstock_length": check_penstock_length,
    "operating_power": check_operating_power,
    "hopf_interval": check_hopf_interval,
    "hopf_supercritical": check_hopf_supercritical,
    "readings_interval": check_readings_interval,
    "readings_all_unstable": check_readings_all_unstable,
    "transient_interval": check_transient_interval,
    "equilibria_count": check_equilibria_count,
    "other_equilibria_unstable": check_other_equilibria_unstable,
    "mu0_not_saturated": check_mu0_not_saturated,
    "scenario_outcome": check_scenario_outcome,
    "amplitude_peak": check_amplitude_peak,
    "cycle_stable": check_cycle_stable,
    "no_hidden": check_no_hidden,
}


# --------------------------------------------------------------------------- the audit


def published_text(claim: dict) -> str:
    """The published value as text (numbers, intervals, lists, words)."""
    v = claim["value"]
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, list):
        if claim.get("kind") == "set":
            return ", ".join(str(x) for x in v)
        return "[" + ", ".join(num(x, 5) for x in v) + "]"
    if isinstance(v, (int, float)):
        return num(v, 6)
    return str(v)


def tolerance_text(claim: dict) -> str:
    """The tolerance as text."""
    t = claim["tolerance"]
    if isinstance(t, list):
        return ", ".join("±" + num(x, 2) for x in t)
    if isinstance(t, dict):
        return ", ".join(f"{k} {num(v, 2)}" for k, v in t.items())
    if isinstance(t, str):
        return t
    return "±" + num(t, 2)


def evaluate(claim: dict, config: dict, root: str | Path = ".") -> Outcome:
    """Run one claim's check; a missing input gives ``not computed``."""
    inputs = {k: Path(root) / v for k, v in claim["check"].get("inputs", {}).items()}
    missing = [str(p) for p in inputs.values() if not p.exists()]
    if missing:
        return Outcome("--", "not computed", f"input not in this build: {', '.join(Path(m).name for m in missing)}")
    try:
        return CHECKS[claim["check"]["function"]](claim, inputs, config)
    except ResultsFileError as err:
        return Outcome("--", "not computed", f"results file does not fit the contract: {err}")


def run_audit(manifest: dict, config: dict, root: str | Path = ".") -> pd.DataFrame:
    """Evaluate every claim of the manifest; one row per claim (columns :data:`AUDIT_COLUMNS`)."""
    rows = []
    for c in manifest["claims"]:
        o = evaluate(c, config, root)
        if o.status not in STATUSES:
            raise ValueError(f"check {c['check']['function']} returned status {o.status!r}; allowed: {STATUSES}")
        rows.append(
            {
                "id": c["id"],
                "group": c.get("group", ""),
                "claim": c["claim"],
                "location": c["location"],
                "published": published_text(c),
                "ours": o.ours,
                "unit": c["unit"],
                "tolerance": tolerance_text(c),
                "status": o.status,
                "reason": o.reason,
                "value": o.value,
            }
        )
    return pd.DataFrame(rows, columns=AUDIT_COLUMNS)


def summary(df: pd.DataFrame) -> dict[str, int]:
    """Number of claims per status (every status present, zero if none)."""
    counts = df["status"].value_counts()
    return {s: int(counts.get(s, 0)) for s in STATUSES}


# --------------------------------------------------------------------------- LaTeX output

STATUS_TEX = {
    "reproduced": r"\textcolor{green!45!black}{reproduced}",
    "depends on reading": r"\textcolor{orange!85!black}{depends on reading}",
    "deviates": r"\textcolor{red!70!black}{deviates}",
    "not computed": r"\textcolor{black!55}{not computed}",
}


def _esc(text: str) -> str:
    """Plain text for a table cell, with the paper's symbols in math (:func:`hpu.report.tables.texify`)."""
    from hpu.report.tables import texify

    return texify(str(text))


def audit_tex(df: pd.DataFrame, collapse_groups: tuple[str, ...] = ("parameters",)) -> str:
    """The audit as a ``longtable``: claim, published, ours, tolerance, status, reason.

    Rows of the input-parameter claims (ids ``param_*``) that are reproduced are collapsed
    into one line, since they only confirm that config.yaml holds the printed inputs.
    """
    inputs = df[df["id"].str.startswith("param_")]
    body = df[~df["id"].str.startswith("param_")]
    head = (
        r"\textbf{claim} & \textbf{published} & \textbf{ours} & \textbf{tol.} & \textbf{status} & "
        r"\textbf{reason} \\"
    )
    lines = longtable_head(
        (0.235, 0.105, 0.10, 0.075, 0.11, 0.275),
        r"Reproduction audit: every number of the paper (manifest \texttt{paper/published.yaml}) against "
        r"our results (\texttt{results/reproduction.csv}).",
        "tab:audit",
        head,
    )
    group = None
    for _, r in body.iterrows():
        if r["group"] != group:
            group = r["group"]
            lines.append(rf"\multicolumn{{6}}{{@{{}}l}}{{\emph{{{_esc(group)}}}}} \\")
        claim = rf"{_esc(r['claim'])} {{\scriptsize\color{{black!60}}({_esc(r['location'])})}}"
        unit = "" if r["unit"] in ("-", "1", "gamma") else rf" {{\scriptsize {_esc(r['unit'])}}}"
        lines.append(
            "{}"
            + " & ".join(
                [
                    claim,
                    _esc(r["published"]) + unit,
                    _esc(r["ours"]),
                    _esc(r["tolerance"]),
                    STATUS_TEX[r["status"]],
                    _esc(r["reason"]),
                ]
            )
            + r" \\"
        )
    if len(inputs):
        ok = inputs[inputs["status"] == "reproduced"]
        bad = inputs[inputs["status"] != "reproduced"]
        lines.append(r"\multicolumn{6}{@{}l}{\emph{input parameters}} \\")
        from hpu.report.tables import SYMBOLS

        names = ", ".join(SYMBOLS.get(i[len("param_") :], _esc(i[len("param_") :])) for i in ok["id"])
        lines.append(
            rf"{len(ok)} printed inputs ({names}) & & & & {STATUS_TEX['reproduced']} & "
            r"config.yaml holds the printed value \\"
        )
        for _, r in bad.iterrows():
            lines.append(
                "{}"
                + " & ".join(
                    [
                        _esc(r["claim"]),
                        _esc(r["published"]),
                        _esc(r["ours"]),
                        _esc(r["tolerance"]),
                        STATUS_TEX[r["status"]],
                        _esc(r["reason"]),
                    ]
                )
                + r" \\"
            )
    lines.append(r"\end{longtable}")
    return "\n".join(lines) + "\n"


def audit_macros(df: pd.DataFrame, manifest: dict) -> str:
    """Macros for the report: status counts, and the published and our value of every claim.

    ``\\hpuAuditReproduced`` ... ``\\hpuAuditNotComputed``, ``\\hpuAuditTotal``; for a claim
    ``interval_lsq_rh``: ``\\hpuPubIntervalLsqRh`` (published), ``\\hpuOursIntervalLsqRh`` and
    its verdict ``\\hpuStatusIntervalLsqRh``.
    """
    from hpu.report.tex import macros

    counts = summary(df)
    values: dict[str, object] = {f"audit_{s}": n for s, n in counts.items()}
    values["audit_total"] = len(df)
    for _, r in df.iterrows():
        values[f"pub_{r['id']}"] = str(r["published"])
        values[f"ours_{r['id']}"] = str(r["ours"])
        values[f"status_{r['id']}"] = str(r["status"])  # the verdict, for prose that quotes it
    return macros(values)


def figure_index(manifest: dict, available: set[str]) -> pd.DataFrame:
    """The 18 figure slots: label, section, caption, status (regenerated / redrawn / not regenerable / not in
    this build) and the reason or the stage that makes it."""
    rows = []
    for f in manifest["figures"]:
        kind = f["kind"]
        if kind == "regenerated" and f["label"] not in available:
            status, note = "not in this build", f"made by the {f['source']} stage, which this build lacks"
        else:
            status = kind
            note = f.get("reason") or f"from results files of the {f['source']} stage"
        rows.append(
            {
                "label": f["label"],
                "section": f["section"],
                "caption": f["caption"],
                "status": status,
                "note": note,
                "source": f["source"],
            }
        )
    return pd.DataFrame(rows, columns=["label", "section", "caption", "status", "note", "source"])


def figure_index_tex(df: pd.DataFrame) -> str:
    """The figure index as a ``longtable``; the label links to the report's figure ``fig:<label>`` if present."""
    head = r"\textbf{label} & \textbf{sec.} & \textbf{caption in the paper} & \textbf{status} & \textbf{how / why} \\"
    lines = longtable_head(
        (0.17, 0.04, 0.31, 0.11, 0.26), r"The 18 figures of the paper, by label.", "tab:figures", head
    )
    for _, r in df.iterrows():
        label = rf"\hpufigref{{{r['label']}}}{{\texttt{{\footnotesize {r['label'].replace('_', chr(92) + '_')}}}}}"
        lines.append(
            "{}"
            + " & ".join([label, _esc(r["section"]), _esc(r["caption"]), _esc(r["status"]), _esc(r["note"])])
            + r" \\"
        )
    lines.append(r"\end{longtable}")
    return "\n".join(lines) + "\n"


def findings_tex(df: pd.DataFrame) -> str:
    """The findings: every claim that deviates or depends on a reading, with its reason, as a list.

    Generated from the audit so that the summary cannot drift from the table.
    """
    lines = [r"\begin{itemize}\itemsep1pt"]
    order = ["stability", "transients", "operating point", "derived parameters", "parameters"]
    body = df[~df["id"].str.startswith("param_")].copy()
    body["_g"] = body["group"].map(lambda g: order.index(g) if g in order else len(order))
    body = body.sort_values("_g", kind="stable")
    for status, head in (("deviates", "Deviates"), ("depends on reading", "Depends on a reading")):
        rows = body[body["status"] == status]
        for _, r in rows.iterrows():
            lines.append(
                rf"\item \textbf{{{head}:}} {_esc(r['claim'])} --- published {_esc(r['published'])}, "
                rf"ours {_esc(r['ours'])}; {_esc(r['reason'])}."
            )
    if len(lines) == 1:
        lines.append(r"\item Every claim of the paper is reproduced under the default reading.")
    n_nc = int((df["status"] == "not computed").sum())
    if n_nc:
        lines.append(rf"\item {n_nc} claims are not computed in this build (their stage is missing).")
    lines.append(r"\end{itemize}")
    return "\n".join(lines) + "\n"
