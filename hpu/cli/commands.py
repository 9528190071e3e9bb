"""The ``hpu`` subcommands, each registered by :func:`hpu.cli.options.command` (the analyses are imported
inside each command, after :func:`hpu.cli.main` has pointed numba's cache at the keyed one)."""

from __future__ import annotations

import os
import warnings

import numpy as np

from hpu.cli.options import (
    COMMANDS,
    DS_MAX,
    PLOT_SUFFIXES,
    T_END_BOUND,
    UsageError,
    _arguments,
    _ds,
    _grid_num,
    _plot_path,
    _positive,
    _progress,
    _progress_bar,
    _save_plot,
    command,
    gamma_type,
)
from hpu.config import LIFT_ENV

__all__ = ["COMMANDS", "UsageError"]


def _parameters(args):
    from hpu.model.params import build_parameters

    return build_parameters(args.cfg)


def _operating_point(args, p):
    """The operating point at ``args.gamma``, refused with one line when no operating equilibrium exists."""
    from hpu.analysis.operating import operating_point

    b = operating_point(args.gamma, p)
    if b.status != "ok":
        raise UsageError(f"--gamma {args.gamma}: no operating equilibrium: {b.status}")
    return b


@command("params", "derived generator parameters against the printed values")
def cmd_params(args):
    """``hpu params``: the derived generator parameters against the printed values."""
    from hpu.model.params import derivation_table

    rows = derivation_table(args.cfg)
    if args.json:
        return rows
    lines = [f"{'quantity':24s} {'printed':>10s} {'computed':>12s} {'rel.err':>9s}  status"]
    for r in rows:
        lines.append(
            f"{r['name']:24s} {r['published']:10.5g} {r['computed']:12.6g} {r['rel_error']:9.2e}  {r['status']}"
        )
    return "\n".join(lines)


@command("balance", "mu_0 from the balance equation M_T(mu_0) = M_G(U, theta_0)")
def cmd_balance(args):
    """``hpu balance``: mu_0 from the balance equation at gamma."""
    from hpu.analysis.balance import power, solve_balance

    p = _parameters(args)
    U = args.gamma * p.U_nom
    b = solve_balance(U, p)
    out = {"gamma": args.gamma, "U": U, "mu_0": b.mu_0, "theta": b.theta, "saturated": b.saturated or None,
           "status": b.status, "P_printed": float(power(U, b.theta, p)), "P_park": float(power(U, b.theta, p, "park"))}  # fmt: skip
    if args.json:
        return out
    return "\n".join(f"{k:10s} {v}" for k, v in out.items())


@command("eig", "eigenvalues of the Jacobian at the operating equilibrium (theta_0, or where mu_0 saturates)")
def cmd_eig(args):
    """``hpu eig``: the eigenvalues of the Jacobian at the operating equilibrium: theta = theta_0, or,
    where the balance's mu_0 saturates at a gate stop, the angle that balances the torques there
    (the output names it: ``theta``, ``mu_0``, ``saturated``)."""
    p = _parameters(args)
    b = _operating_point(args, p)
    J = b.jacobian()
    if not np.all(np.isfinite(J)):
        raise UsageError(
            f"--gamma {args.gamma}: the Jacobian at the operating equilibrium is not finite "
            "(a parameter is outside the range the model can evaluate)"
        )
    from hpu.analysis.verdict import round_off_verdict

    ev = np.linalg.eigvals(J)
    ev = ev[np.lexsort((ev.imag, -ev.real))]
    v = round_off_verdict(J)
    if args.json:
        return {"gamma": args.gamma, "theta": float(b.theta), "mu_0": float(b.mu_0), "saturated": b.saturated or None,
                "stable": v.stable, "verdict": _verdict_text(v),
                "eigenvalues": [[float(e.real), float(e.imag)] for e in ev]}  # fmt: skip
    at = f"theta = {b.theta:.6g} rad, mu_0 = {b.mu_0:.6g}" + (f", saturated at {b.saturated}" if b.saturated else "")
    lines = [f"gamma = {args.gamma} ({at}): {_verdict_text(v)}"]
    lines += [f"  {e.real:+.6e} {e.imag:+.6e}j" for e in ev]
    return "\n".join(lines)


def _verdict_text(v) -> str:
    """ "stable", "unstable", or why round-off leaves it open (:mod:`hpu.analysis.verdict`)."""
    if v.verdict != "undetermined":
        return v.verdict
    return (
        f"undetermined: the largest real part {v.max_real:.3g} is within its round-off resolution "
        f"{v.resolution:.3g} 1/s (a parameter is extreme)"
    )


@command("equilibria", "every equilibrium on theta in [0, 2 pi), refined, with its stability")
def cmd_equilibria(args):
    """``hpu equilibria``: every equilibrium on theta in [0, 2 pi) with its stability."""
    from hpu.analysis.equilibria import find_equilibria
    from hpu.analysis.verdict import round_off_verdict
    from hpu.model.equations import jacobian, pack

    p = _parameters(args)
    eqs = find_equilibria(args.gamma, p, tol=args.cfg["analysis"]["stability"]["residual_tol"])
    verdicts = [round_off_verdict(jacobian(e.x, e.U, e.mu_0, pack(p))) for e in eqs]
    rows = [
        {"index": e.index, "theta": e.theta, "mu_0": e.mu_0, "residual": e.residual, "max_real": e.max_real,
         "stable": v.stable, "verdict": _verdict_text(v), "status": e.status, "reason": e.reason}
        for e, v in zip(eqs, verdicts, strict=True)
    ]  # fmt: skip
    if args.json:
        return {"gamma": args.gamma, "status": "ok" if rows else "no equilibrium", "equilibria": rows}
    if not rows:
        return f"gamma = {args.gamma}: no equilibrium"
    lines = [f"gamma = {args.gamma}: {len(rows)} equilibria (index 0 is the operating one)"]
    for r in rows:
        lines.append(
            f"  [{r['index']}] theta = {r['theta']:.6f} rad  residual {r['residual']:.1e}  "
            f"max Re lambda = {r['max_real']:+.3e}  {r['verdict']}  {r['status']}"
        )
    return "\n".join(lines)


#: The config key of ``hpu hopf``'s default scan (the workflow's Hopf search).
HOPF_GRID = "analysis.stability.hopf.gamma_grid"
#: The config block of ``hpu simulate``'s defaults (the paper's transient test of stability).
STABILITY_TEST = "analysis.transients.stability_test"


@command("hopf", "Hopf points of the operating equilibrium over gamma, with the first Lyapunov coefficient")
@_arguments(
    (
        ("--gamma-min",),
        dict(type=gamma_type("--gamma-min"), help=f"lower end of the search (default: {HOPF_GRID}.start)"),
    ),
    (
        ("--gamma-max",),
        dict(type=gamma_type("--gamma-max"), help=f"upper end of the search (default: {HOPF_GRID}.stop)"),
    ),
    (("--num",), dict(type=_grid_num, help=f"grid points of the bracketing scan (default: {HOPF_GRID}.num)")),
)
def cmd_hopf(args):
    """``hpu hopf``: the Hopf points on a gamma grid (:func:`hpu.analysis.hopf.find_hopf_points`)."""
    from hpu.analysis.hopf import find_hopf_points

    hs = args.cfg["analysis"]["stability"]["hopf"]
    grid_cfg = hs["gamma_grid"]
    args.gamma_min = grid_cfg["start"] if args.gamma_min is None else args.gamma_min
    args.gamma_max = grid_cfg["stop"] if args.gamma_max is None else args.gamma_max
    args.num = grid_cfg["num"] if args.num is None else args.num
    if not args.gamma_min < args.gamma_max:
        raise UsageError(f"--gamma-min {args.gamma_min} must be < --gamma-max {args.gamma_max}")
    p = _parameters(args)
    grid = np.linspace(args.gamma_min, args.gamma_max, args.num)
    # neighbouring sub-grids share their end points, so every bracket (g_i, g_i+1) is scanned once
    step = 200
    pts = []
    for k in _progress(range(0, args.num - 1, step), "hopf", "grid block", args):
        pts += find_hopf_points(
            p,
            grid[k : k + step + 1],
            xtol=hs["xtol"],
            h_transversal=hs["h_transversal"],
            h_forms=hs["h_forms"],
            residual_tol=args.cfg["analysis"]["stability"]["residual_tol"],
        )
    rows = [
        {"gamma": h.gamma, "omega": h.omega, "period": h.period, "dRe_dgamma": h.dRe_dgamma, "l1": h.l1,
         "criticality": h.criticality, "direction": h.direction}
        for h in pts
    ]  # fmt: skip
    step = (args.gamma_max - args.gamma_min) / (args.num - 1)
    status = "ok" if rows else (
        f"no sign change of the critical real part on the {args.num}-point grid of gamma in [{args.gamma_min}, "
        f"{args.gamma_max}] (step {step:.3g}: two Hopf points closer than a step are not seen; refine with --num)"
    )  # fmt: skip
    if args.json:
        return {"status": status, "hopf_points": rows}
    if not rows:
        return status
    return "\n".join(
        f"gamma = {r['gamma']:.7f}  omega = {r['omega']:.5f} rad/s  period = {r['period']:.5f} s  "
        f"dRe/dgamma = {r['dRe_dgamma']:+.4e}  l1 = {r['l1']:+.3e} ({r['criticality']})"
        for r in rows
    )


@command("simulate", "integrate system (model) from the operating equilibrium (or the paper's start)")
@_arguments(
    (
        ("--t-end",),
        dict(type=_positive("--t-end", 1.0e6), help=f"integration time [s] (default: {STABILITY_TEST}.t_end)"),
    ),
    (
        ("--ds",),
        dict(
            type=_ds,
            help=f"initial offset of s from the equilibrium, |ds| <= {DS_MAX} (default: {STABILITY_TEST}.delta)",
        ),
    ),
    (("--paper-start",), dict(action="store_true", help="start from the paper's initial data instead")),
    (
        ("--plot",),
        dict(type=_plot_path, metavar="FILE", help=f"save a time-series plot to FILE ({', '.join(PLOT_SUFFIXES)})"),
    ),
)
def cmd_simulate(args):
    """``hpu simulate``: a time series at gamma from a given state."""
    from hpu.analysis.transient import simulate
    from hpu.model.equations import pack
    from hpu.model.states import STATE_NAMES

    st = args.cfg["analysis"]["transients"]["stability_test"]
    if args.paper_start and args.ds is not None:
        raise UsageError(f"--ds: value {args.ds} has no effect with --paper-start (the paper's initial data); give one")
    args.t_end = st["t_end"] if args.t_end is None else args.t_end
    args.ds = st["delta"] if args.ds is None else args.ds
    dt_out = args.cfg["analysis"]["transients"]["dt_out"]
    if args.t_end < dt_out:  # the time series is sampled every dt_out seconds
        raise UsageError(
            f"--t-end: value {args.t_end:g} is shorter than the output step analysis.transients.dt_out = {dt_out:g} s; "
            f"allowed: {dt_out:g} <= t-end <= {T_END_BOUND:g}"
        )
    if args.t_end > T_END_BOUND and os.environ.get(LIFT_ENV) != "1":
        raise UsageError(
            f"--t-end: value {args.t_end} exceeds the bound {T_END_BOUND:g} s (long runs belong in the workflow); "
            f"set {LIFT_ENV}=1 to lift it"
        )
    p = _parameters(args)
    P = pack(p)
    b = _operating_point(args, p)
    U = b.U
    tc = args.cfg["analysis"]["transients"]
    if args.paper_start:
        x = np.array(tc["initial_state"], float)
    else:
        x = b.x.copy()
        x[1] += args.ds
    atol = args.cfg["analysis"]["solver"]["rtol"] * np.array(args.cfg["analysis"]["solver"]["state_scale"])
    n_chunks = max(1, int(np.ceil(args.t_end / 100.0)))
    ts, Xs = [], []
    t0 = 0.0
    for k in _progress(range(n_chunks), "simulate", "100 s", args):
        dt = min(100.0, args.t_end - t0)
        try:
            with warnings.catch_warnings():  # the integrator's own warnings: its failure is said in one line below
                warnings.simplefilter("ignore", UserWarning)
                t, X, info = simulate(x, dt, U, b.mu_0, P, tc["method"], tc["rtol"], atol, tc["dt_out"])
        except (ZeroDivisionError, FloatingPointError, OverflowError) as exc:
            raise UsageError(
                f"integration failed between t = {t0:.1f} and {t0 + dt:.1f} s: the model's right-hand side could not "
                f"be evaluated ({type(exc).__name__}: the state left the range the model can evaluate; "
                "a parameter far from its configured value, such as a tiny time constant, does this)"
            ) from None
        if info["status"] != "ok":
            bad = ~np.all(np.isfinite(X), axis=1)
            if bad.any() and not info.get("budget_spent"):
                reason = (
                    f"the state became non-finite at t = {t0 + t[np.argmax(bad)]:.4g} s (the integrator ran on, "
                    f"with method {tc['method']}; a parameter far from its configured value, such as a tiny "
                    "time constant, makes the system too stiff or unbounded)"
                )
            else:
                reason = info["reason"]
            raise UsageError(f"integration failed in the span from t = {t0:.1f} to {t0 + dt:.1f} s: {reason}")
        ts.append(t[(k > 0) :] + t0)
        Xs.append(X[(k > 0) :])
        x, t0 = X[-1], t0 + dt
    t, X = np.concatenate(ts), np.concatenate(Xs)
    tail = X[t >= 0.8 * t[-1]]
    out = {"gamma": args.gamma, "t_end": float(t[-1]), "final_state": dict(zip(STATE_NAMES, map(float, X[-1]), strict=True)),
           "ptp_s_last_20pct": float(np.ptp(tail[:, 1])), "ptp_theta_last_20pct": float(np.ptp(tail[:, 0]))}  # fmt: skip
    if args.plot:
        from hpu.report.plots import figure

        fig, axes = figure(nrows=3, sharex=True, figsize=(6.0, 5.0))
        for ax, i, label in zip(
            axes, (1, 0, 8), (r"$s$ [p.u.]", r"$\theta_\Delta$ [rad]", r"$\mu_\Delta$ [p.u.]"), strict=True
        ):
            ax.plot(t, X[:, i], lw=0.6)
            ax.set_ylabel(label)
        axes[-1].set_xlabel("t [s]")
        axes[0].set_title(f"gamma = {args.gamma}")
        _save_plot(fig, args.plot)
        out["plot"] = args.plot
    if args.json:
        return out
    return "\n".join(f"{k:22s} {v}" for k, v in out.items())


@command("cycle", "the periodic orbit of the operating equilibrium's branch at gamma, with Floquet multipliers")
def cmd_cycle(args):
    """``hpu cycle``: the periodic orbit of the branch at gamma, with its Floquet multipliers."""
    from hpu.analysis.cycle_branch import Continuation, cycles_at_gammas
    from hpu.analysis.cycles import Solver

    an = args.cfg["analysis"]
    solver, cont = Solver.from_config(an["solver"]), Continuation.from_config(an)
    # the branch has at most max_points orbits from each Hopf point; the bar counts them as they converge
    with _progress_bar("cycle", " orbits", args) as bar:
        o = cycles_at_gammas(_parameters(args), solver, cont, [args.gamma], callback=lambda _: bar.update(1))[0]
    if o is None or o.status != "ok":
        reason = "no converged orbit on the branch" if o is None else o.reason
        raise UsageError(f"no periodic orbit at gamma = {args.gamma}: {reason}")
    mult = np.sort(np.abs(o.multipliers))[::-1]
    nontrivial = mult[np.argsort(np.abs(mult - 1.0))[1:]]
    out = {"gamma": o.gamma, "period": o.T, "amplitude_s": o.amplitude_s, "amplitude_theta": o.amplitude_theta,
           "residual": o.residual, "max_abs_floquet_nontrivial": float(nontrivial.max()),
           "stable": bool(nontrivial.max() < 1.0), "floquet_abs": [float(m) for m in mult]}  # fmt: skip
    if args.json:
        return out
    return "\n".join(f"{k:28s} {v}" for k, v in out.items())


@command("check-fresh", "results files edited since written, without a sidecar, or built with other hpu code")
@_arguments(
    (("--results",), {"metavar": "DIR", "default": "results", "help": "results directory (default: results)"}),
    (("--scripts",), {"metavar": "DIR", "default": "workflow/scripts",
                      "help": "the workflow scripts, whose edits also make results stale (default: workflow/scripts)"}),
)  # fmt: skip
def cmd_check_fresh(args):
    """Exit status 0 only when every results file is known to be fresh; 1 when any is stale or cannot be
    judged (an unreadable sidecar, no code record), with --json too; 2 for a missing or empty directory."""
    from hpu.io import ResultsFileError, stale_results

    if args.set or args.config:
        raise UsageError(
            f"{'--set' if args.set else '--config'}: check-fresh compares the results with the code, not with "
            "settings; `snakemake -n` lists the jobs whose settings changed"
        )
    try:
        stale = stale_results(args.results, scripts=args.scripts)
    except ResultsFileError as err:
        raise UsageError(
            f"{'--scripts' if err.args[0].startswith('the workflow scripts') else '--results'}: {err}"
        ) from None
    if stale:
        args.exit_status = 1
        args.exit_message = f"{len(stale)} results file(s) stale or of unknown freshness; rebuild them with snakemake"
    if args.json:
        return stale
    if not stale:
        return f"all results under {args.results} were built with the current hpu code"
    return "\n".join(
        f"{s['path']}: {s['reason']}"
        + ("" if s["recorded"] == s["current"] else f" (built with code {s['recorded']}, the code is now {s['current'] or 'unknown'})")
        for s in stale
    )  # fmt: skip
