"""The dimensionally consistent per-unit model (``model.variant: consistent``).

The equations are those of :func:`hpu.model.equations.rhs` (system (model) of the paper); only the
parameter set differs. The mapping is a list of named changes (:data:`CHANGES`), each
applicable alone, that :func:`apply_changes` applies to the faithful parameter set (a plain
dict, :meth:`hpu.model.params.Parameters.to_dict`); applying all of them gives the consistent
parameter set, in which

* the generator is per unit on S_b = P_rated / cos(phi_rated), U_b = 15.75 kV and the
  electrical base frequency omega_b = 2 pi f (Kundur 1994, Sec. 3.4). The packed
  ``omega_0`` is omega_b = 2 pi 50 rad/s, so the stator equations and
  d(theta)/dt = omega_0 s use the electrical frequency and theta is the electrical
  load angle; U is in p.u. (U_nom = 1);
* the time constants T_r, T_rd, T_rq stay in seconds. In the paper's formulas
  T_rd = x_rd / (omega_0 r_rd) with r_rd proportional to 1 / omega_0, so omega_0 cancels:
  T_rd and T_rq do not depend on the base frequency; recomputing with omega_b changes
  only the per-unit resistances r_rd, r_rq (by the factor p = 21), which the model
  does not use (:func:`hpu.analysis.consistent.damper_resistances`);
* the operating point is the rated one: P = P_rated at U = 1 p.u. with the rated power
  factor cos(phi) = 0.9 (overexcited). E_r and the load angle theta_0 solve
  P_e = P_rated / S_b, Q_e = P_e tan(phi) (:func:`rated_operating_point`); the paper's
  theta_0 = arccos 0.9 is a power-factor angle, not a load angle;
* T_J = 2H = J omega_m^2 / S_b with the mechanical omega_m = 2 pi f / p
  (= 2 pi 142.86 / 60 rad/s);
* the turbine coefficient k is derived, not fitted: the turbine term equals the rated
  mechanical torque M_G(rated) [p.u.] at the rated flow Q_nom and the head p_u - p_l
  (:func:`hpu.model.units.turbine_coefficient`); C, S, l, rho, p_u - p_l are the paper's
  physical values, so the water-starting time T_w is physical;
* the governor has typical values (IEEE Working Group 1992): sigma = 1 / R_p (permanent
  droop), T_c the gate-servo time constant, gate-velocity and stroke limits.

The changes are listed in :data:`CHANGES` in the order they are applied. Two of them are
changes of frame that rescale the quantities depending on them, so that a change applied
alone changes one thing: ``per_unit_voltage`` (U_nom = 1 with E_r, k and T_J rescaled; an
exact symmetry of the equations) and ``electrical_omega`` (omega_0 = omega_b in the angle
and stator equations, k rescaled so that the turbine torque is unchanged). The others set
one quantity (or a group, justified in its entry) to its consistent value in the current
frame. This module imports no other hpu model module: :func:`hpu.model.params.build_parameters`
calls :func:`consistent_parameters`; the analyses of the variant are in
:mod:`hpu.analysis.consistent` and :mod:`hpu.analysis.attribution`.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from hpu.model.entries import ConfigError, parameter_values
from hpu.model.units import (
    bases,
    head_pressure,
    hydraulic_efficiency,
    inertia_constant_2H,
    moment_of_inertia,
    rate_limit_to_rho,
    turbine_coefficient,
    water_starting_time,
)

#: the flux reading of the consistent variant: the closed-form reading is the Park model
#: with one mutual reactance per axis (the printed psi_rd, psi_rq rows have extra terms)
CONSISTENT_FLUX = "closed_form"


# ----------------------------------------------------------------------------------------
# The parameter mapping
# ----------------------------------------------------------------------------------------


def consistent_values(config: dict) -> dict[str, float]:
    """The ``value`` of each entry of ``config["parameters"]["consistent"]``."""
    if "consistent" not in config.get("parameters", {}):
        raise ConfigError("config key parameters.consistent: missing; required when model.variant = 'consistent'")
    return parameter_values(config, "consistent")


def electrical_power(U, theta, i_d, i_q):
    """Active power P_e = u_d i_d + u_q i_q [p.u.] delivered to the network.

    With u_d = -U sin(theta), u_q = U cos(theta) (Sec. generator). In the per-unit system of
    Kundur (1994, Sec. 3.4) the power is u_d i_d + u_q i_q, without the 3/2 of the paper's
    P(U, theta). At the steady state P_e = M_G - r (i_d^2 + i_q^2).
    """
    return -U * np.sin(theta) * i_d + U * np.cos(theta) * i_q


def reactive_power(U, theta, i_d, i_q):
    """Reactive power Q_e [p.u.] delivered to the network, positive when overexcited.

    Q_e = u_d i_q - u_q i_d = -U (sin(theta) i_q + cos(theta) i_d). The sign is fixed so that
    raising the excitation E_r raises Q_e (tests/test_consistent.py checks dQ_e/dE_r > 0).
    """
    return -U * (np.sin(theta) * i_q + np.cos(theta) * i_d)


def _currents(U, theta, E_r, r, x_d, x_q):
    """Steady stator currents; the same formula as :func:`hpu.model.equations.steady_currents`."""
    det = r**2 + x_d * x_q
    s, c = np.sin(theta), np.cos(theta)
    i_d = (r * U * s + x_q * (U * c - E_r)) / det
    i_q = (x_d * U * s - r * U * c + r * E_r) / det
    return i_d, i_q


@dataclass(frozen=True)
class RatedPoint:
    """The rated operating point of the consistent model (p.u. on S_b unless stated)."""

    U: float
    P: float
    Q: float
    E_r: float
    theta_0: float  # rad, electrical load angle
    i_d: float
    i_q: float
    M_G: float  # electrical torque = turbine torque at the rated point


#: fsolve's relative step tolerance for the rated point: the solution to round-off (two unknowns of order one),
#: a method constant, not a setting (MINPACK stops at the last representable improvement on every machine)
RATED_POINT_XTOL = 1e-14
#: the largest residual (p.u. of power) a solved rated point may keep: a check that fsolve found the root,
#: four orders above its round-off, not a setting (it changes no number, only whether one is refused)
RATED_POINT_RESIDUAL_CHECK = 1e-10


def rated_operating_point(r: float, x_d: float, x_q: float, P: float, cos_phi: float, U: float = 1.0) -> RatedPoint:
    """E_r and the load angle theta_0 giving P at voltage U with power factor cos_phi (overexcited).

    Solves P_e(U, theta, E_r) = P and Q_e(U, theta, E_r) = P tan(phi) with the steady state
    of the stator equations (s = 0, E_q = E_r, E_rd = E_rq = 0), starting from the phasor
    estimate of the salient-pole machine (Kundur 1994, Sec. 3.6: E_Q = U + (r + j x_q) I).
    """
    Q = P * math.tan(math.acos(cos_phi))
    I = complex(P, -Q) / U  # current phasor, network voltage on the real axis
    E_Q = U + complex(r, x_q) * I
    theta_guess = math.atan2(E_Q.imag, E_Q.real)
    E_guess = abs(E_Q) + (x_d - x_q) * abs(I) * math.sin(theta_guess + math.acos(cos_phi))

    def residual(z):
        theta, E_r = z
        i_d, i_q = _currents(U, theta, E_r, r, x_d, x_q)
        return [electrical_power(U, theta, i_d, i_q) - P, reactive_power(U, theta, i_d, i_q) - Q]

    from scipy.optimize import fsolve  # here: every job builds parameters, few need the rated point (0.4 s)

    sol, info, ier, msg = fsolve(residual, [theta_guess, E_guess], xtol=RATED_POINT_XTOL, full_output=True)
    theta_0, E_r = float(sol[0]), float(sol[1])
    if ier != 1 or max(abs(v) for v in residual(sol)) > RATED_POINT_RESIDUAL_CHECK:
        raise RuntimeError(f"rated_operating_point: no solution for P = {P}, cos_phi = {cos_phi}: {msg}")
    i_d, i_q = _currents(U, theta_0, E_r, r, x_d, x_q)
    M_G = (x_d - x_q) * i_d * i_q + E_r * i_q  # = hpu.analysis.balance.generator_torque_st
    return RatedPoint(U, P, Q, E_r, theta_0, float(i_d), float(i_q), float(M_G))


def consistent_inputs(config: dict) -> dict:
    """Everything of ``config`` that :func:`consistent_targets` reads: the readings and the values of the
    generator, turbine, base and consistent groups (what a rule's parameter digest covers, without
    solving for the rated point: the workflow computes digests at every invocation, SciPy unimported)."""
    return {
        "reading": dict(config["model"]["reading"]),
        "generator": parameter_values(config, "generator"),
        "turbine": parameter_values(config, "turbine"),
        # of the base group only the rated power: the consistent bases are P_rated / cos(phi_rated), not the
        # faithful model's S_b, so a change of S_b must not re-run the consistent model's analyses
        "base": {"P_rated": parameter_values(config, "base")["P_rated"]},
        "consistent": consistent_values(config),
    }


def consistent_targets(config: dict) -> dict[str, float]:
    """The numbers of the consistent mapping that need no generator derivation (p.u. on S_b).

    Bases, the rated point (E_r, theta_0), T_J = 2H, the turbine coefficient k, the
    water-starting time, the governor (sigma = 1/R_p, T_c = T_g, rate limits, stroke, z).
    The single place where these numbers are computed; :data:`CHANGES` reads them and
    :func:`hpu.analysis.consistent.consistent_summary` adds the derived reactances. They are
    a function of :func:`consistent_inputs` alone.
    """
    inputs = consistent_inputs(config)
    reading, gen, tur, base, con = (inputs[k] for k in ("reading", "generator", "turbine", "base", "consistent"))
    B = bases(base["P_rated"], con["cos_phi_rated"], gen["U_nom"], gen["f"], int(gen["p"]))
    length = {"list": tur["l_list"], "table": tur["l_table"]}.get(reading["penstock_length"])
    if length is None:
        raise ValueError(f"model.reading.penstock_length: {reading['penstock_length']!r} is not one of 'list', 'table'")
    rated = rated_operating_point(gen["r"], gen["x_d"], gen["x_q"], base["P_rated"] / B.S_b, con["cos_phi_rated"])
    dp = head_pressure(tur["p_u"], tur["p_l"])
    S = math.pi / 4.0 * tur["D"] ** 2
    T_c = con["T_g"]
    rho_lim = rate_limit_to_rho(con["gate_rate"], T_c)
    T_J = inertia_constant_2H(moment_of_inertia(gen["J"], reading["J_printed"]), B.omega_m, B.S_b)
    return {
        "S_b": B.S_b, "U_b": B.U_b, "I_b": B.I_b, "Z_b": B.Z_b, "psi_b": B.psi_b, "M_b": B.M_b,
        "omega_b": B.omega_b, "omega_m": B.omega_m, "n_m_rpm": B.omega_m * 60.0 / (2.0 * math.pi),
        "T_J": T_J, "H": T_J / 2.0, "E_r": rated.E_r, "theta_0": rated.theta_0,
        "theta_0_paper": math.acos(gen["cos_theta_0"]), "P_rated_pu": rated.P, "Q_rated_pu": rated.Q,
        "i_d_rated": rated.i_d, "i_q_rated": rated.i_q, "M_T_rated": rated.M_G,
        "k": turbine_coefficient(rated.M_G, B.omega_b, tur["Q_nom"], dp),
        "eta": hydraulic_efficiency(rated.M_G, B.S_b, tur["Q_nom"], dp), "dp": dp, "S": S, "l": length,
        "T_w": water_starting_time(length, S, tur["rho"], tur["Q_nom"], dp),
        "mu_rated": tur["Q_nom"] / (tur["C"] * math.sqrt(dp)), "sigma": 1.0 / con["R_p"], "T_c": T_c,
        "rho_o": -rho_lim, "rho_c": rho_lim, "sigma_transient": 1.0 / con["r_temp"],
        "mu_min": con["mu_min"], "mu_max": con["mu_max"], "z": con["z"],
    }  # fmt: skip


# ----------------------------------------------------------------------------------------
# The mapping as a list of named changes
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Change:
    """One named difference between the faithful and the consistent parameter set.

    ``apply(d, t)`` returns a copy of the parameter dict ``d`` with this change made, the
    consistent values taken from ``t`` (:func:`consistent_targets`) in the frame of ``d``
    (its U_nom and omega_0). ``group`` justifies, in one sentence, why several fields move
    together; empty when the change sets one quantity.
    """

    name: str
    label: str  # short text for tables and figures
    tex: str  # the same in LaTeX
    fields: tuple[str, ...]
    apply: Callable[[dict, dict], dict]
    group: str = ""


def _set(**values) -> Callable[[dict, dict], dict]:
    """A change that sets fields to the targets' values (``name=target_key``)."""

    def apply(d, t):
        return d | {field: t[key] for field, key in values.items()}

    return apply


def _per_unit_voltage(d, t):
    c = d["U_nom"]  # U in units of U_nom: fluxes and E_r scale by 1/c, torques by 1/c^2
    return d | {"U_nom": d["U_nom"] / c, "E_r": d["E_r"] / c, "k": d["k"] / c**2, "T_J": d["T_J"] / c**2}


def _electrical_omega(d, t):
    ratio = t["omega_b"] / d["omega_0"]  # k / omega_0^2 (the turbine torque) is kept
    return d | {"omega_0": t["omega_b"], "k": d["k"] * ratio**2}


def _inertia(d, t):
    return d | {"T_J": t["T_J"] * d["U_nom"] ** 2, "inertia": "base_power"}


def _excitation(d, t):
    return d | {"E_r": t["E_r"] * d["U_nom"]}


def _turbine_k(d, t):
    return d | {"k": t["k"] * (d["omega_0"] / t["omega_b"]) ** 2 * d["U_nom"] ** 2}


def _flux(d, t):
    return d | {"flux": CONSISTENT_FLUX}


#: the changes from the faithful to the consistent parameter set, in the order applied
CHANGES: tuple[Change, ...] = (
    Change("per_unit_voltage", "U in p.u. (U_nom = 1)", r"$U$ in p.u.", ("U_nom", "E_r", "k", "T_J"), _per_unit_voltage,
           "a change of the unit of U alone rescales the fluxes and E_r by 1/U_nom and the torques by 1/U_nom^2, "
           "so E_r, k and T_J follow to keep the same equations in the new unit"),
    Change("electrical_omega", "omega_0 = 2 pi f (electrical)", r"$\omega_0 = 2\pi f$", ("omega_0", "k"),
           _electrical_omega,
           "omega_0 is one constant of the angle, stator and turbine terms; k is rescaled with it so that the "
           "turbine torque k/omega_0^2 stays, and the change is that of the electrical equations"),
    Change("inertia_2H", "T_J = 2H on S_b", r"$T_J = 2H$", ("T_J",), _inertia),
    Change("excitation_rated", "E_r of the rated point", r"$E_r$ rated", ("E_r",), _excitation),
    Change("load_angle_rated", "theta_0 of the rated point", r"$\theta_0$ rated", ("theta_0",),
           _set(theta_0="theta_0")),
    Change("turbine_k_rated", "k from the rated point", r"$k$ rated", ("k",), _turbine_k),
    Change("governor_sigma", "sigma = 1/R_p", r"$\sigma = 1/R_p$", ("sigma",), _set(sigma="sigma")),
    Change("governor_T_c", "T_c = T_g", r"$T_c = T_g$", ("T_c",), _set(T_c="T_c")),
    Change("stroke_mu_max", "mu_max = 1", r"$\mu_{max} = 1$", ("mu_max", "mu_min"),
           _set(mu_max="mu_max", mu_min="mu_min"),
           "the stroke limits are one pair of gate positions"),
    Change("rate_limits", "rate limits +-gate_rate T_c", r"$\rho_c = -\rho_o$", ("rho_o", "rho_c"),
           _set(rho_o="rho_o", rho_c="rho_c"),
           "the opening and closing limits are one symmetric gate-velocity limit"),
    Change("deadband_width", "z = 30 mHz", r"$z$ = 30\,mHz", ("z",), _set(z="z")),
    Change("flux_park", "flux: Park (closed form)", "Park flux", ("flux",), _flux),
)  # fmt: skip

CHANGE_NAMES = tuple(c.name for c in CHANGES)


def change(name: str) -> Change:
    """The :class:`Change` called ``name``."""
    for c in CHANGES:
        if c.name == name:
            return c
    raise KeyError(f"change {name!r}: not one of {', '.join(CHANGE_NAMES)}")


def apply_changes(d: dict, targets: dict, names: Iterable[str] = CHANGE_NAMES) -> dict:
    """A copy of the parameter dict ``d`` with the named changes made, in the order of :data:`CHANGES`."""
    wanted = set(names)
    unknown = wanted - set(CHANGE_NAMES)
    if unknown:
        raise KeyError(f"apply_changes: unknown change(s) {sorted(unknown)}; allowed: {', '.join(CHANGE_NAMES)}")
    out = dict(d)
    for c in CHANGES:
        if c.name in wanted:
            out = c.apply(out, targets)
    return out


def consistent_parameters(config: dict, faithful: dict) -> dict:
    """The consistent parameter dict: every change of :data:`CHANGES` applied to ``faithful``.

    Readings kept from ``model.reading``: ``derived`` (published or recomputed reactances;
    T_rd and T_rq do not depend on the base frequency), ``penstock_length``, ``deadband``
    ``governor_form`` and ``stroke_limit``. Readings replaced: ``flux`` (always closed_form, the Park model),
    ``inertia`` (2H on S_b), ``omega_0`` (electrical 2 pi f).
    """
    return apply_changes(faithful, consistent_targets(config))


def variant_config(config: dict, variant: str) -> dict:
    """A copy of ``config`` with ``model.variant`` set (to run both variants from one config)."""
    if variant not in ("faithful", "consistent"):
        raise ValueError(f"variant_config: variant {variant!r} is not one of 'faithful', 'consistent'")
    cfg = copy.deepcopy(config)
    cfg["model"]["variant"] = variant
    return cfg
