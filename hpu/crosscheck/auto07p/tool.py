"""Running AUTO-07p: where it is installed, gfortran, the constants file, one run and its output.

AUTO-07p (Doedel et al.) is driven without its interactive shell: :func:`run` writes the
constants file ``fort.2`` (and ``fort.3`` for a restart), runs the compiled executable
(:func:`hpu.crosscheck.auto07p.equations.build`) and parses ``fort.7``, ``fort.8`` and ``fort.9``
(:mod:`hpu.crosscheck.auto07p.parsing`).
"""

from __future__ import annotations

import os
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hpu.crosscheck.auto07p.parsing import Solution, parse_fort7, parse_fort8, parse_fort9
from hpu.crosscheck.optional import DEFAULT_AUTO_DIR, auto_dir  # noqa: F401  (the package's interface)
from hpu.crosscheck.optional import auto07p_missing_reason as missing_reason
from hpu.model.params import Parameters

#: the apt packages the cross-check needs
APT_PACKAGES = ("auto-07p", "gfortran")


class AutoError(RuntimeError):
    """AUTO-07p or gfortran is missing, failed, or wrote output that cannot be parsed."""


def require_auto() -> None:
    """Raise :class:`AutoError` with the reason when AUTO-07p or gfortran is missing."""
    reason = missing_reason()
    if reason is not None:
        raise AutoError(reason)


def gfortran(args: list[str], cwd: Path) -> None:
    """Run gfortran with ``args`` in ``cwd``; :class:`AutoError` with its stderr on failure."""
    res = subprocess.run(["gfortran", *args], cwd=cwd, capture_output=True, text=True)
    if res.returncode != 0:
        raise AutoError(f"gfortran {' '.join(args)} failed in {cwd}:\n{res.stderr[-4000:]}")


def _const_value(v) -> str:
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_const_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_const_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def constants_file(constants: dict) -> str:
    """AUTO-07p's constants file (new keyword format, Sec. 10.1 of the AUTO manual)."""
    return "\n".join(f"{k} = {_const_value(v)}" for k, v in constants.items()) + "\n"


@dataclass
class AutoRun:
    """The parsed output of one AUTO-07p run."""

    branch: pd.DataFrame  # fort.7: branch, point, type, label, stable, par columns
    solutions: list[Solution]
    floquet: dict[tuple[int, int], np.ndarray]  # (branch, |point|) -> complex multipliers
    eigenvalues: dict[tuple[int, int], np.ndarray]
    stdout: str
    fort8: str
    wall_time: float = 0.0


@dataclass
class AutoModel:
    """A compiled AUTO-07p executable for one parameter set."""

    p: Parameters
    workdir: Path
    exe: Path
    scaling: object  # hpu.crosscheck.auto07p.equations.Scaling: x = x_eq(gamma) + c y
    gamma_start: float
    runs: list = field(default_factory=list)
    _x_eq: dict = field(default_factory=dict, repr=False)  # gamma -> x_eq(gamma), shared by an orbit's mesh points

    def x_of(self, y: np.ndarray, gamma: float) -> np.ndarray:
        """States x from AUTO's variables y at ``gamma`` (as ``scaling.to_x``, x_eq(gamma) computed once per gamma)."""
        from hpu.crosscheck.auto07p.equations import operating_equilibrium  # (equations imports this module)

        x_eq = self._x_eq.get(gamma)
        if x_eq is None:
            x_eq = self._x_eq[gamma] = operating_equilibrium(self.p, gamma)
        return x_eq + self.scaling.c * np.asarray(y)


#: seconds one AUTO-07p run may take before it is stopped: a guard, not a setting. A run of the pipeline
#: takes seconds; one that hangs is stopped (subprocess.TimeoutExpired) and no result is read from it
AUTO_TIMEOUT_S = 600.0


def run(am: AutoModel, constants: dict, restart: str | None = None) -> AutoRun:
    """Run AUTO-07p once with ``constants``; ``restart`` is the fort.8 text to restart from.

    NDIM is always the model's state dimension, ``am.p.n_states``.
    """
    wd = am.workdir
    for f in ("fort.2", "fort.3", "fort.7", "fort.8", "fort.9"):
        (wd / f).unlink(missing_ok=True)
    # the state dimension is the model's (9, or 8 + 2 n with an elastic column of n sections)
    (wd / "fort.2").write_text(constants_file(dict(constants, NDIM=am.p.n_states)))
    if restart is not None:
        (wd / "fort.3").write_text(restart)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.perf_counter()
    res = subprocess.run([str(am.exe)], cwd=wd, capture_output=True, text=True, timeout=AUTO_TIMEOUT_S, env=env)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise AutoError(f"AUTO-07p exited with {res.returncode}: {res.stderr[-2000:]}{res.stdout[-2000:]}")
    try:
        b = parse_fort7((wd / "fort.7").read_text())
        fort8 = (wd / "fort.8").read_text() if (wd / "fort.8").exists() else ""
        sols = parse_fort8(fort8)
        fl, ev = parse_fort9((wd / "fort.9").read_text())
    except (OSError, ValueError, IndexError) as exc:
        raise AutoError(f"AUTO-07p output in {wd} cannot be parsed: {exc}\n{res.stdout[-2000:]}") from exc
    out = AutoRun(b, sols, fl, ev, res.stdout, fort8, wall)
    am.runs.append(out)
    return out
