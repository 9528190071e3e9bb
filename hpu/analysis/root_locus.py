"""Root loci of the operating equilibrium over gamma, every mode tracked by its eigenvector.

At each gamma of a grid the Jacobian of system (model) at the refined operating equilibrium
(:func:`hpu.analysis.operating.operating_point`) is taken in the scaled coordinates
z = x / max(|x_ref|, 1) (the eigenvalues do not change; the eigenvectors become comparable
across states of very different size). Its eigenvalues are assigned to those of the previous
gamma by continuity of the eigenvector, not by sorting: the assignment (Hungarian method,
:func:`scipy.optimize.linear_sum_assignment`) minimises the sum over modes of
1 - |<v_i, v_j>| (unit right eigenvectors), plus a small multiple of the eigenvalue distance that
only breaks ties between nearly parallel eigenvectors. The rightmost complex pair is what the
Hopf search tracks (:func:`hpu.analysis.operating.critical_mode`); a change of the track that
holds it marks an exchange of the critical mode (a kink of alpha(gamma)).

Along each track the participation factors p_ki = |w_ki v_ki| (Kundur 1994, Sec. 12.2;
:func:`hpu.analysis.operating.participation_factors`) say which states carry the mode; a
change of the dominant state marks a change of character, and the smallest distance between
two tracks in the complex plane marks where they come close (coalesce).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from scipy.optimize import linear_sum_assignment

from hpu.analysis.operating import critical_mode, operating_point
from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.model.params import Parameters, build_parameters
from hpu.model.states import STATE_NAMES

#: weight of the eigenvalue distance (relative to the scale of the spectrum) in the assignment cost
TIE_WEIGHT = 1e-3
#: a track is oscillatory when the median of its Im lambda over gamma exceeds this (1/s): a guard against
#: round-off, not a setting (real eigenvalues have Im exactly 0, the model's slowest pair is far above 1e-6 rad/s)
OSCILLATORY_TRACK_IMAG = 1e-6


def _modes(J: np.ndarray):
    """Eigenvalues, unit right eigenvectors and participation factors (columns) of ``J``."""
    ev, vl, vr = scipy.linalg.eig(J, left=True, right=True)
    pf = np.abs(np.conj(vl) * vr)
    pf = pf / pf.sum(axis=0, keepdims=True)
    return ev, vr / np.linalg.norm(vr, axis=0, keepdims=True), pf


def root_locus(p: Parameters, gammas, residual_tol: float) -> dict[str, np.ndarray]:
    """Tracked eigenvalues over ``gammas`` (increasing), at the operating points refined to ``residual_tol``
    (config ``analysis.stability.residual_tol``).

    Returns ``gamma`` (n,), ``eigenvalues`` (n, 9) with column j the track j (its order at the
    first gamma), ``participation`` (n, 9 states, 9 tracks), ``overlap`` (n, 9: |<v_prev, v>| of the
    assignment, 1 at the first point) and ``critical`` (n,: the track holding the rightmost complex
    pair). Points without an operating equilibrium are nan (the tracking restarts after them).
    """
    g = np.asarray(gammas, dtype=float)
    n, m = len(g), len(STATE_NAMES)
    lam = np.full((n, m), np.nan + 0j)
    part = np.full((n, m, m), np.nan)
    overlap = np.full((n, m), np.nan)
    critical = np.full(n, -1)
    sc = None
    prev = None
    for k, gamma in enumerate(g):
        op = operating_point(float(gamma), p, residual_tol=residual_tol)
        if op.status != "ok":
            prev = None
            continue
        if sc is None:
            sc = np.maximum(np.abs(op.x), 1.0)
        J = op.jacobian() * sc[None, :] / sc[:, None]
        ev, V, pf = _modes(J)
        if prev is None:
            order, ov = np.arange(m), np.ones(m)
        else:
            ev0, V0 = prev
            cos = np.abs(np.conj(V0).T @ V)  # (previous track i, new mode j)
            scale = max(np.abs(ev0).max(), 1.0)
            cost = (1.0 - cos) + TIE_WEIGHT * np.abs(ev0[:, None] - ev[None, :]) / scale
            rows, cols = linear_sum_assignment(cost)
            order = cols[np.argsort(rows)]
            ov = cos[np.arange(m), order]
        lam[k], part[k], overlap[k] = ev[order], pf[:, order], ov
        prev = (ev[order], V[:, order])
        c = critical_mode(ev[order])
        critical[k] = c.index
    return {"gamma": g, "eigenvalues": lam, "participation": part, "overlap": overlap, "critical": critical}


def locus_rows(variant: str, locus: dict) -> list[dict]:
    """Long rows (variant, gamma, track, re, im, freq_Hz, overlap, critical, dominant state and its
    participation, one column per state's participation) of :func:`root_locus`."""
    rows = []
    for k, gamma in enumerate(locus["gamma"]):
        for j in range(locus["eigenvalues"].shape[1]):
            lam = locus["eigenvalues"][k, j]
            pf = locus["participation"][k, :, j]
            row = {"variant": variant, "gamma": float(gamma), "track": j, "re": lam.real, "im": lam.imag,
                   "freq_Hz": abs(lam.imag) / (2 * np.pi), "overlap": locus["overlap"][k, j],
                   "critical": bool(locus["critical"][k] == j)}  # fmt: skip
            if np.all(np.isfinite(pf)):
                i = int(np.argmax(pf))
                row |= {"dominant": STATE_NAMES[i], "dominant_pf": float(pf[i])}
            row |= {f"pf_{s}": float(v) for s, v in zip(STATE_NAMES, pf, strict=True)}
            rows.append(row)
    return rows


def locus_events(variant: str, locus: dict) -> list[dict]:
    """Where the critical mode changes track (``exchange``), where a track with Im > 0 changes its
    dominant state (``character``), and the closest approach of two tracks with Im > 0 (``closest``)."""
    g, lam, part, crit = locus["gamma"], locus["eigenvalues"], locus["participation"], locus["critical"]
    events = []
    for k in range(1, len(g)):
        if crit[k] >= 0 and crit[k - 1] >= 0 and crit[k] != crit[k - 1]:
            events.append({"variant": variant, "kind": "exchange", "gamma": 0.5 * (g[k - 1] + g[k]),
                           "track_a": int(crit[k - 1]), "track_b": int(crit[k]),
                           "freq_a_Hz": abs(lam[k, crit[k - 1]].imag) / (2 * np.pi),
                           "freq_b_Hz": abs(lam[k, crit[k]].imag) / (2 * np.pi)})  # fmt: skip
    osc = [j for j in range(lam.shape[1]) if np.nanmedian(lam[:, j].imag) > OSCILLATORY_TRACK_IMAG]
    for j in osc:
        dom = np.argmax(np.nan_to_num(part[:, :, j], nan=-1.0), axis=1)
        for k in range(1, len(g)):
            if np.isfinite(lam[k, j]) and np.isfinite(lam[k - 1, j]) and dom[k] != dom[k - 1]:
                events.append({"variant": variant, "kind": "character", "gamma": 0.5 * (g[k - 1] + g[k]),
                               "track_a": j, "track_b": j, "state_a": STATE_NAMES[dom[k - 1]],
                               "state_b": STATE_NAMES[dom[k]], "freq_a_Hz": abs(lam[k, j].imag) / (2 * np.pi)})  # fmt: skip
    for a in range(len(osc)):
        for b in range(a + 1, len(osc)):
            d = np.abs(lam[:, osc[a]] - lam[:, osc[b]])
            if np.isfinite(d).any():
                k = int(np.nanargmin(d))
                events.append({"variant": variant, "kind": "closest", "gamma": float(g[k]), "track_a": osc[a],
                               "track_b": osc[b], "distance": float(d[k]),
                               "freq_a_Hz": abs(lam[k, osc[a]].imag) / (2 * np.pi),
                               "freq_b_Hz": abs(lam[k, osc[b]].imag) / (2 * np.pi)})  # fmt: skip
    return events


def root_locus_tables(config: dict) -> dict[str, list[dict]]:
    """:func:`locus_rows` and :func:`locus_events` of each variant of ``analysis.root_locus.gamma_grids``."""
    out: dict[str, list[dict]] = {"rows": [], "events": []}
    for variant, grid in config["analysis"]["root_locus"]["gamma_grids"].items():
        p = build_parameters(apply_overrides(config, {"model.variant": variant}))
        locus = root_locus(p, gamma_grid(grid), config["analysis"]["stability"]["residual_tol"])
        out["rows"] += locus_rows(variant, locus)
        out["events"] += locus_events(variant, locus)
    return out
