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
    from hpu.params import build_parameters

    return build_parameters(args.cfg)


@command("params", "derived generator parameters against the printed values")
def cmd_params(args):
    from hpu.params import derivation_table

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
    from hpu.balance import power, solve_balance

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
    from hpu.balance import solve_balance
    from hpu.model import jacobian, pack, steady_state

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
