"""The ``hpu`` command line: one answer without the DAG.

Examples::

    hpu params
    hpu balance --gamma 0.89
    hpu eig --gamma 0.89 --set model.reading.deadband=respected
    hpu equilibria --gamma 0.89 --json
    hpu hopf
    hpu simulate --gamma 0.89 --t-end 2000 --plot out.png
    hpu cycle --gamma 0.88

Every command takes ``--config FILE`` and repeatable ``--set key=value`` overrides,
validated like the workflow's config, and ``--json`` for machine-readable output.
Bad arguments give a one-line error and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from hpu.config import ConfigError, load_config

COMMANDS: dict[str, Callable] = {}


class UsageError(ValueError):
    """A command-line argument is out of range."""


def command(name: str, help: str):
    def deco(fn):
        fn.help = help
        COMMANDS[name] = fn
        return fn

    return deco


def _gamma(text: str) -> float:
    try:
        g = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--gamma: {text!r} is not a number") from None
    if not (0.0 < g <= 2.0) or math.isnan(g):
        raise argparse.ArgumentTypeError(f"--gamma: value {g} is out of range; allowed: 0 < gamma <= 2")
    return g


def _positive(name: str):
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: {text!r} is not a number") from None
        if not v > 0 or math.isinf(v):
            raise argparse.ArgumentTypeError(f"{name}: value {v} is out of range; allowed: a finite number > 0")
        return v

    return parse


def _parameters(args):
    from hpu.model.params import build_parameters

    return build_parameters(args.cfg)


@command("params", "derived generator parameters against the printed values")
def cmd_params(args):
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
    from hpu.analysis.balance import power, solve_balance

    p = _parameters(args)
    U = args.gamma * p.U_nom
    b = solve_balance(U, p)
    out = {"gamma": args.gamma, "U": U, "mu_0": b.mu_0, "theta": b.theta, "saturated": b.saturated or None,
           "status": b.status, "P_printed": float(power(U, b.theta, p)), "P_park": float(power(U, b.theta, p, "park"))}  # fmt: skip
    if args.json:
        return out
    return "\n".join(f"{k:10s} {v}" for k, v in out.items())


@command("eig", "eigenvalues of the Jacobian at the operating equilibrium theta = theta_0")
def cmd_eig(args):
    from hpu.analysis.balance import solve_balance
    from hpu.model.equations import jacobian, pack, steady_state

    p = _parameters(args)
    U = args.gamma * p.U_nom
    b = solve_balance(U, p)
    x = steady_state(U, b.theta - p.theta_0, b.mu_0, p)
    ev = np.linalg.eigvals(jacobian(x, U, b.mu_0, pack(p)))
    ev = ev[np.lexsort((ev.imag, -ev.real))]
    stable = bool(ev.real.max() < 0)
    if args.json:
        return {"gamma": args.gamma, "stable": stable, "eigenvalues": [[float(e.real), float(e.imag)] for e in ev]}
    lines = [f"gamma = {args.gamma}: {'stable' if stable else 'unstable'}"]
    lines += [f"  {e.real:+.6e} {e.imag:+.6e}j" for e in ev]
    return "\n".join(lines)


def _arguments(*specs):
    """Attach extra argparse arguments to a command."""

    def deco(fn):
        fn.arguments = specs
        return fn

    return deco


@command("equilibria", "every equilibrium on theta in [0, 2 pi), refined, with its stability")
def cmd_equilibria(args):
    from hpu.analysis.equilibria import find_equilibria

    p = _parameters(args)
    eqs = find_equilibria(args.gamma, p, tol=args.cfg["analysis"]["stability"]["residual_tol"])
    rows = [
        {"index": e.index, "theta": e.theta, "mu_0": e.mu_0, "residual": e.residual, "max_real": e.max_real,
         "stable": e.stable, "status": e.status, "reason": e.reason}
        for e in eqs
    ]  # fmt: skip
    if args.json:
        return {"gamma": args.gamma, "equilibria": rows}
    if not rows:
        return f"gamma = {args.gamma}: no equilibrium"
    lines = [f"gamma = {args.gamma}: {len(rows)} equilibria (index 0 is the operating one)"]
    for r in rows:
        lines.append(
            f"  [{r['index']}] theta = {r['theta']:.6f} rad  residual {r['residual']:.1e}  "
            f"max Re lambda = {r['max_real']:+.3e}  {'stable' if r['stable'] else 'unstable'}  {r['status']}"
        )
    return "\n".join(lines)


@command("hopf", "Hopf points of the operating equilibrium over gamma, with the first Lyapunov coefficient")
@_arguments(
    (("--gamma-min",), dict(type=_gamma, default=0.5, help="lower end of the search (default 0.5)")),
    (("--gamma-max",), dict(type=_gamma, default=1.3, help="upper end of the search (default 1.3)")),
    (("--num",), dict(type=int, default=161, help="grid points of the bracketing scan (default 161)")),
)
def cmd_hopf(args):
    from hpu.analysis.hopf import find_hopf_points

    if not args.gamma_min < args.gamma_max:
        raise UsageError(f"--gamma-min {args.gamma_min} must be < --gamma-max {args.gamma_max}")
    if args.num < 2:
        raise UsageError(f"--num: value {args.num} is out of range; allowed: an integer >= 2")
    p = _parameters(args)
    hs = args.cfg["analysis"]["stability"]["hopf"]
    pts = find_hopf_points(p, np.linspace(args.gamma_min, args.gamma_max, args.num), xtol=hs["xtol"])
    rows = [
        {"gamma": h.gamma, "omega": h.omega, "period": h.period, "dRe_dgamma": h.dRe_dgamma, "l1": h.l1,
         "criticality": h.criticality, "direction": h.direction}
        for h in pts
    ]  # fmt: skip
    if args.json:
        return {"hopf_points": rows}
    if not rows:
        return f"no Hopf point on gamma in [{args.gamma_min}, {args.gamma_max}]"
    return "\n".join(
        f"gamma = {r['gamma']:.7f}  omega = {r['omega']:.5f} rad/s  period = {r['period']:.5f} s  "
        f"dRe/dgamma = {r['dRe_dgamma']:+.4e}  l1 = {r['l1']:+.3e} ({r['criticality']})"
        for r in rows
    )


@command("simulate", "integrate system (model) from the operating equilibrium (or the paper's start)")
@_arguments(
    (("--t-end",), dict(type=_positive("--t-end"), default=1000.0, help="integration time [s] (default 1000)")),
    (("--ds",), dict(type=float, default=1e-3, help="initial offset of s from the equilibrium (default 1e-3)")),
    (("--paper-start",), dict(action="store_true", help="start from the paper's initial data instead")),
    (("--plot",), dict(metavar="FILE.png", help="save a time-series plot")),
)
def cmd_simulate(args):
    from tqdm import tqdm

    from hpu.analysis.balance import solve_balance
    from hpu.model.equations import STATE_NAMES, pack, steady_state
    from hpu.analysis.transient import simulate

    p = _parameters(args)
    P = pack(p)
    U = args.gamma * p.U_nom
    b = solve_balance(U, p)
    tc = args.cfg["analysis"]["transients"]
    if args.paper_start:
        x = np.array(tc["initial_state"], float)
    else:
        x = steady_state(U, b.theta - p.theta_0, b.mu_0, p)
        x[1] += args.ds
    atol = args.cfg["analysis"]["solver"]["rtol"] * np.array(args.cfg["analysis"]["solver"]["state_scale"])
    n_chunks = max(1, int(np.ceil(args.t_end / 100.0)))
    ts, Xs = [], []
    t0 = 0.0
    for k in tqdm(range(n_chunks), desc="simulate", unit="chunk", disable=args.json or n_chunks < 5, file=sys.stderr):
        dt = min(100.0, args.t_end - t0)
        t, X, info = simulate(x, dt, U, b.mu_0, P, tc["method"], tc["rtol"], atol, tc["dt_out"])
        if info["status"] != "ok":
            raise UsageError(f"integration failed at t = {t0:.1f} s: {info['reason']}")
        ts.append(t[(k > 0) :] + t0)
        Xs.append(X[(k > 0) :])
        x, t0 = X[-1], t0 + dt
    t, X = np.concatenate(ts), np.concatenate(Xs)
    tail = X[t >= 0.8 * t[-1]]
    out = {"gamma": args.gamma, "t_end": float(t[-1]), "final_state": dict(zip(STATE_NAMES, map(float, X[-1]), strict=True)),
           "ptp_s_last_20pct": float(np.ptp(tail[:, 1])), "ptp_theta_last_20pct": float(np.ptp(tail[:, 0]))}  # fmt: skip
    if args.plot:
        from hpu.report.plots import figure, save_figure

        fig, axes = figure(nrows=3, sharex=True, figsize=(6.0, 5.0))
        for ax, i, label in zip(
            axes, (1, 0, 8), (r"$s$ [p.u.]", r"$\theta_\Delta$ [rad]", r"$\mu_\Delta$ [p.u.]"), strict=True
        ):
            ax.plot(t, X[:, i], lw=0.6)
            ax.set_ylabel(label)
        axes[-1].set_xlabel("t [s]")
        axes[0].set_title(f"gamma = {args.gamma}")
        save_figure(fig, Path(args.plot).with_suffix(".pdf"), args.plot)
        out["plot"] = args.plot
    if args.json:
        return out
    return "\n".join(f"{k:22s} {v}" for k, v in out.items())


@command("cycle", "the periodic orbit of the operating equilibrium's branch at gamma, with Floquet multipliers")
def cmd_cycle(args):
    from hpu.analysis.cycles import cycle_at_gamma

    o = cycle_at_gamma(args.cfg, args.gamma)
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


@command("check-fresh", "results files whose recorded code fingerprint differs from the current hpu code")
@_arguments((("--results",), {"metavar": "DIR", "default": "results", "help": "results directory (default: results)"}))
def cmd_check_fresh(args):
    from hpu.io import stale_results

    stale = stale_results(args.results)
    if args.json:
        return stale
    if not stale:
        return f"all results under {args.results} were built with the current hpu code"
    lines = [f"{s['path']}: built with code {s['recorded']}, the code is now {s['current'] or 'gone'}" for s in stale]
    print("\n".join(lines))
    raise SystemExit(f"hpu check-fresh: {len(stale)} stale results file(s); rebuild them with snakemake")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="hpu", description=__doc__.split("\n\n")[0])
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--config", metavar="FILE", help="config file (default: the repository's config.yaml)")
    common.add_argument(
        "--set", metavar="KEY=VALUE", action="append", default=[], help="override a config key (repeatable)"
    )
    common.add_argument("--json", action="store_true", help="print JSON")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, fn in COMMANDS.items():
        sp = sub.add_parser(name, parents=[common], help=fn.help, description=fn.help)
        for arg in getattr(fn, "arguments", ()):
            sp.add_argument(*arg[0], **arg[1])
        if name in ("balance", "eig", "equilibria", "simulate", "cycle"):
            sp.add_argument("--gamma", type=_gamma, default=1.0, help="U / U_nom (default 1)")
    return parser


def _overrides(items: list[str]) -> dict:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"--set: {item!r} is not of the form key=value")
        out[key] = value
    return out


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``hpu`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        args.cfg = load_config(args.config, _overrides(args.set))
        result = COMMANDS[args.command](args)
    except (ConfigError, UsageError) as err:
        print(f"hpu {args.command}: {err}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result, indent=2, default=float))
    else:
        print(result)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
