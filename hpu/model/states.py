"""The state vector of system (model), in the paper's order (Sec. "Analysis of transient processes").

    x = (theta_D, s, Q, psi_d, psi_q, psi_r, psi_rd, psi_rq, mu_D)

Names, units and typeset symbols only: a module without numba, so that the tables and
figures that label states do not load the compiled model (:mod:`hpu.model.equations`).
"""

STATE_NAMES = ("theta_D", "s", "Q", "psi_d", "psi_q", "psi_r", "psi_rd", "psi_rq", "mu_D")
STATE_UNITS = ("rad", "p.u.", "m^3/s", "p.u.", "p.u.", "p.u.", "p.u.", "p.u.", "p.u.")
STATE_TEX = (
    r"\theta_\Delta",
    "s",
    "Q",
    r"\Psi_d",
    r"\Psi_q",
    r"\Psi_r",
    r"\Psi_{rd}",
    r"\Psi_{rq}",
    r"\mu_\Delta",
)
N_STATES = len(STATE_NAMES)
