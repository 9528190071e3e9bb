"""Hopf points of the operating equilibrium and the critical real part over gamma. Thin: calls hpu.analysis.hopf."""

import numpy as np
import pandas as pd

from hpu.analysis.cycles import Solver, amplitude_check
from hpu.analysis.hopf import find_hopf_points, predicted_amplitude, scan_critical
from hpu.analysis.operating import critical_mode, participation_factors
from hpu.io import write_csv
from hpu.model.equations import STATE_NAMES, jacobian, pack
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
hc = cfg["analysis"]["stability"]["hopf"]
p = build_parameters(cfg)
solver = Solver.from_config(cfg["analysis"]["solver"])
labels = {
    "variant": cfg["model"].get("variant", "faithful"),
    **{f"reading_{k}": v for k, v in cfg["model"]["reading"].items()},
    "T_c": p.T_c,
    "sigma": p.sigma,
}
gammas = np.linspace(hc["gamma_grid"]["start"], hc["gamma_grid"]["stop"], hc["gamma_grid"]["num"])
hps = find_hopf_points(
    p, gammas, xtol=hc["xtol"], h_transversal=hc["h_transversal"], h_forms=hc["h_forms"]
)
rows = []
for hp in hps:
    row = {**labels, **hp.row()}
    # normal-form amplitude of theta_D and s at Re(lambda) = 1e-4 on the unstable side (for the cycles stage)
    amp = predicted_amplitude(hp, 1e-4)
    row.update({"amp_theta_D_at_alpha_1e-4": amp["theta_D"], "amp_s_at_alpha_1e-4": amp["s"]})
    # the same prediction against a shooting orbit at small alpha (peak-to-peak s; ratio 1 + O(alpha))
    chk = amplitude_check(hp, p, solver, hc["amplitude_check_epsilon"])
    row.update({f"amp_check_{k}": chk[k] for k in ("alpha", "s_pred", "s_cycle", "ratio", "status")})
    ev, pf = participation_factors(jacobian(hp.x0, hp.gamma * p.U_nom, hp.mu_0, pack(p)))
    row.update({f"pf_{n}": float(v) for n, v in zip(STATE_NAMES, pf[:, critical_mode(ev).index], strict=True)})
    rows.append(row)
cols = (
    list(labels)
    + [
        "gamma",
        "omega",
        "period",
        "dRe_dgamma",
        "l1",
        "criticality",
        "direction",
        "mu_0",
        "status",
        "reason",
        "amp_theta_D_at_alpha_1e-4",
        "amp_s_at_alpha_1e-4",
        "amp_check_alpha",
        "amp_check_s_pred",
        "amp_check_s_cycle",
        "amp_check_ratio",
        "amp_check_status",
    ]
    + [f"pf_{n}" for n in STATE_NAMES]
)
write_csv(pd.DataFrame(rows, columns=cols), snakemake.output.hopf)  # noqa: F821
crit = scan_critical(gammas, p)
write_csv(pd.DataFrame({"gamma": gammas, "crit_re": crit[:, 0], "crit_im": crit[:, 1]}), snakemake.output.scan)  # noqa: F821
