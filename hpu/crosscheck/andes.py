"""The consistent model against ANDES (GENROU + HYGOV / HYGOVDB), issue 17.

ANDES (Cui, Li, Tomsovic, "Hybrid symbolic-numeric framework for power system modeling
and analysis", IEEE Trans. PWRS 36(2), 2021) is a phasor-domain power-system tool. Its
round-rotor machine ``GENROU`` and its hydro governor ``HYGOV`` (``HYGOVDB`` with a speed
deadband) are the PSS/E models of those names. This module builds, from ``config.yaml``,
one machine on an infinite bus (SMIB) whose data are the ``model.variant: consistent``
parameter set of :func:`hpu.model.params.build_parameters`, and compares ANDES's
eigenvalues (``EIG``) and time-domain simulation (``TDS``) with hpu's.

The mapping (every decision; the report's Table ``andes-mapping`` prints it):

* **Bases.** The ANDES system base is S_b (``parameters.base.P_rated`` /
  ``parameters.consistent.cos_phi_rated``), the machine rating Sn = S_b, Vn = U_nom,
  fn = f = 50 Hz, so the machine's per-unit values are ANDES's system per-unit values, and
  ANDES's d(delta)/dt = 2 pi fn (omega - 1) is hpu's d(theta)/dt = omega_0 s.
* **The network.** Bus 1 (the machine) and bus 2, joined by a lossless line of reactance
  x_e (``analysis.andes.x_line``). Bus 2 is the slack, held at U = gamma U_nom, angle 0: the
  infinite bus. A line is needed because the machine and the slack cannot share a bus in
  ANDES. hpu gets the same line exactly: a series reactance in the stator circuit adds to
  the leakage, x_d -> x_d + x_e, x_q -> x_q + x_e (its flux transients included).
* **Conventions.** ANDES's (vd, vq, Id, Iq, delta, vf) are hpu's (U sin theta, U cos theta,
  -i_d, i_q, theta, E_r); both powers are vd Id + vq Iq.
* **The d axis** (field and one damper, ``flux: closed_form``, one mutual reactance x_ad):
  GENROU is the Sauer-Pai form of the same two-circuit d axis, exact with x_l = x_d - x_ad,
  x'_d = x_d - x_ad^2 / x_r, x''_d = x_l + 1 / (1/x_ad + 1/(x_r - x_ad) + 1/(x_rd - x_ad)),
  T'_d0 = T_r (field open-circuit constant) and T''_d0 = T_rd (x_rd - x_ad + x'_d - x_l) / x_rd
  (damper constant with the field leakage in parallel with x_ad; Sauer and Pai 1998, Sec. 3.5).
* **The q axis.** hpu's machine has one q-axis rotor circuit, GENROU two. The transient one
  is made inert by x'_q = x_q: then GENROU's e'_d obeys T'_q0 de'_d/dt = -e'_d, starts at 0 and
  stays there, and its sub-transient circuit is hpu's damper: x''_q = x_l + 1 / (1/x_aq +
  1/(x_rq - x_aq)), T''_q0 = T_rq. T'_q0 (``analysis.andes.Tq10``) then only sets the
  decoupled eigenvalue -1/T'_q0 of ANDES.
* **x''_q = x''_d.** ANDES's GENROU initialises only with x''_q = x''_d (its docstring). The
  data sheet has x''_d = 0.30, x''_q = 0.31; ANDES gets x''_d for both. hpu's eigenvalues are
  also computed for the machine "as mapped" (x_rq changed so that x''_q = x''_d, T_rq kept),
  which isolates the effect of this one change.
* **Saturation off**: S10 = 0, S12 = 1 (ANDES's GENROU note: then SAT_B = 0).
* **Inertia and damping**: M = T_J = 2H (on S_b), D = 0; stator resistance ra = r.
* **The water column** is HYGOV's rigid column: per unit of Q_b = C sqrt(p_u - p_l) (the flow at
  full gate, mu = 1, and rated head), HYGOV's gate g is hpu's mu, h = (q/g)^2 is p/(p_u - p_l), and
  hpu's dQ/dt = S/(l rho) (p_u - p_l - Q^2/(C mu)^2) becomes dq/dt = (1 - h)/T_w with
  T_w = l rho Q_b / (S (p_u - p_l)).
* **The turbine**: hpu's torque k Q^3/(C^2 mu^2 omega_0^2 (1+s)) is the power A_t h q over the
  speed 1 + s, with A_t = k Q_b (p_u - p_l) / omega_0^2 (= M_T(mu = 1) of the balance equation)
  and no no-load flow, q_NL = 0. ANDES's torque is the power minus D_t g (omega - 1); the
  linearisations agree when D_t = A_t (at any equilibrium h = 1, q = g: d(A_t h q/(1+s))/ds =
  -A_t g). Away from the equilibrium the two differ in second order.
* **The governor**: hpu's is a droop governor with a servo lag, d(mu_D)/dt = (-sigma s - mu_D)/T_c
  (R_p = 1/sigma, T_c = T_g). HYGOV has in front of its servo (T_g) a PI governor with permanent
  droop R and temporary droop r, c = (1/r + 1/s) e with e = (P_ref - dw - R c) filtered by T_f
  (ANDES 2.0.0 integrates e with unit gain; its T_r is declared but unused). As r/R -> 0 and
  T_f -> 0, c -> (P_ref - dw)/R, which is hpu's governor: R = 1/sigma, T_g = T_c, r = R *
  ``analysis.andes.r_over_R``, T_f = ``analysis.andes.Tf``; hpu has no such time constants, so both
  are small, and the swing mode's dependence on them is reported (``governor_sensitivity``).
* **Gate limits**: GMAX, GMIN = mu_max, mu_min; VELM = rho_c / T_c, hpu's gate velocity limit.
  ANDES limits the rate of the PI's integral part, hpu the servo's; neither acts at an
  equilibrium, so neither enters the eigenvalues.
* **The deadband** (``model.reading.deadband: respected``): HYGOVDB with db_L = -z/2, db_U = z/2
  on the speed deviation; ANDES's DeadBand1 is hpu's chi_s (no step at the band's edges).
* **The operating point** is hpu's: at U = gamma U_nom, the load angle theta_0 and E_r are
  fixed and mu_0 solves the balance equation. ANDES's power flow gets P(gamma) and the terminal
  voltage of that equilibrium (a PV bus), and GENROU's initialisation recovers delta = theta_0,
  vf = E_r and HYGOV's g = mu_0 (the checks ``delta_err``, ``vf_err``, ``gate_err``).

What the comparison cannot show: ANDES is a phasor tool, its stator is algebraic (GENROU uses
ANDES's ``Flux0``: no flux transients and omega = 1 in the stator voltages). hpu's stator-flux
pair (at the network frequency in the consistent model) has no counterpart; hpu's eigenvalues
are therefore also computed with the stator transients removed (the quasi-steady reduction of
the linearisation, :func:`reduced_jacobian`), with and without the speed voltages.
"""

from __future__ import annotations

import copy
import logging
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from hpu.analysis.balance import turbine_torque_st
from hpu.analysis.integrator import integrate
from hpu.analysis.operating import critical_mode, operating_point, participation_factors
from hpu.config import parameter_values
from hpu.crosscheck.optional import report_includes
from hpu.model.consistent import variant_config
from hpu.model.equations import STATE_NAMES, jacobian, pack, steady_currents
from hpu.model.params import Parameters, build_parameters

logger = logging.getLogger(__name__)

GEN_BUS, INF_BUS = 1, 2
#: hpu's stator flux states (removed in the quasi-steady reduction)
STATOR = (STATE_NAMES.index("psi_d"), STATE_NAMES.index("psi_q"))
#: ANDES state names of the electromechanical states
ANDES_EM = ("delta GENROU G1", "omega GENROU G1")
#: hpu variants of the small-signal comparison: (name, machine as mapped (x''_q = x''_d), reduction)
HPU_VARIANTS = (
    ("full", False, None),
    ("reduced", False, "quasi_steady"),
    ("mapped_full", True, None),
    ("mapped_reduced", True, "quasi_steady"),
    ("mapped_reduced_w1", True, "quasi_steady_omega_1"),
)


class AndesMissing(RuntimeError):
    """ANDES is not installed."""


def andes_missing_reason() -> str | None:
    """Why the ANDES cross-check cannot run here (``None`` if ANDES is installed; found without importing it)."""
    from importlib.util import find_spec

    if find_spec("andes") is None:
        return "ANDES is not installed; pip install 'andes>=2.0' (it is in the 'test' extra)"
    return None


def andes_in_report(setting: bool | str) -> bool:
    """Whether the report includes the cross-check: ``analysis.andes.in_report`` (``"auto"``: if ANDES is installed)."""
    return report_includes(setting, andes_missing_reason)


#: the former names, kept for this session (branches merged later may still use them)
missing_reason = andes_missing_reason
in_report = andes_in_report


# ---------------------------------------------------------------------------
# parameters
# ---------------------------------------------------------------------------
def consistent_model(config: dict) -> Parameters:
    """The consistent variant's :class:`Parameters` (``build_parameters`` with model.variant = consistent)."""
    return build_parameters(variant_config(config, "consistent"))


def with_line(p: Parameters, x_e: float) -> Parameters:
    """hpu's machine behind a series reactance x_e: x_d + x_e, x_q + x_e (the leakage grows, x_ad, x_aq stay)."""
    return p.replace(x_d=p.x_d + x_e, x_q=p.x_q + x_e)


def subtransient(p: Parameters) -> dict[str, float]:
    """x_l, x'_d, x''_d, x''_q and T''_d0 of hpu's machine (the circuit of the closed-form flux reading)."""
    x_l = p.x_d - p.x_ad
    x_fd = p.x_r - p.x_ad  # field leakage
    x_1d = p.x_rd - p.x_ad  # d damper leakage
    x_1q = p.x_rq - p.x_aq  # q damper leakage
    x_d1 = x_l + 1.0 / (1.0 / p.x_ad + 1.0 / x_fd)
    return {
        "x_l": x_l,
        "x_d1": x_d1,
        "x_d2": x_l + 1.0 / (1.0 / p.x_ad + 1.0 / x_fd + 1.0 / x_1d),
        "x_q2": x_l + 1.0 / (1.0 / p.x_aq + 1.0 / x_1q),
        "T_d20": p.T_rd * (x_1d + x_d1 - x_l) / p.x_rd,
    }


def as_mapped(p: Parameters) -> Parameters:
    """hpu's machine with x''_q = x''_d, as GENROU needs (x_rq = x_aq^2 / (x_q - x''_d); T_rq kept)."""
    return p.replace(x_rq=p.x_aq**2 / (p.x_q - subtransient(p)["x_d2"]))


def base_values(config: dict) -> dict[str, float]:
    """ANDES's bases: S_b [MVA], U_nom [kV], f [Hz] from the config."""
    gen = parameter_values(config, "generator")
    base = parameter_values(config, "base")
    cos_phi = parameter_values(config, "consistent")["cos_phi_rated"]
    return {"S_b": base["P_rated"] / cos_phi / 1e6, "V_n": gen["U_nom"] / 1e3, "f": gen["f"]}


def flow_base(p: Parameters) -> float:
    """Q_b = C sqrt(p_u - p_l) [m^3/s]: the flow at full gate and rated head (HYGOV's q = 1)."""
    return p.C * math.sqrt(p.p_u - p.p_l)


def genrou_values(p: Parameters, Tq10: float) -> dict[str, float]:
    """GENROU's parameters of hpu's machine (module docstring); the q-axis transient circuit inert."""
    st = subtransient(p)
    return {
        "ra": p.r,
        "xl": st["x_l"],
        "xd": p.x_d,
        "xq": p.x_q,
        "xd1": st["x_d1"],
        "xq1": p.x_q,  # inert q-axis transient circuit
        "xd2": st["x_d2"],
        "xq2": st["x_d2"],  # GENROU initialises only with xq2 = xd2
        "Td10": p.T_r,
        "Td20": st["T_d20"],
        "Tq10": Tq10,
        "Tq20": p.T_rq,
        "M": p.T_J,
        "D": 0.0,
        "S10": 0.0,
        "S12": 1.0,
    }


def hygov_values(p: Parameters, r_over_R: float, Tf: float, Tr: float) -> dict[str, float]:
    """HYGOV's parameters of hpu's water column, turbine and governor (module docstring)."""
    dp = p.p_u - p.p_l
    Q_b = flow_base(p)
    A_t = turbine_torque_st(1.0, p)  # = k Q_b dp / omega_0^2
    R = 1.0 / p.sigma
    values = {
        "R": R,
        "r": R * r_over_R,
        "Tr": Tr,
        "Tf": Tf,
        "Tg": p.T_c,
        "VELM": p.rho_c / p.T_c,
        "GMAX": p.mu_max,
        "GMIN": p.mu_min,
        "Tw": p.l * p.rho * Q_b / (p.S * dp),
        "At": A_t,
        "Dt": A_t,
        "qNL": 0.0,
    }
    if p.deadband == "respected":
        values.update(dbL=-p.z / 2.0, dbU=p.z / 2.0)
    return values


def governor_model(p: Parameters) -> str:
    """HYGOV, or HYGOVDB for the respected deadband."""
    return "HYGOVDB" if p.deadband == "respected" else "HYGOV"


#: the mapping table of the report: (ANDES model, parameter, hpu source, note), source and note in LaTeX
MAPPING_NOTES = (
    ("GENROU", "M", r"$T_J$", r"$2H$ on $S_b$"),
    ("GENROU", "ra", r"$r$", ""),
    ("GENROU", "xd", r"$x_d$", ""),
    ("GENROU", "xq", r"$x_q$", ""),
    ("GENROU", "xl", r"$x_d-x_{ad}$", r"stator leakage $x_s$"),
    ("GENROU", "xd1", r"$x_d-x_{ad}^2/x_r$", r"$x'_d$"),
    ("GENROU", "xd2", r"$x_l+(1/x_{ad}+1/x_{fd}+1/x_{1d})^{-1}$", r"circuit $x''_d$"),
    ("GENROU", "xq2", r"$=x''_d$", r"GENROU needs $x''_q=x''_d$"),
    ("GENROU", "xq1", r"$x_q$", "q-axis transient circuit inert"),
    ("GENROU", "Td10", r"$T_r$", "field, open circuit"),
    ("GENROU", "Td20", r"$T_{rd}(x_{1d}+x'_d-x_l)/x_{rd}$", r"Sauer--Pai $T''_{d0}$"),
    ("GENROU", "Tq10", "config", r"inert: only the eigenvalue $-1/T'_{q0}$"),
    ("GENROU", "Tq20", r"$T_{rq}$", "q damper, open circuit"),
    ("GENROU", "S10, S12", "0, 1", "saturation off"),
    ("HYGOV", "R", r"$1/\sigma$", r"permanent droop $R_p$"),
    ("HYGOV", "r", r"$R\cdot r/R$ (config)", r"limit $r\to 0$: no transient droop in hpu"),
    ("HYGOV", "Tf", "config", "small: hpu has no filter"),
    ("HYGOV", "Tr", "config", "unused by ANDES 2.0.0's HYGOV"),
    ("HYGOV", "Tg", r"$T_c$", "servo"),
    ("HYGOV", "Tw", r"$l\rho Q_b/(S\,dp)$", r"$Q_b=C\sqrt{dp}$: flow at full gate"),
    ("HYGOV", "At", r"$k Q_b\,dp/\omega_0^2$", r"$M_T$ at $\mu=1$"),
    ("HYGOV", "Dt", r"$=A_t$", r"linearisation of hpu's $1/(1+s)$"),
    ("HYGOV", "qNL", "0", "no no-load flow in hpu's turbine"),
    ("HYGOV", "GMAX, GMIN", r"$\mu_{\max}$, $\mu_{\min}$", ""),
    ("HYGOV", "VELM", r"$\rho_c/T_c$", "limits the PI's integral part, not the servo"),
)


def mapping_table(config: dict) -> pd.DataFrame:
    """ANDES's parameter values of the case (:data:`MAPPING_NOTES`)."""
    a = config["analysis"]["andes"]
    p = consistent_model(config)
    values = {
        "GENROU": genrou_values(p, a["Tq10"]),
        "HYGOV": hygov_values(p, a["r_over_R"], a["Tf"], a["Tr"]),
    }
    rows = []
    for model, name, source, note in MAPPING_NOTES:
        v = [values[model][k.strip()] for k in name.split(",")]
        rows.append(
            {"model": model, "parameter": name, "value": ", ".join(f"{x:.6g}" for x in v), "hpu": source, "note": note}
        )
    st = subtransient(p)
    rows.append(
        {
            "model": "(data)",
            "parameter": "x''_q circuit",
            "value": f"{st['x_q2']:.6g}",
            "hpu": r"$x_l+(1/x_{aq}+1/x_{1q})^{-1}$",
            "note": r"hpu's own $x''_q$ (not passed to ANDES)",
        }
    )
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------
# the operating point and the ANDES case
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class SmibPoint:
    """hpu's equilibrium at U = gamma U_nom behind the line, in ANDES's quantities (p.u. on S_b)."""

    gamma: float
    U: float
    mu_0: float
    theta: float  # load angle of the q axis against the infinite bus
    x: np.ndarray  # hpu's state (machine with line)
    P: float  # active power into the network (lossless line: also at the terminal)
    Q_t: float  # reactive power at the machine terminal
    V_t: float  # terminal voltage magnitude
    status: str


def smib_operating_point(gamma: float, p: Parameters, x_e: float) -> SmibPoint:
    """hpu's equilibrium (:func:`hpu.analysis.operating.operating_point`) with the line x_e, and its terminal quantities."""
    pl = with_line(p, x_e)
    op = operating_point(gamma, pl)
    U, theta = op.U, op.theta
    i_d, i_q = steady_currents(U, theta, pl)
    rot = np.exp(1j * (theta - np.pi / 2))  # dq -> network frame, infinite bus at angle 0
    V_inf = complex(U * np.sin(theta), U * np.cos(theta)) * rot
    I = complex(-i_d, i_q) * rot  # ANDES's (Id, Iq) = (-i_d, i_q)
    V_t = V_inf + 1j * x_e * I
    S_t = V_t * np.conj(I)
    return SmibPoint(gamma, U, op.mu_0, theta, op.x, float(S_t.real), float(S_t.imag), float(abs(V_t)), op.status)


def case_records(config: dict, gamma: float) -> dict[str, list[dict]]:
    """The SMIB case at gamma as ANDES device records (model -> list of parameter dicts); no ANDES needed."""
    a = config["analysis"]["andes"]
    p = consistent_model(config)
    b = base_values(config)
    op = smib_operating_point(gamma, p, a["x_line"])
    common = {"Sn": b["S_b"], "Vn": b["V_n"]}
    gov = hygov_values(p, a["r_over_R"], a["Tf"], a["Tr"])
    return {
        "Bus": [
            {"idx": GEN_BUS, "name": "machine", "Vn": b["V_n"], "v0": op.V_t},
            {"idx": INF_BUS, "name": "infinite", "Vn": b["V_n"], "v0": gamma},
        ],
        "Line": [
            {
                "idx": "L1",
                "bus1": GEN_BUS,
                "bus2": INF_BUS,
                "r": 0.0,
                "x": a["x_line"],
                "b": 0.0,
                "Vn1": b["V_n"],
                "Vn2": b["V_n"],
                "Sn": b["S_b"],
            }
        ],
        "Slack": [{"idx": "SL", "bus": INF_BUS, "v0": gamma, "a0": 0.0, **common}],
        "PV": [{"idx": "PV1", "bus": GEN_BUS, "p0": op.P, "v0": op.V_t, **common}],
        "GENROU": [{"idx": "G1", "bus": GEN_BUS, "gen": "PV1", "fn": b["f"], **common, **genrou_values(p, a["Tq10"])}],
        governor_model(p): [{"idx": "T1", "syn": "G1", **gov}],
    }


def records_table(records: dict[str, list[dict]]) -> pd.DataFrame:
    """The case records as a long table (model, idx, parameter, value), for results/andes."""
    rows = []
    for model, devices in records.items():
        for dev in devices:
            rows += [
                {"model": model, "idx": dev["idx"], "parameter": k, "value": v} for k, v in dev.items() if k != "idx"
            ]
    return pd.DataFrame(rows)


def andes_system(
    records: dict[str, list[dict]], S_b: float, f: float, tol: tuple[float, float], events: list[tuple[str, dict]] = ()
):
    """An ANDES ``System`` of the records (Python API), set up; ``tol`` = (power flow, TDS) tolerances;
    ``events`` are extra (model, record) pairs.

    Importing ANDES replaces ``sympy.Piecewise`` by its own subclass for its code generation
    (andes/core/symprocessor.py), which breaks SymPy's Python printer for everyone else in the
    process (hpu.crosscheck.codegen). The original is restored once the system is set up; ANDES
    only needs its subclass while it generates code.
    """
    import sympy

    original = getattr(sympy, "OldPiecewise", sympy.Piecewise)
    try:
        import andes
        from andes.thirdparty.sympymod import FixPiecewise
    except ImportError as err:
        raise AndesMissing(andes_missing_reason()) from err
    sympy.Piecewise = FixPiecewise
    try:
        andes.config_logger(stream_level=logging.ERROR)
        logging.getLogger("andes").setLevel(logging.WARNING)  # its debug records would flood the rule logs
        ss = andes.System(default_config=True, config_option=[f"System.mva={S_b}", f"System.freq={f}"])
        for model, devices in records.items():
            for dev in devices:
                ss.add(model, dict(dev))
        for model, dev in events:
            ss.add(model, dict(dev))
        ss.setup()
    finally:
        sympy.Piecewise = original
    ss.PFlow.config.tol, ss.TDS.config.tol = tol
    return ss


# ---------------------------------------------------------------------------
# modes
# ---------------------------------------------------------------------------
def swing_mode(A: np.ndarray, em_index: tuple[int, int]) -> tuple[complex, float]:
    """The oscillatory eigenvalue (Im > 0) of A with the largest participation of the two rotor states.

    Participation p_ki = |w_ik v_ki| / sum_k |w_ik v_ki| (Kundur 1994, Sec. 12.2; w left, v right
    eigenvectors). Returns the eigenvalue and the rotor states' participation in it.
    """
    lam, Pm = participation_factors(A)
    em = Pm[list(em_index), :].sum(axis=0)
    osc = np.flatnonzero(lam.imag > 1e-6)
    j = int(osc[np.argmax(em[osc])])
    return complex(lam[j]), float(em[j])


def reduced_jacobian(J: np.ndarray, omega_1: bool = False) -> np.ndarray:
    """The linearisation with the stator transients removed (d psi_d/dt = d psi_q/dt = 0).

    The quasi-steady reduction J_11 - J_12 J_22^-1 J_21 with the stator fluxes as the fast
    states; ``omega_1`` also drops the speed voltages (d/ds of the stator rows, omega = 1 in the
    stator as in ANDES's Flux0). Returns the 7 x 7 matrix over the other states (order kept).
    """
    J = J.copy()
    if omega_1:
        J[list(STATOR), STATE_NAMES.index("s")] = 0.0
    fast = list(STATOR)
    slow = [i for i in range(J.shape[0]) if i not in fast]
    return J[np.ix_(slow, slow)] - J[np.ix_(slow, fast)] @ np.linalg.solve(J[np.ix_(fast, fast)], J[np.ix_(fast, slow)])


def hpu_jacobian(p: Parameters, op: SmibPoint, x_e: float) -> np.ndarray:
    """hpu's Jacobian at the operating point (machine with the line)."""
    pl = with_line(p, x_e)
    return jacobian(op.x, op.U, op.mu_0, pack(pl))


def hpu_swing_modes(p: Parameters, gamma: float, x_e: float) -> dict[str, complex]:
    """hpu's swing eigenvalue for each of :data:`HPU_VARIANTS` at gamma (with the line)."""
    out = {}
    for name, mapped, reduction in HPU_VARIANTS:
        q = as_mapped(p) if mapped else p
        op = smib_operating_point(gamma, q, x_e)
        J = hpu_jacobian(q, op, x_e)
        if reduction is not None:
            J = reduced_jacobian(J, omega_1=reduction.endswith("omega_1"))
        out[name] = swing_mode(J, (0, 1))[0]
    return out


def andes_point(config: dict, gamma: float, overrides: dict | None = None) -> dict:
    """ANDES at gamma: power flow, initialisation checks against hpu's equilibrium, EIG swing mode.

    ``overrides`` replaces entries of ``analysis.andes`` (the governor-equivalent sensitivity).
    """
    cfg = copy.deepcopy(config)
    cfg["analysis"]["andes"].update(overrides or {})
    a = cfg["analysis"]["andes"]
    b = base_values(cfg)
    p = consistent_model(cfg)
    op = smib_operating_point(gamma, p, a["x_line"])
    row = {"gamma": gamma, "P": op.P, "Q_t": op.Q_t, "V_t": op.V_t, "mu_0": op.mu_0, "hpu_status": op.status}
    ss = andes_system(case_records(cfg, gamma), b["S_b"], b["f"], (a["pflow_tol"], a["tds_tol"]))
    ss.PFlow.run()
    row["pflow_converged"] = bool(ss.PFlow.converged)
    if not ss.PFlow.converged:
        return row | {"eig_ok": False}
    ss.TDS.init()
    gov = getattr(ss, governor_model(p))
    row.update(
        delta_err=float(ss.GENROU.delta.v[0] - op.theta),
        vf_err=float(ss.GENROU.vf.v[0] - p.E_r),
        gate_err=float(gov.LAG_y.v[0] - op.mu_0),
    )
    ss.EIG.run()
    names = list(ss.EIG.x_name)
    lam, part = swing_mode(
        np.asarray(ss.EIG.As.todense() if hasattr(ss.EIG.As, "todense") else ss.EIG.As),
        tuple(names.index(n) for n in ANDES_EM),
    )
    row.update(
        andes_real=lam.real,
        andes_imag=lam.imag,
        andes_em_participation=part,
        andes_max_real=float(np.max(np.real(ss.EIG.mu))),
        eig_ok=True,
    )
    return row


def power_flow_scan(config: dict) -> pd.DataFrame:
    """Whether ANDES's power flow converges at hpu's operating point, over ``analysis.andes.pflow_grid``."""
    a = config["analysis"]["andes"]
    grid = a["pflow_grid"]
    b = base_values(config)
    rows = []
    for g in np.linspace(grid["start"], grid["stop"], grid["num"]):
        rec = case_records(config, float(g))
        ss = andes_system(rec, b["S_b"], b["f"], (a["pflow_tol"], a["tds_tol"]))
        ss.PFlow.run()
        rows.append(
            {
                "gamma": float(g),
                "P": rec["PV"][0]["p0"],
                "V_t": rec["PV"][0]["v0"],
                "converged": bool(ss.PFlow.converged),
            }
        )
    return pd.DataFrame(rows)


def damping_ratio(lam: complex) -> float:
    """zeta = -Re(lambda)/|lambda|."""
    return -lam.real / abs(lam)


def small_signal_table(config: dict) -> pd.DataFrame:
    """ANDES's and hpu's swing mode over ``analysis.andes.gammas`` (frequency, damping ratio, relative differences)."""
    a = config["analysis"]["andes"]
    p = consistent_model(config)
    rows = []
    for g in a["gammas"]:
        row = andes_point(config, float(g))
        for name, lam in hpu_swing_modes(p, float(g), a["x_line"]).items():
            row[f"{name}_real"], row[f"{name}_imag"] = lam.real, lam.imag
        rows.append(row)
    df = pd.DataFrame(rows)
    for name in ["andes"] + [v[0] for v in HPU_VARIANTS]:
        df[f"{name}_freq_Hz"] = df[f"{name}_imag"] / (2 * np.pi)
        df[f"{name}_zeta"] = -df[f"{name}_real"] / np.hypot(df[f"{name}_real"], df[f"{name}_imag"])
    for name in [v[0] for v in HPU_VARIANTS]:
        df[f"{name}_freq_rel"] = df["andes_freq_Hz"] / df[f"{name}_freq_Hz"] - 1.0
    return df


def damping_crossings(config: dict, df: pd.DataFrame) -> pd.DataFrame:
    """The gammas where the swing mode's real part changes sign: ANDES and hpu (full, reduced), by Brent's method."""
    a = config["analysis"]["andes"]
    p = consistent_model(config)
    funcs = {
        "andes": lambda g: andes_point(config, g)["andes_real"],
        "full": lambda g: hpu_swing_modes(p, g, a["x_line"])["full"].real,
        "mapped_reduced_w1": lambda g: hpu_swing_modes(p, g, a["x_line"])["mapped_reduced_w1"].real,
    }
    rows = []
    for tool, f in funcs.items():
        re = df[f"{tool}_real"].to_numpy()
        g = df["gamma"].to_numpy()
        for i in np.flatnonzero(np.sign(re[:-1]) * np.sign(re[1:]) < 0):
            gc = brentq(f, g[i], g[i + 1], xtol=a["crossing_xtol"])
            rows.append({"tool": tool, "gamma": gc, "kind": "loss" if re[i] < 0 else "gain"})
    return pd.DataFrame(rows, columns=["tool", "gamma", "kind"])


def governor_sensitivity(config: dict) -> pd.DataFrame:
    """ANDES's swing mode against HYGOV's governor-equivalent settings (r/R, T_f), at ``sensitivity.gamma``.

    Each row also has the relative difference from hpu's variant closest to ANDES (machine as
    mapped, stator quasi-steady, omega = 1 in the stator): it should vanish as r/R, T_f -> 0.
    """
    a = config["analysis"]["andes"]
    s = a["sensitivity"]
    ref = hpu_swing_modes(consistent_model(config), s["gamma"], a["x_line"])["mapped_reduced_w1"]
    rows = []
    for r_over_R in s["r_over_R"]:
        for Tf in s["Tf"]:
            row = andes_point(config, s["gamma"], {"r_over_R": r_over_R, "Tf": Tf})
            rows.append(
                {
                    "r_over_R": r_over_R,
                    "Tf": Tf,
                    "andes_real": row["andes_real"],
                    "andes_imag": row["andes_imag"],
                    "imag_rel": row["andes_imag"] / ref.imag - 1.0,
                    "real_rel": row["andes_real"] / ref.real - 1.0,
                }
            )
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------
# time domain
# ---------------------------------------------------------------------------
def step_response(config: dict) -> pd.DataFrame:
    """The infinite-bus voltage step of ``analysis.andes.step`` in ANDES TDS and in hpu (speed, gate, angle).

    Both start from hpu's equilibrium at gamma_0 (with the line); at t_step the slack voltage
    (ANDES: an ``Alter`` of Slack v0) and hpu's U go to gamma_1 U_nom; mu_0 stays.
    """
    a = config["analysis"]["andes"]
    st = a["step"]
    b = base_values(config)
    p = consistent_model(config)
    op = smib_operating_point(st["gamma_0"], p, a["x_line"])
    t = np.arange(0.0, st["t_end"] + 0.5 * st["dt_out"], st["dt_out"])
    # ANDES
    alter = {
        "idx": "step",
        "t": st["t_step"],
        "model": "Slack",
        "dev": "SL",
        "src": "v0",
        "attr": "v",
        "method": "=",
        "amount": st["gamma_1"] * p.U_nom,
    }
    ss = andes_system(
        case_records(config, st["gamma_0"]), b["S_b"], b["f"], (a["pflow_tol"], a["tds_tol"]), [("Alter", alter)]
    )
    ss.PFlow.run()
    if not ss.PFlow.converged:
        raise RuntimeError(f"ANDES power flow did not converge at gamma = {st['gamma_0']}")
    ss.TDS.config.tf = st["t_end"]
    ss.TDS.config.tstep = st["andes_tstep"]
    ss.TDS.config.no_tqdm = 1
    ss.TDS.run()
    ts = ss.dae.ts
    gov = getattr(ss, governor_model(p))
    t_a = np.asarray(ts.t)
    andes = {
        "andes_omega": np.interp(t, t_a, ts.x[:, ss.GENROU.omega.a[0]]),
        "andes_gate": np.interp(t, t_a, ts.x[:, gov.LAG_y.a[0]]),
        "andes_delta": np.interp(t, t_a, ts.x[:, ss.GENROU.delta.a[0]]),
    }
    # hpu
    pl = with_line(p, a["x_line"])
    P = pack(pl)
    atol = st["rtol"] * np.maximum(np.abs(op.x), 1.0)
    after = t[t >= st["t_step"]]
    _, X, info = integrate(
        op.x,
        after[-1] - st["t_step"],
        st["gamma_1"] * p.U_nom,
        op.mu_0,
        P,
        st["rtol"],
        atol,
        t_out=after - st["t_step"],
    )
    if info["status"] != 0:
        raise RuntimeError(f"hpu integration of the step failed: {info['reason']}")
    Xh = np.vstack([np.tile(op.x, (int(np.sum(t < st["t_step"])), 1)), X])
    return pd.DataFrame(
        {
            "t": t,
            "hpu_omega": 1.0 + Xh[:, STATE_NAMES.index("s")],
            "hpu_gate": op.mu_0 + Xh[:, STATE_NAMES.index("mu_D")],
            "hpu_delta": pl.theta_0 + Xh[:, STATE_NAMES.index("theta_D")],
            **andes,
        }
    )


def step_metrics(df: pd.DataFrame, t_step: float, f_network: float, settle_window: float) -> pd.DataFrame:
    """First-swing peak and final value of each signal's deviation from its pre-step value, both tools.

    The signals are first averaged over one network period 1/f (a moving mean), which removes
    hpu's stator-flux oscillation at the network frequency (absent in ANDES) and leaves the
    swing. The first swing peak is the first local extremum of |deviation| above half its
    maximum; the final value is the mean over the last ``settle_window`` seconds; ``max_rate`` is
    the largest |d/dt| of the averaged deviation (for the gate: against the velocity limit).
    """
    t = df["t"].to_numpy()
    n = max(int(round(1.0 / (f_network * (t[1] - t[0])))), 1)
    post = t >= t_step
    late = t >= t[-1] - settle_window
    rows = []
    for sig in ("omega", "gate", "delta"):
        out = {"signal": sig}
        for tool in ("andes", "hpu"):
            y = df[f"{tool}_{sig}"].to_numpy()
            y0 = y[~post][-1]
            dev = np.convolve(y - y0, np.ones(n) / n, mode="same")[post]
            i = _first_peak(dev)
            out[f"{tool}_peak"] = float(dev[i])
            out[f"{tool}_peak_t"] = float(t[post][i] - t_step)
            out[f"{tool}_final"] = float(np.mean(y[late]) - y0)
            out[f"{tool}_max_rate"] = float(np.max(np.abs(np.gradient(dev, t[post]))))
        out["peak_rel"] = out["andes_peak"] / out["hpu_peak"] - 1.0
        out["final_rel"] = out["andes_final"] / out["hpu_final"] - 1.0
        rows.append(out)
    return pd.DataFrame(rows)


def _first_peak(dev: np.ndarray) -> int:
    """Index of the first local extremum of |dev| above half its maximum (the first swing)."""
    m = np.abs(dev)
    for i in range(1, len(m) - 1):
        if m[i] >= m[i - 1] and m[i] > m[i + 1] and m[i] > 0.5 * m.max():
            return i
    return int(np.argmax(m))


def stator_mode_Hz(p: Parameters, gamma: float) -> float:
    """Frequency [Hz] of hpu's stator-flux pair (largest psi_d + psi_q participation) at gamma, no line."""
    op = smib_operating_point(gamma, p, 0.0)
    return swing_mode(hpu_jacobian(p, op, 0.0), STATOR)[0].imag / (2.0 * math.pi)


def critical_mode_Hz(p: Parameters, gamma: float) -> float:
    """Frequency [Hz] of hpu's rightmost complex pair at gamma, no line (the paper's critical mode)."""
    lam = critical_mode(hpu_jacobian(p, smib_operating_point(gamma, p, 0.0), 0.0)).eigenvalue
    return float(lam.imag / (2.0 * math.pi))


def meta_table(config: dict) -> pd.DataFrame:
    """The ANDES version, and hpu's modes that ANDES cannot have, at gamma = 1.

    The consistent model's stator-flux pair, and the critical pair of the model of ``config``
    as read (the faithful variant by default: half stator flux, half rotor angle).
    """
    from importlib.metadata import version

    rows = [
        {"key": "andes_version", "value": version("andes")},
        {"key": "stator_Hz_consistent", "value": stator_mode_Hz(consistent_model(config), 1.0)},
        {"key": "critical_Hz_config", "value": critical_mode_Hz(build_parameters(config), 1.0)},
    ]
    return pd.DataFrame(rows)
