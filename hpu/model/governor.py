"""Speed-governor nonlinearities, Sec. "Mathematical model of speed governor".

Each function is written once, compiled with numba, and used by the right-hand
side, the Jacobian and the plots. Comparisons use the real part of their
argument so that the functions accept complex input for complex-step
differentiation (the branches are then those of the real point).

The governor chain (Fig. turbina): deadband chi_s, gain sigma, rigid feedback sum
eta = -sigma chi_s(s) - chi_mu(mu_Delta, mu_0), rate limiter chi_rho, servomotor
integrator 1/T_c with stroke stops (xi_rho).
"""

from __future__ import annotations

from numba import njit

#: reading codes (compile-time integers)
DEADBAND_RESPECTED = 0
DEADBAND_NEGLECTED = 1
FORM_DERIVATION = 0
FORM_PRINTED = 1

DEADBAND_CODES = {"respected": DEADBAND_RESPECTED, "neglected": DEADBAND_NEGLECTED}
FORM_CODES = {"derivation": FORM_DERIVATION, "printed": FORM_PRINTED}


@njit(cache=True)
def chi_s(s, z, deadband):
    """Deadband chi_s(s) (Sec. governor): s - z/2 for s >= z/2, s + z/2 for s <= -z/2, else 0.

    With ``deadband == DEADBAND_NEGLECTED`` it is the identity, as the paper's
    Jacobian (j_92 = 1/T_c) implies.
    """
    if deadband == DEADBAND_NEGLECTED:
        return s
    if s.real >= 0.5 * z:
        return s - 0.5 * z
    if s.real <= -0.5 * z:
        return s + 0.5 * z
    return 0.0 * s


@njit(cache=True)
def chi_rho(eta, rho_o, rho_c):
    """Rate limiter chi_rho(eta): eta on [rho_o, rho_c], rho_o below, rho_c above."""
    if eta.real < rho_o:
        return 0.0 * eta + rho_o
    if eta.real > rho_c:
        return 0.0 * eta + rho_c
    return eta


@njit(cache=True)
def chi_mu(mu_D, mu_0, mu_min, mu_max):
    """Stroke saturation chi_mu(mu_Delta, mu_0) of the feedback signal.

    mu_Delta on [mu_min - mu_0, mu_max - mu_0], clamped outside. (The printed third
    case reads "mu_0 + mu_Delta < mu", a typo for "> mu_max".)
    """
    if mu_0 + mu_D.real < mu_min:
        return 0.0 * mu_D + (mu_min - mu_0)
    if mu_0 + mu_D.real > mu_max:
        return 0.0 * mu_D + (mu_max - mu_0)
    return mu_D


@njit(cache=True)
def xi_rho(mu_D, mu_0, rho, mu_min, mu_max):
    """Stroke stop xi_rho(mu_Delta, mu_0): rho when a stop is passed and rho pushes further, else 0."""
    if mu_D.real + mu_0 < mu_min and rho.real < 0.0:
        return rho
    if mu_D.real + mu_0 > mu_max and rho.real > 0.0:
        return rho
    return 0.0 * rho


@njit(cache=True)
def servo_rate(s, mu_D, mu_0, sigma, T_c, z, rho_o, rho_c, mu_min, mu_max, deadband, form):
    """d(mu_Delta)/dt of the governor.

    ``form == FORM_DERIVATION``: (rho - xi_rho)/T_c with rho = chi_rho(-sigma chi_s(s) -
    chi_mu), as derived in eq. (eq_servo). ``form == FORM_PRINTED``: the final printed
    equation chi_rho(-sigma chi_s(s) - chi_mu - xi_rho)/T_c, where xi_rho is evaluated
    with the rate-limited rho of the derivation. Both agree away from the stroke stops.
    """
    eta = -sigma * chi_s(s, z, deadband) - chi_mu(mu_D, mu_0, mu_min, mu_max)
    rho = chi_rho(eta, rho_o, rho_c)
    stop = xi_rho(mu_D, mu_0, rho, mu_min, mu_max)
    if form == FORM_DERIVATION:
        return (rho - stop) / T_c
    return chi_rho(eta - stop, rho_o, rho_c) / T_c
