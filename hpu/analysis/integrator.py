"""Compiled integrators: Dormand-Prince 5(4) with dense output, and the variational system.

The periodic-orbit computations (:mod:`hpu.analysis.cycles`) and the long transients
(:mod:`hpu.analysis.transient`) integrate system (model) of the paper millions of times, so
the stepping loop is compiled with numba around the compiled right-hand side
:func:`hpu.model.equations.rhs`. The method is the explicit Dormand-Prince pair
(Hairer, Norsett, Wanner, *Solving ODEs I*, Sec. II.5) with its fourth-order
continuous extension for output at prescribed times, and step-size control on
the mixed error ``|err_i| / (atol_i + rtol max(|y_i|, |y_new_i|))`` (RMS norm).

Stiffness. Along the orbits and near the equilibria of the paper the Jacobian's
spectral radius is about 25 1/s (see :func:`spectral_radius`), while accuracy at
the 15 rad/s oscillation already limits the step to ~1e-3 s; DOPRI5 is stable for
h |lambda| < 3.3, so the problem is not stiff there and an explicit pair is the
fast choice. Where it is stiff (the paper's start transient, when the guide vanes
close, mu -> 0 makes the Q equation fast), :mod:`hpu.analysis.transient` uses the stiff
LSODA/Radau of SciPy with the compiled RHS and Jacobian. Every result records
its status: 0 ok, 1 step budget exhausted, 2 step size underflow, 3 non-finite state.

Speed. The kernel is compiled once per right-hand side
(:func:`hpu.model.equations.rhs_into`, :func:`rhs_aug_into`), which numba inlines into the loop; the stage vectors are allocated once per call and the stage sums are explicit loops
that do the operations of the array form in the same order, so the results are bit for bit
those of the array form (and of the C harness in ``benchmarks/harness``, which takes the same
steps). No ``fastmath``: it would let LLVM reassociate the sums.
"""

from __future__ import annotations

import types

import numpy as np
from numba import njit

from hpu.model.equations import DEADBAND, MU_MAX, MU_MIN, RHO_C, RHO_O, SIGMA, Z_, jacobian, jacobian_into, rhs_into
from hpu.model.governor import DEADBAND_RESPECTED, chi_mu, chi_s
from hpu.model.states import N_STATES

STATUS_TEXT = {0: "ok", 1: "step budget exhausted", 2: "step size underflow", 3: "non-finite state"}

# Dormand-Prince 5(4) tableau
_C2, _C3, _C4, _C5 = 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0
_A21 = 1.0 / 5.0
_A31, _A32 = 3.0 / 40.0, 9.0 / 40.0
_A41, _A42, _A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
_A51, _A52, _A53, _A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
_A61, _A62, _A63, _A64, _A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
_A71, _A73, _A74, _A75, _A76 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
_E1, _E3, _E4, _E5, _E6, _E7 = (
    71.0 / 57600.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
)
_D1, _D3, _D4, _D5, _D6, _D7 = (
    -12715105075.0 / 11282082432.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
)


@njit(cache=True)
def rhs_aug_into(y, U, mu_0, P, out):
    """System (model) with its variational equations, written into ``out``: y = (x, vec(Phi)), Phi' = J(x) Phi."""
    n = N_STATES
    x = y[:n]
    rhs_into(x, U, mu_0, P, out[:n])
    Jm = jacobian_into(x, U, mu_0, P, np.empty((n, n)), np.empty(n, np.complex128), np.empty(n, np.complex128))
    # J Phi as explicit loops (not BLAS): the same bits whatever BLAS kernel the machine selects
    for i in range(n):
        for j in range(n):
            acc = 0.0
            for k in range(n):
                acc += Jm[i, k] * y[n + k * n + j]
            out[n + i * n + j] = acc
    return out


@njit(cache=True)
def rhs_aug(y, U, mu_0, P):
    """System (model) with its variational equations: y = (x, vec(Phi)), Phi' = J(x) Phi."""
    return rhs_aug_into(y, U, mu_0, P, np.empty_like(y))


# --------------------------------------------------------------------------------------
# switching surfaces of the governor (event functions)
# --------------------------------------------------------------------------------------
#: the governor's switching surfaces g_e(x) = 0, in the order of :func:`switching`: the deadband
#: edges s = +-z/2 of chi_s, the rate limits eta = rho_o, rho_c of chi_rho, the stroke stops
#: mu_0 + mu_Delta = mu_min, mu_max of chi_mu and xi_rho (Sec. governor, Fig. turbina): where the
#: state stops (non-windup, anti-windup), or where the gate after the wound-up state saturates (windup)
EVENT_NAMES = ("deadband_upper", "deadband_lower", "rate_open", "rate_close", "stroke_min", "stroke_max")
N_EVENTS = len(EVENT_NAMES)
#: Newton on the step length stops when |g| <= EVENT_TOL * atol_i / rtol (i the event's main state),
#: far below the integration tolerance; at most EVENT_MAX_ITER corrections. Not a setting: 1e-14 is the
#: round-off floor of the switching function (relative to atol_i / rtol), so a located event does not depend on it
EVENT_TOL = 1e-14
EVENT_MAX_ITER = 12


@njit(cache=True)
def switching(x, mu_0, P, e):
    """g_e(x) of switching surface ``e`` (:data:`EVENT_NAMES`); its sign tells the side.

    The surfaces are where the nonlinearities of :mod:`hpu.model.governor` change form: the
    deadband edges of chi_s, the limits of chi_rho acting on eta = -sigma chi_s(s) - chi_mu
    (eta built from the governor's own functions), and the stops of chi_mu / xi_rho. Accepts
    complex x (complex-step gradient, :func:`switching_gradient`).
    """
    s, mu_D = x[1], x[8]
    if e == 0:
        return s - 0.5 * P[Z_]
    if e == 1:
        return s + 0.5 * P[Z_]
    if e == 2 or e == 3:
        eta = -P[SIGMA] * chi_s(s, P[Z_], int(P[DEADBAND])) - chi_mu(mu_D, mu_0, P[MU_MIN], P[MU_MAX])
        return eta - (P[RHO_O] if e == 2 else P[RHO_C])
    if e == 4:
        return mu_0 + mu_D - P[MU_MIN]
    return mu_0 + mu_D - P[MU_MAX]


@njit(cache=True)
def switching_gradient(x, mu_0, P, e, out):
    """d g_e / d x by complex step (exact to rounding on each side of the other surfaces)."""
    n = out.shape[0]
    xc = np.empty(n, np.complex128)
    for i in range(n):
        xc[i] = x[i]
    for i in range(n):
        xc[i] = x[i] + 1e-30j
        out[i] = switching(xc, mu_0, P, e).imag * 1e30
        xc[i] = x[i]
    return out


@njit(cache=True)
def events_enabled(P):
    """Whether the kernels locate the switching events: with the deadband respected (reading
    ``model.reading.deadband``); with it neglected the runs are those of the smooth kernel, bit for bit."""
    return int(P[DEADBAND]) == DEADBAND_RESPECTED


@njit(cache=True)
def one_sided_field(x, U, mu_0, P, grad, side, eps, out):
    """f on one side of a switching surface at x: the limit of f(x + side t d), d = grad/|grad|^2,
    by linear extrapolation from t = eps, 2 eps (second order in eps)."""
    n = x.shape[0]
    g2 = 0.0
    for i in range(n):
        g2 += grad[i] * grad[i]
    xa = np.empty(n)
    xb = np.empty(n)
    fa = np.empty(n)
    fb = np.empty(n)
    for i in range(n):
        xa[i] = x[i] + side * eps * grad[i] / g2
        xb[i] = x[i] + 2.0 * side * eps * grad[i] / g2
    rhs_into(xa, U, mu_0, P, fa)
    rhs_into(xb, U, mu_0, P, fb)
    for i in range(n):
        out[i] = 2.0 * fa[i] - fb[i]
    return out


@njit(cache=True)
def saltation_matrix(x, U, mu_0, P, e, side_from, eps):
    """The saltation matrix of a transversal crossing of surface ``e`` at x (di Bernardo et al.,
    *Piecewise-smooth Dynamical Systems*, Sec. 2.5; Aizerman-Gantmacher):
    S = I + (f_+ - f_-) grad g^T / (grad g . f_-), f_- the field on the side ``side_from`` the
    orbit comes from, f_+ on the other. The identity where f is continuous (deadband, rate limits,
    and the stroke surfaces of the wind-up form, where the state passes and the limiter after the
    integrator only kinks); a true jump at the stroke stops of the non-windup and anti-windup forms,
    where the state stops (model.reading.stroke_limit, :func:`hpu.model.governor.servo_rate`)."""
    n = x.shape[0]
    grad = switching_gradient(x, mu_0, P, e, np.empty(n))
    fm = one_sided_field(x, U, mu_0, P, grad, side_from, eps, np.empty(n))
    fp = one_sided_field(x, U, mu_0, P, grad, -side_from, eps, np.empty(n))
    den = 0.0
    for i in range(n):
        den += grad[i] * fm[i]
    S = np.eye(n)
    if den == 0.0:  # the exit from a held stop where rho turns: f_- = 0 across, f_+ = f_- there (S = I)
        return S
    for i in range(n):
        for j in range(n):
            S[i, j] += (fp[i] - fm[i]) * grad[j] / den
    return S


@njit(cache=True)
def _dense_x(y, y_new, k1, k3, k4, k5, k6, k7, h, th, m, out):
    """The fourth-order continuous extension at theta = th of the step (first ``m`` components)."""
    th1 = 1.0 - th
    for i in range(m):
        ydiff = y_new[i] - y[i]
        bspl = h * k1[i] - ydiff
        r4 = ydiff - h * k7[i] - bspl
        r5 = h * (_D1 * k1[i] + _D3 * k3[i] + _D4 * k4[i] + _D5 * k5[i] + _D6 * k6[i] + _D7 * k7[i])
        out[i] = y[i] + th * (ydiff + th1 * (bspl + th * (r4 + th1 * r5)))
    return out


@njit(cache=True)
def _event_theta(y, y_new, k1, k3, k4, k5, k6, k7, h, mu_0, P, e, g0, g1):
    """The root in (0, 1] of g_e on the dense output of the step (Illinois regula falsi, |dtheta| < 1e-15)."""
    m = N_STATES
    xt = np.empty(m)
    a, b, ga, gb = 0.0, 1.0, g0, g1
    side = 0
    th = 1.0
    for _ in range(200):
        th = (a * gb - b * ga) / (gb - ga)
        gt = switching(_dense_x(y, y_new, k1, k3, k4, k5, k6, k7, h, th, m, xt), mu_0, P, e)
        # 1e-15: the bracket in theta at round-off (theta in [0, 1]), not a setting: the located event is the same on every machine
        if gt == 0.0 or b - a < 1e-15:
            break
        if (gt > 0.0) == (gb > 0.0):
            b, gb = th, gt
            if side == 1:
                ga *= 0.5
            side = 1
        else:
            a, ga = th, gt
            if side == -1:
                gb *= 0.5
            side = -1
    return th


@njit(cache=True)
def _error_norm(y, y_new, k1, k3, k4, k5, k6, k7, h, atol, rtol):
    """(RMS of the embedded error estimate scaled by atol + rtol |y|, whether y_new is finite)."""
    n = y.shape[0]
    acc = 0.0
    finite = True
    for i in range(n):
        if not np.isfinite(y_new[i]):
            finite = False
        e_i = h * (_E1 * k1[i] + _E3 * k3[i] + _E4 * k4[i] + _E5 * k5[i] + _E6 * k6[i] + _E7 * k7[i])
        sc = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
        acc += (e_i / sc) ** 2
    return (np.sqrt(acc / n) if finite else np.inf), finite


@njit(cache=True)
def _first_event(y, y_new, k1, k3, k4, k5, k6, k7, h, mu_0, P, side):
    """(theta, e) of the earliest switching surface the step crosses (theta 2.0 if none); a run that
    starts on a surface takes the side it leaves to (``side`` is updated)."""
    th_min, ev_idx = 2.0, -1
    for e in range(N_EVENTS):
        g1 = switching(y_new, mu_0, P, e)
        if (g1 >= 0.0) == (side[e] > 0.0) or (g1 == 0.0 and side[e] < 0.0):
            continue
        g0 = switching(y, mu_0, P, e)
        if (g0 > 0.0) != (side[e] > 0.0) or g0 == 0.0:
            side[e] = -side[e]  # the run starts on the surface: take the side it leaves to
            continue
        th = _event_theta(y, y_new, k1, k3, k4, k5, k6, k7, h, mu_0, P, e, g0, g1)
        if th < th_min:
            th_min, ev_idx = th, e
    return th_min, ev_idx


@njit(cache=True)
def _refine_crossing(g_e, tol_e, h, h_lo, h_hi, n_ref, side_e, y_new, k7, mu_0, P, e, grad):
    """The step length to the crossing of surface ``e``: done when |g_e| <= tol_e (or after
    EVENT_MAX_ITER steps), else one Newton step, dg/dh = grad g . f(y_new), kept inside the bracket
    (h_lo, h_hi) that it updates. Returns (done, h, h_lo, h_hi, n_ref)."""
    if not (abs(g_e) > tol_e and n_ref < EVENT_MAX_ITER):
        return True, h, h_lo, h_hi, n_ref
    if (g_e > 0.0) == (side_e > 0.0):
        h_lo = h
    else:
        h_hi = h
    switching_gradient(y_new, mu_0, P, e, grad)
    dg = 0.0
    for i in range(N_STATES):
        dg += grad[i] * k7[i]
    h_try = h - g_e / dg if dg != 0.0 else 0.5 * (h_lo + h_hi)
    if not (h_lo < h_try < h_hi):
        h_try = 0.5 * (h_lo + h_hi)
    if h_try != h:
        return False, h_try, h_lo, h_hi, n_ref + 1
    return True, h, h_lo, h_hi, n_ref + 1


@njit(cache=True)
def _cross_surface(y, U, mu_0, P, e, side, atol, rtol, aug, grad, max_salt):
    """Put the run on the new side of surface ``e`` at a located crossing: flip ``side[e]``, move the
    state by ulps if rounding left it on the old side, and (``aug``) jump the variational part by the
    saltation matrix, Phi <- S Phi in explicit loops (not BLAS). Returns max_salt updated with
    max |S - I| in the scaled states."""
    m = N_STATES
    side_from = side[e]
    side[e] = -side[e]
    switching_gradient(y, mu_0, P, e, grad)
    i_m = 0
    for i in range(m):
        if abs(grad[i]) * atol[i] > abs(grad[i_m]) * atol[i_m]:
            i_m = i
    toward = np.inf if (grad[i_m] > 0.0) == (side[e] > 0.0) else -np.inf
    for _ in range(64):
        g_e = switching(y, mu_0, P, e)
        if g_e != 0.0 and (g_e > 0.0) == (side[e] > 0.0):
            break
        y[i_m] = np.nextafter(y[i_m], toward)
    if aug:
        S = saltation_matrix(y[:m].copy(), U, mu_0, P, e, side_from, 1e-9 * atol[i_m] / rtol)
        for i in range(m):
            for j in range(m):  # |S - I| in the scaled states (atol_j / atol_i)
                d_ij = abs(S[i, j] - (1.0 if i == j else 0.0)) * atol[j] / atol[i]
                if d_ij > max_salt:
                    max_salt = d_ij
        Phi = y[m:].reshape((m, m)).copy()
        for i in range(m):
            for j in range(m):
                acc = 0.0
                for k in range(m):
                    acc += S[i, k] * Phi[k, j]
                y[m + i * m + j] = acc
    return max_salt


@njit(cache=True)
def _sides(y, mu_0, P, ev_on):
    """The side (+1, -1) of every switching surface the state ``y`` is on (all +1 without events)."""
    side = np.ones(N_EVENTS)
    if ev_on:
        for e in range(N_EVENTS):
            side[e] = 1.0 if switching(y, mu_0, P, e) >= 0.0 else -1.0
    return side


#: the right-hand side of :func:`_dopri_template` and whether it carries the variational
#: equations, bound per compiled kernel by :func:`_specialise`
_RHS = None
_AUG = False


# Switching events (with the deadband respected, :func:`events_enabled`): after an accepted step
# the sign of every g_e (:func:`switching`) is compared with the side the run is on
# (:func:`_first_event`). On a change, the earliest root on the dense output gives the step length
# to the crossing, the step is redone with that length and the length corrected by Newton on
# g_e(y(t + h)) until |g_e| <= EVENT_TOL atol_i / rtol (:func:`_refine_crossing`); the run
# restarts at the crossing (on the new side, the state moved by ulps if rounding left it on the
# old one, so that f and its Jacobian are those of the new side), and the variational part jumps
# by the saltation matrix (:func:`_cross_surface`, :func:`saltation_matrix`).
def _dopri_template(y0, t0, t_stop, t_end, U, mu_0, P, rtol, atol, h0, hmax, t_out, max_steps):
    """Integrate y' = f(y) from t0 towards t_end; output at the sorted times ``t_out`` (dense).

    All stage vectors are allocated once per call; each stage sum is an explicit loop with
    the same operations, in the same order, as the array expressions of the textbook form
    (so the results are those of that form bit for bit). The run pauses after the first
    accepted step that reaches ``t_stop`` (no step is shortened for it): resumed from the
    returned (t, y, h_next) it continues exactly as an uninterrupted run (k1 = f(y) is
    recomputed, FSAL, to the same bits). Switching events: see the comment above. Returns
    (y, Y, n_steps, n_rejected, status, h_next, t, n_cross (per event), max |S - I| (scaled by
    atol) and max |g_e| / atol_i at the located crossings).
    """
    n = y0.shape[0]
    y = y0.copy()
    W = np.empty((9, n))  # the step's work vectors: y_new, ytmp and the stages k1 ... k7
    y_new, ytmp, k1, k2, k3, k4, k5, k6, k7 = W[0], W[1], W[2], W[3], W[4], W[5], W[6], W[7], W[8]
    n_out = t_out.shape[0]
    Y = np.full((n_out, n), np.nan)
    n_cross = np.zeros(N_EVENTS, np.int64)
    max_salt, max_gres = 0.0, 0.0
    ev_on = events_enabled(P)
    side = _sides(y, mu_0, P, ev_on)
    grad = np.empty(N_STATES)
    ev_main = np.array([1, 1, 8, 8, 8, 8])  # the state each surface is measured in (its tolerance)
    refining, ev_idx, n_ref = False, -1, 0
    h_orig, h_lo, h_hi = 0.0, 0.0, 0.0
    j_out = 0
    while j_out < n_out and t_out[j_out] <= t0:
        Y[j_out] = y
        j_out += 1
    t = t0
    h = min(1e-3, t_end - t0) if h0 <= 0.0 else (min(h0, t_end) if t0 == 0.0 else h0)  # resumed: as proposed
    _RHS(y, U, mu_0, P, k1)
    n_steps, n_rejected, status = 0, 0, 0
    if t_end <= t0:
        return y, Y, n_steps, n_rejected, status, h, t, n_cross, max_salt, max_gres
    h_next = h
    while t < t_end:
        if n_steps + n_rejected >= max_steps:
            status = 1
            break
        if not refining and h < 1e-14 * max(1.0, abs(t)):  # a step at the round-off of t (underflow), not a setting
            status = 2
            break
        last = not refining and t + h >= t_end
        if last:
            h_next, h = h, t_end - t
        for i in range(n):
            ytmp[i] = y[i] + h * (_A21 * k1[i])
        _RHS(ytmp, U, mu_0, P, k2)
        for i in range(n):
            ytmp[i] = y[i] + h * (_A31 * k1[i] + _A32 * k2[i])
        _RHS(ytmp, U, mu_0, P, k3)
        for i in range(n):
            ytmp[i] = y[i] + h * (_A41 * k1[i] + _A42 * k2[i] + _A43 * k3[i])
        _RHS(ytmp, U, mu_0, P, k4)
        for i in range(n):
            ytmp[i] = y[i] + h * (_A51 * k1[i] + _A52 * k2[i] + _A53 * k3[i] + _A54 * k4[i])
        _RHS(ytmp, U, mu_0, P, k5)
        for i in range(n):
            ytmp[i] = y[i] + h * (_A61 * k1[i] + _A62 * k2[i] + _A63 * k3[i] + _A64 * k4[i] + _A65 * k5[i])
        _RHS(ytmp, U, mu_0, P, k6)
        for i in range(n):
            y_new[i] = y[i] + h * (_A71 * k1[i] + _A73 * k3[i] + _A74 * k4[i] + _A75 * k5[i] + _A76 * k6[i])
        _RHS(y_new, U, mu_0, P, k7)
        err, finite = _error_norm(y, y_new, k1, k3, k4, k5, k6, k7, h, atol, rtol)
        crossing = False
        if refining:
            if err > 1.0:  # the shortened step fails its error test: retry from t with a smaller step
                refining, h, n_rejected = False, 0.5 * h, n_rejected + 1
                continue
            g_e = switching(y_new, mu_0, P, ev_idx)
            tol_e = EVENT_TOL * atol[ev_main[ev_idx]] / rtol
            done, h, h_lo, h_hi, n_ref = _refine_crossing(
                g_e, tol_e, h, h_lo, h_hi, n_ref, side[ev_idx], y_new, k7, mu_0, P, ev_idx, grad
            )
            if not done:
                continue
            refining, crossing = False, True
            max_gres = max(max_gres, abs(g_e) / atol[ev_main[ev_idx]])
        elif err <= 1.0 and ev_on:
            th_min, e_min = _first_event(y, y_new, k1, k3, k4, k5, k6, k7, h, mu_0, P, side)
            if th_min <= 1.0:
                ev_idx, refining, n_ref, h_orig, h_lo, h_hi, h = e_min, True, 0, h, 0.0, h, th_min * h
                continue
        if err <= 1.0:
            t_new = t_end if last else t + h
            # dense output on (t, t_new], only when an output time falls in the step
            while j_out < n_out and t_out[j_out] <= t_new:
                _dense_x(y, y_new, k1, k3, k4, k5, k6, k7, h, (t_out[j_out] - t) / h, n, Y[j_out])
                j_out += 1
            t = t_new
            y, y_new = y_new, y
            k1, k7 = k7, k1
            n_steps += 1
            if crossing:
                n_cross[ev_idx] += 1
                max_salt = _cross_surface(y, U, mu_0, P, ev_idx, side, atol, rtol, _AUG, grad, max_salt)
                _RHS(y, U, mu_0, P, k1)  # the new side's field (and Jacobian) at the crossing
                h = h_orig
                h_next = h
            else:
                fac = 10.0 if err == 0.0 else min(10.0, max(0.2, 0.9 * err**-0.2))
                h = min(h * fac, hmax)
                if not last:
                    h_next = h
            if t >= t_stop:
                break
        else:
            if not finite:
                # 1e-12 s: a failure guard at round-off against t, far below any step of the plant (~1e-3 s)
                if h < 1e-12:
                    status = 3
                    break
                h *= 0.1
            else:
                h *= max(0.2, 0.9 * err**-0.2)
            n_rejected += 1
    return y, Y, n_steps, n_rejected, status, h_next, t, n_cross, max_salt, max_gres


def _specialise(rhs_func, name: str, aug: bool = False):
    """The kernel :func:`_dopri_template` compiled with ``_RHS`` bound to ``rhs_func`` (``_AUG``: with
    the variational equations, which jump by the saltation matrix at the switching events).

    The right-hand side is a compile-time global, so numba inlines it into the stepping loop
    (a dispatcher passed as an argument would not be cached across processes). Each
    specialisation has its own qualified name, hence its own on-disk cache.
    """
    fn = types.FunctionType(_dopri_template.__code__, dict(globals(), _RHS=rhs_func, _AUG=aug), name)
    fn.__qualname__ = name
    fn.__doc__ = _dopri_template.__doc__
    return njit(cache=True)(fn)


#: the kernel for system (model) and for system (model) with its variational equations
_dopri_model = _specialise(rhs_into, "_dopri_model")
_dopri_aug = _specialise(rhs_aug_into, "_dopri_aug", aug=True)


#: the most steps (accepted + rejected) a run of :func:`integrate` or an ensemble takes, and the same for
#: :func:`flow_and_monodromy` (its steps cost 10 times more): method constants, not settings. They only stop a
#: run that has gone astray (no run of the pipeline comes near them); such a run ends with status "step budget exhausted"
#: and its reason, and no result is read from it
MAX_STEPS = 50_000_000
MAX_STEPS_VARIATIONAL = 5_000_000


def integrate(x0, t_end, U, mu_0, P, rtol, atol, t_out=None, h0=0.0, hmax=np.inf):
    """Integrate system (model) from ``x0`` over ``[0, t_end]`` with DOPRI5 (compiled).

    Parameters
    ----------
    x0 : array (9,)
        Initial state (theta_D, s, Q, psi_d, psi_q, psi_r, psi_rd, psi_rq, mu_D).
    t_end : float
        Integration time [s].
    U, mu_0 : float
        Voltage [V] and guide-vane setting.
    P : array
        Packed parameters, :func:`hpu.model.equations.pack`.
    rtol : float
        Relative tolerance.
    atol : array (9,)
        Absolute tolerances per state.
    t_out : array, optional
        Sorted output times in [0, t_end] (dense output, fourth order).

    Returns
    -------
    x_end : array (9,)
    X : array (len(t_out), 9)
        States at ``t_out`` (NaN where not reached).
    info : dict
        n_steps, n_rejected, status (code), reason.
    """
    t_out = np.zeros(0) if t_out is None else np.ascontiguousarray(t_out, dtype=float)
    y, Y, ns, nr, st, _, _, nc, _, gres = _dopri_model(
        np.asarray(x0, float),
        0.0,
        float(t_end),
        float(t_end),
        float(U),
        float(mu_0),
        P,
        float(rtol),
        np.asarray(atol, float),
        float(h0),
        float(hmax),
        t_out,
        MAX_STEPS,
    )
    return y, Y, _info(ns, nr, st, nc, 0.0, gres)


def _info(ns, nr, st, nc, salt, gres) -> dict:
    """The run's record: steps, status, crossings per switching surface and the event accuracy."""
    return {"n_steps": int(ns), "n_rejected": int(nr), "status": int(st), "reason": STATUS_TEXT[int(st)],
            "crossings": {name: int(c) for name, c in zip(EVENT_NAMES, nc, strict=True)},
            "max_saltation": float(salt), "max_event_residual": float(gres)}  # fmt: skip


def flow_and_monodromy(x0, T, U, mu_0, P, rtol, atol, t_out=None):
    """The flow phi(T, x0) and its derivative d phi / d x0 (variational equations).

    At a periodic orbit of period T this derivative is the monodromy matrix, whose
    eigenvalues are the Floquet multipliers. The deadband and limiters make the
    vector field piecewise smooth but continuous, so no saltation terms arise.
    The absolute tolerance of Phi_ij is rtol atol_i / atol_j (Phi maps scaled perturbations: without the
    factor rtol the small entries of Phi would go uncontrolled, and the monodromy could be off by 1e-5).
    """
    n = N_STATES
    atol = np.asarray(atol, float)
    y0 = np.concatenate([np.asarray(x0, float), np.eye(n).ravel()])
    atol_aug = np.concatenate([atol, float(rtol) * (atol[:, None] / atol[None, :]).ravel()])
    t_out = np.zeros(0) if t_out is None else np.ascontiguousarray(t_out, dtype=float)
    y, Y, ns, nr, st, _, _, nc, salt, gres = _dopri_aug(
        y0,
        0.0,
        float(T),
        float(T),
        float(U),
        float(mu_0),
        P,
        float(rtol),
        atol_aug,
        0.0,
        np.inf,
        t_out,
        MAX_STEPS_VARIATIONAL,
    )
    info = _info(ns, nr, st, nc, salt, gres)
    return y[:n], y[n:].reshape(n, n), Y[:, :n], info


def spectral_radius(x, U, mu_0, P) -> float:
    """max |lambda| of the Jacobian at ``x`` (to judge stiffness against the step size)."""
    return float(np.max(np.abs(np.linalg.eigvals(jacobian(np.asarray(x, float), U, mu_0, P)))))
