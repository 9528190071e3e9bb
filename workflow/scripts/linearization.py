"""python-control vs complex step, the printed Jacobian, eig vs Routh-Hurwitz, sign-flip candidates.

Thin: calls hpu.analysis.linear, hpu.analysis.equilibria, hpu.analysis.readings_map.
"""

import numpy as np
import pandas as pd

from hpu.analysis.hopf import boundary_by_bisection, find_hopf_points, unstable_verdicts
from hpu.analysis.linear import (
    charpoly_exact,
    compare_printed_jacobian,
    eigenvalue_error_at,
    linearize_control,
    printed_jacobian,
    routh_hurwitz,
    sign_similarity,
)
from hpu.analysis.operating import critical_mode, operating_point
from hpu.analysis.readings_map import sign_flip_candidates
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
lin = cfg["analysis"]["stability"]["linearization"]
p = build_parameters(cfg)


def grid(spec):
    return np.linspace(spec["start"], spec["stop"], spec["num"])


rows = []
for g in lin["gammas"]:
    eq = operating_point(float(g), p, refined=True)
    if eq.status != "ok":
        rows.append({"gamma": g, "method": "all", "status": "no_equilibrium"})
        continue
    A = eq.jacobian()
    S = sign_similarity()
    cand = {
        "control.linearize": linearize_control(p, eq.x, eq.U, eq.mu_0, eps=lin["control_eps"])[0],
        "control.linearize scaled": linearize_control(p, eq.x, eq.U, eq.mu_0, eps=lin["control_eps"], scaled=True)[0],
        "printed j_ik (S J S)": S @ printed_jacobian(eq.x, eq.U, eq.mu_0, p) @ S,
    }
    for name, At in cand.items():
        rows.append({"gamma": g, "method": name, **eigenvalue_error_at(At, A), "status": "ok"})
write_csv(pd.DataFrame(rows), snakemake.output.linearization)  # noqa: F821

eq = operating_point(float(lin["jacobian_gamma"]), p, refined=True)
A = eq.jacobian()
cmp_rows = compare_printed_jacobian(A, printed_jacobian(eq.x, eq.U, eq.mu_0, p), p)
write_csv(pd.DataFrame(cmp_rows).assign(gamma=lin["jacobian_gamma"]), snakemake.output.printed_jacobian)  # noqa: F821

rh_rows = []
for g in grid(lin["routh_grid"]):
    A = operating_point(float(g), p, refined=True).jacobian()
    ev = np.linalg.eigvals(A)
    c_float = list(np.poly(A))
    c_exact = charpoly_exact(A)
    rf = routh_hurwitz(c_float)
    rx = routh_hurwitz(c_exact)
    coeffs = np.abs(np.array([float(c) for c in c_exact]))
    lam = critical_mode(ev).eigenvalue
    rh_rows.append(
        {
            "gamma": g,
            "max_real": float(ev.real.max()),
            "crit_re": lam.real,
            "crit_im": lam.imag,
            "eig_unstable": bool(ev.real.max() > 0),
            "rh_float_unstable": not rf.stable,
            "rh_float_sign_changes": rf.sign_changes,
            "rh_exact_unstable": not rx.stable,
            "rh_exact_sign_changes": rx.sign_changes,
            "coeff_decades": float(np.log10(coeffs.max() / coeffs.min())),
            "coeff_max_rel_diff": float(
                np.max(np.abs(np.array(c_float) - np.array([float(c) for c in c_exact])) / coeffs)
            ),
        }
    )
write_csv(pd.DataFrame(rh_rows), snakemake.output.routh)  # noqa: F821

# where each test puts the stability boundary near each Hopf point (bisection to 1e-11 in gamma)
verdicts = unstable_verdicts(p)
b_rows = []
for hp in find_hopf_points(p, grid(lin["routh_grid"]), xtol=1e-12):
    row = {"gamma_hopf_brent": hp.gamma}
    for name, f in verdicts.items():
        row[f"gamma_{name}"] = boundary_by_bisection(f, hp.gamma - 1e-3, hp.gamma + 1e-3, xtol=1e-11)
    for name in ("rh_float", "rh_exact"):
        row[f"diff_{name}_vs_eig"] = abs(row[f"gamma_{name}"] - row["gamma_eig"])
    row["diff_eig_vs_brent"] = abs(row["gamma_eig"] - hp.gamma)
    b_rows.append(row)
cols = [
    "gamma_hopf_brent",
    "gamma_eig",
    "gamma_rh_float",
    "gamma_rh_exact",
    "diff_rh_float_vs_eig",
    "diff_rh_exact_vs_eig",
    "diff_eig_vs_brent",
]
write_csv(pd.DataFrame(b_rows, columns=cols), snakemake.output.boundaries)  # noqa: F821

write_csv(pd.DataFrame(sign_flip_candidates(p, grid(lin["candidates_grid"]))), snakemake.output.candidates)  # noqa: F821
