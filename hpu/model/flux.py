"""Flux-linkage equations (equation_flux) and their inverses.

The d-axis and q-axis flux equations are linear in the currents and EMFs:

    [psi_d, psi_r, psi_rd] = D @ [i_d, E_q, E_rq]
    [psi_q, psi_rq]        = Q @ [i_q, E_rd]

Two readings of the rotor-damper rows exist (see ``model.reading.flux``):

``printed``
    as printed in (equation_flux):
    psi_rd = x_ad^2/x_rd i_d + E_rq + x_ad/x_rd (E_q + E_rq),
    psi_rq = x_aq^2/x_rq i_q - E_rd - x_aq/x_rq E_rd.
``closed_form``
    the reading whose inverse is the closed form the paper gives under "Local
    analysis" (X_d, X_r, X_rd, Z_*, Q_*, Y_q, Y_rq, P_q, P_rq):
    psi_rd = x_ad^2/x_rd i_d + x_ad/x_rd E_q + E_rq,
    psi_rq = x_aq^2/x_rq i_q - E_rd.

The inverses are computed once per parameter set (:class:`hpu.model.params.Parameters`).
"""

from __future__ import annotations

import numpy as np

from hpu.model.readings import reading


def flux_matrices(x_d, x_q, x_ad, x_aq, x_r, x_rd, x_rq, flux: str) -> tuple[np.ndarray, np.ndarray]:
    """The matrices D (3x3) and Q (2x2) of (equation_flux) for a reading."""
    a1, a2 = x_d, x_q
    a3, a4 = x_ad**2 / x_r, x_ad / x_r
    a5, a6 = x_ad**2 / x_rd, x_ad / x_rd
    a7 = x_aq**2 / x_rq
    if reading("flux").check(flux) == "printed":
        D = np.array([[a1, 1.0, 1.0], [a3, 1.0, a4], [a5, a6, 1.0 + a6]])
        Q = np.array([[a2, -1.0], [a7, -1.0 - x_aq / x_rq]])
    else:  # closed_form
        D = np.array([[a1, 1.0, 1.0], [a3, 1.0, a4], [a5, a6, 1.0]])
        Q = np.array([[a2, -1.0], [a7, -1.0]])
    return D, Q


def paper_closed_form_inverse(x_d, x_q, x_ad, x_aq, x_r, x_rd, x_rq) -> dict[str, float]:
    """The closed-form inverse coefficients printed under "Local analysis".

    i_d = X_d psi_d - X_r psi_r + X_rd psi_rd,   i_q = Y_q psi_q - Y_rq psi_rq,
    E_q = Z_d psi_d + Z_r psi_r - Z_rd psi_rd,   E_rd = P_q psi_q - P_rq psi_rq,
    E_rq = -Q_d psi_d + Q_r psi_r + Q_rd psi_rd,
    with a_1..a_7 and b_1 as printed. (The printed Q_d has an unbalanced
    parenthesis, "(b_1 (1 - a_4)"; it is read as b_1 (1 - a_4).)
    """
    a1, a2 = x_d, x_q
    a3, a4 = x_ad**2 / x_r, x_ad / x_r
    a5, a6 = x_ad**2 / x_rd, x_ad / x_rd
    a7 = x_aq**2 / x_rq
    b1 = (a1 - a5) * (a4 - 1) - (a1 * a4 - a3) * (1 - a6)
    return {
        "X_d": (a4 * a6 - 1) / b1,
        "X_r": (a6 - 1) / b1,
        "X_rd": (1 - a4) / b1,
        "Y_q": 1 / (a2 - a7),
        "Y_rq": 1 / (a2 - a7),
        "Z_d": (b1 - (a1 - a5) * (a4 * a6 - 1)) / (b1 * (1 - a6)),
        "Z_r": (a5 - a1) / b1,
        "Z_rd": (b1 + (a1 - a5) * (1 - a4)) / (b1 * (1 - a6)),
        "P_q": a7 / (a2 - a7),
        "P_rq": a2 / (a2 - a7),
        "Q_d": ((a1 - a3) * (a4 * a6 - 1) - b1) / (b1 * (1 - a4)),
        "Q_r": ((a1 - a3) * (a6 - 1) - b1) / (b1 * (1 - a4)),
        "Q_rd": (a3 - a1) / b1,
    }


def closed_form_matrices(coef: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """Arrange the closed-form coefficients as inverse matrices comparable with D^-1, Q^-1."""
    c = coef
    D_inv = np.array(
        [
            [c["X_d"], -c["X_r"], c["X_rd"]],
            [c["Z_d"], c["Z_r"], -c["Z_rd"]],
            [-c["Q_d"], c["Q_r"], c["Q_rd"]],
        ]
    )
    Q_inv = np.array([[c["Y_q"], -c["Y_rq"]], [c["P_q"], -c["P_rq"]]])
    return D_inv, Q_inv
