"""Batched ensembles of transients: many runs of system (model) in one compiled call.

The sweeps (the hidden-oscillation search, the paper's 1000 s transient test of stability, the
brute-force amplitude runs) integrate many independent runs, each from its own start, at its own
voltage U, setting mu_0 and parameters. :func:`integrate_batch` integrates them in one compiled
call with ``numba.prange`` over the runs, on ``threads`` cores (a rule's ``threads:``). Each run is
the kernel of :func:`hpu.analysis.integrator.integrate` on its own data, so a batched run equals
the serial run bit for bit, whatever the number of threads.

:func:`resume_batch` advances runs that paused at a common time to the next pause, exactly as
an uninterrupted run would continue (see :func:`hpu.analysis.integrator._dopri_template`); the
event-terminated hidden search (:mod:`hpu.analysis.transient`) is built on it.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import njit, prange

from hpu.analysis.integrator import STATUS_TEXT, _dopri_model
from hpu.model.equations import N_STATES


@njit(cache=True, parallel=True)
def _batch(X0, T0, t_stop, t_end, U, MU0, P, rtol, ATOL, H0, t_out, max_steps):
    """Runs k = 0..n-1 from (T0[k], X0[k], H0[k]) until t_stop (pause) or t_end; output at t_out."""
    n = X0.shape[0]
    X = np.empty((n, N_STATES))
    Y = np.empty((n, t_out.shape[0], N_STATES))
    H = np.empty(n)
    T = np.empty(n)
    steps = np.zeros((n, 3), dtype=np.int64)
    for k in prange(n):
        y, Yk, ns, nr, st, h, t = _dopri_model(
            X0[k], T0[k], t_stop, t_end, U[k], MU0[k], P[k], rtol, ATOL[k], H0[k], np.inf, t_out, max_steps
        )
        X[k] = y
        Y[k] = Yk
        H[k] = h
        T[k] = t
        steps[k, 0] = ns
        steps[k, 1] = nr
        steps[k, 2] = st
    return X, Y, H, T, steps


def _per_run(a, n: int, width: int | None = None) -> np.ndarray:
    """``a`` as one row per run: a scalar or a single row is repeated ``n`` times."""
    a = np.asarray(a, float)
    if width is None:
        return np.ascontiguousarray(np.broadcast_to(a, (n,)))
    return np.ascontiguousarray(np.broadcast_to(a, (n, width)))


def set_threads(threads: int) -> int:
    """Use ``threads`` cores for the ensembles (at most numba's pool); returns the number set."""
    if int(threads) < 1:
        raise ValueError(f"threads: {threads!r} is not a positive integer")
    n = min(int(threads), numba.config.NUMBA_NUM_THREADS)
    numba.set_num_threads(n)
    return n


def resume_batch(X0, T0, H0, t_stop, t_end, U, mu_0, P, rtol, atol, t_out=None, max_steps=50_000_000, threads=1):
    """Advance runs from (T0, X0) with proposed steps H0 until the first step reaching ``t_stop``.

    Returns (X, Y, H, T, info): states, dense output at ``t_out`` (absolute times; NaN where not
    reached), the steps proposed for the next resume, the times reached, and per run
    ``n_steps``, ``n_rejected``, ``status`` arrays.
    """
    X0 = np.ascontiguousarray(X0, dtype=float)
    n = X0.shape[0]
    t_out = np.zeros(0) if t_out is None else np.ascontiguousarray(t_out, dtype=float)
    set_threads(threads)
    X, Y, H, T, s = _batch(
        X0, _per_run(T0, n), float(t_stop), float(t_end), _per_run(U, n), _per_run(mu_0, n),
        _per_run(P, n, np.shape(P)[-1]), float(rtol), _per_run(atol, n, N_STATES), _per_run(H0, n),
        t_out, int(max_steps),
    )  # fmt: skip
    return X, Y, H, T, {"n_steps": s[:, 0], "n_rejected": s[:, 1], "status": s[:, 2]}


def integrate_batch(X0, t_end, U, mu_0, P, rtol, atol, t_out=None, max_steps=50_000_000, threads=1):
    """:func:`hpu.analysis.integrator.integrate` for many runs at once (``numba.prange``).

    ``X0`` is (n, 9); ``U``, ``mu_0`` scalars or (n,); ``P`` one packed parameter array or
    (n, N_PACKED); ``atol`` (9,) or (n, 9); ``t_out`` common output times. Returns
    (X_end (n, 9), X (n, len(t_out), 9), infos), infos a list of the dicts ``integrate`` returns.
    """
    X0 = np.ascontiguousarray(X0, dtype=float)
    n = X0.shape[0]
    X, Y, _, _, s = resume_batch(
        X0, 0.0, 0.0, t_end, t_end, U, mu_0, P, rtol, atol, t_out, max_steps=max_steps, threads=threads
    )
    infos = [
        {"n_steps": int(a), "n_rejected": int(b), "status": int(c), "reason": STATUS_TEXT[int(c)]}
        for a, b, c in zip(s["n_steps"], s["n_rejected"], s["status"], strict=True)
    ]
    return X, Y, infos[:n]
