"""Readings the referee asked for: the printed J read as GD^2, and the equilibrium near theta_0 + pi.

* **GD^2.** The paper prints J = 25.5 10^6 kg m^2. Russian hydro-unit data often quote the
  flywheel effect GD^2 = 4 J in its place; under ``model.reading.J_printed: GD2`` the printed
  number is GD^2 and J = GD^2 / 4 (:func:`hpu.model.units.moment_of_inertia`). For both variants
  and both readings, :func:`gd2_rows` gives the Hopf points of the operating equilibrium
  (:func:`hpu.analysis.hopf.find_hopf_points`, Brent on a gamma grid).
* **theta_0 + pi.** With E_r = 530 V against U = 15.75 kV the faithful generator torque is nearly
  the reluctance torque, of period pi in theta, so an equilibrium appears near theta_0 + pi.
  :func:`antipodal_rows` finds every equilibrium (:func:`hpu.analysis.equilibria.find_equilibria`)
  on a gamma grid of both variants and reports the one nearest theta_0 + pi: its distance in
  angle, whether it is within ``near`` of theta_0 + pi, and its stability.
"""

from __future__ import annotations

import math

import numpy as np

from hpu.analysis.equilibria import find_equilibria
from hpu.analysis.hopf import find_hopf_points
from hpu.config import apply_overrides
from hpu.model.params import build_parameters
from hpu.model.readings import reading

VARIANTS = ("faithful", "consistent")


def gd2_rows(config: dict, gammas, xtol: float) -> list[dict]:
    """The Hopf points of each variant under each option of ``model.reading.J_printed``."""
    rows, tol, hs = [], config["analysis"]["stability"]["residual_tol"], config["analysis"]["stability"]["hopf"]
    for variant in VARIANTS:
        for option in reading("J_printed").options:
            p = build_parameters(apply_overrides(config, {"model.variant": variant, "model.reading.J_printed": option}))
            hps = find_hopf_points(p, gammas, xtol=xtol, mg_form=p.mg_form, h_transversal=hs["h_transversal"],
                                   h_forms=hs["h_forms"], residual_tol=tol)  # fmt: skip
            row = {"variant": variant, "J_printed": option, "T_J": p.T_J, "n_hopf": len(hps)}
            for k, h in enumerate(hps[:2], start=1):
                row |= {
                    f"gamma_{k}": h.gamma,
                    f"freq_Hz_{k}": h.omega / (2 * math.pi),
                    f"criticality_{k}": h.criticality,
                }
            rows.append(row)
    return rows


def antipodal_rows(config: dict, gammas, near: float) -> list[dict]:
    """Per variant and gamma: the equilibria and the one nearest theta_0 + pi (``near``: the angle within
    which it counts as near), with the largest real part of its eigenvalues."""
    rows = []
    for variant in VARIANTS:
        p = build_parameters(apply_overrides(config, {"model.variant": variant}))
        target = p.theta_0 + math.pi
        for g in gammas:
            eqs = [
                e
                for e in find_equilibria(float(g), p, tol=config["analysis"]["stability"]["residual_tol"])
                if e.status == "ok"
            ]
            row = {
                "variant": variant,
                "gamma": float(g),
                "n_equilibria": len(eqs),
                "theta_target": target % (2 * math.pi),
            }
            if eqs:
                dist = [abs(math.remainder(e.theta - target, 2 * math.pi)) for e in eqs]
                e = eqs[int(np.argmin(dist))]
                row |= {"theta": e.theta, "distance": min(dist), "near": bool(min(dist) < near),
                        "max_real": float(np.max(e.eigenvalues.real)), "stable": bool(np.max(e.eigenvalues.real) < 0)}  # fmt: skip
            rows.append(row)
    return rows
