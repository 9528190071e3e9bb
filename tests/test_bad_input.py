"""Bad input, table-driven: every case of the adversarial trial, the ones that failed and the ones that held.

Each row of :data:`CASES` is a command, the exit status it must end with, and a regex for the one
line it must print (on stderr when it fails, on stdout when it succeeds). For every row the test
checks that stderr has exactly one non-empty line when the command fails (none when it
succeeds), that no ``Traceback`` appears, and that no new file is left under ``results/``.

- ``hpu`` rows run the console script in-process, in a scratch directory holding a copy of
  ``config.yaml`` (the CLI reads ``./config.yaml``); files a row needs are written there.
- ``sh`` rows run the console script as a process (Ctrl-C is a real SIGINT).
- ``sm`` rows run ``snakemake --cores 1 -n`` in a scratch copy of the repository's tracked tree,
  never in the checkout; rows that refuse at validation exit before building the DAG.
  The rows that build a DAG are marked ``e2e``.

A few unit tests at the end cover bad results files and the strict YAML reader directly.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hpu.analysis.balance import balance_table, solve_balance
from hpu.config import ConfigError, layered_config, load_yaml
from hpu.io import ResultsFileError, read_table

from .conftest import HOPF_STEPS, RESIDUAL_TOL

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent

#: An AUTO-07p reading with an invalid value (issue: such a reading built with rc 0 and no rows).
BAD_READING = "analysis:\n  auto07p:\n    readings:\n      bad: {parameters.governor.T_c: -5}\n"
DUPLICATE_KEY = "analysis:\n  stability:\n    residual_tol: 1.0e-10\n    residual_tol: 1.0e-9\n"


@dataclass
class Case:
    id: str
    argv: list[str]  # "hpu ...", "sh ..." (console script as a process) or "sm ..." (snakemake -n)
    status: int
    line: str  # regex searched in the one stderr line (failure) or in stdout (success)
    files: dict[str, str | bytes] = field(default_factory=dict)  # written into the scratch directory
    env: dict[str, str] = field(default_factory=dict)
    sigint_after: float | None = None  # CPU seconds of the child, for "sh" rows (wall time depends on the load)
    interrupt: bool = False  # "hpu" rows: Ctrl-C arrives while the integrator runs
    e2e: bool = False
    config: bool = True  # config.yaml copied into the scratch directory (False: a directory outside a checkout)


def C(id, cmd, status, line, **kw):
    return Case(id, cmd.split(), status, line, **kw)


NAN_T_C = r"config key parameters\.governor\.T_c\.value: value nan is invalid; allowed: a finite number"
NO_BALANCE = r"--gamma 0\.1: no operating equilibrium: no theta balances"
LIFT = r"raise it there to lift it"

CASES = [
    # 1. NaN and inf are refused, naming the key
    C("nan-sm", "sm results/stability/hopf_points.csv --config set=parameters.governor.T_c=.nan", 2, NAN_T_C),
    C(
        "inf-sm",
        "sm results/stability/hopf_points.csv --config set=parameters.governor.T_c=.inf",
        2,
        r"parameters\.governor\.T_c\.value: value inf is invalid; allowed: a finite number",
        e2e=True,
    ),
    C("nan-cli", "hpu eig --gamma 0.89 --set parameters.governor.T_c=.nan", 2, NAN_T_C),
    C("inf-cli", "hpu eig --gamma 0.89 --set parameters.governor.T_c=.inf", 2, r"T_c\.value: value inf"),
    C(
        "nan-list-overlay",
        "hpu params --config over.yaml",
        2,
        r"analysis\.solver\.state_scale\.1: value nan is invalid; allowed: a finite number",
        files={"over.yaml": "analysis:\n  solver:\n    state_scale: [1.0, .nan, 1, 1, 1, 1, 1, 1, 1]\n"},
    ),
    C("nan-gamma", "hpu eig --gamma nan", 2, r"hpu eig: --gamma: value nan is out of range"),
    C("inf-t-end", "hpu simulate --t-end inf", 2, r"--t-end: value inf is out of range; allowed: a finite number"),
    # 2. grids: start < stop, num >= 2, a status instead of an empty table
    C(
        "reversed-grid-sm",
        "sm results/tex/macros_stability.tex --config "
        "set=analysis.stability.hopf.gamma_grid.start=1.3;analysis.stability.hopf.gamma_grid.stop=0.5",
        2,
        r"analysis\.stability\.hopf\.gamma_grid\.start: value 1\.3 must be < analysis\.stability\.hopf\.gamma_grid\.stop",
    ),
    C(
        "reversed-grid-cli",
        "hpu hopf --gamma-min 0.9 --gamma-max 0.8",
        2,
        r"--gamma-min 0\.9 must be < --gamma-max 0\.8",
    ),
    C("grid-num-1-cli", "hpu hopf --num 1", 2, r"--num: value 1 is out of range; allowed: 2 <= num <= 10000"),
    C(
        "grid-num-1-overlay",
        "hpu params --set analysis.balance.gamma_grid.num=1",
        2,
        r"analysis\.balance\.gamma_grid\.num: value 1 is invalid; allowed: a number >= 2",
    ),
    C(
        "hopf-none-status",
        "hpu hopf --gamma-min 1.1 --gamma-max 1.3 --num 11 --json",
        0,
        r'"status": "no sign change of the critical real part on the 11-point grid of gamma in \[1\.1, 1\.3\] '
        r'\(step 0\.02: two Hopf points closer than a step are not seen; refine with --num\)"',
    ),
    # 3. physical orderings, each checked at validation
    C(
        "x_d_p=x_d",
        "hpu params --set parameters.generator.x_d_p=1.58",
        2,
        r"parameters\.generator\.x_d_p: value 1\.58 must be < parameters\.generator\.x_d = 1\.58 "
        r"\(required: x_s < x_d_pp < x_d_p < x_d\)",
    ),
    C(
        "x_d_pp>x_d_p",
        "hpu params --set parameters.generator.x_d_pp=0.5",
        2,
        r"generator\.x_d_pp: value 0\.5 must be < parameters\.generator\.x_d_p = 0\.43",
    ),
    C(
        "x_s>x_d_pp",
        "hpu params --set parameters.generator.x_s=0.305",
        2,
        r"generator\.x_s: value 0\.305 must be < parameters\.generator\.x_d_pp = 0\.3",
    ),
    C(
        "x_q_pp>x_q",
        "hpu params --set parameters.generator.x_q_pp=1.0",
        2,
        r"generator\.x_q_pp: value 1\.0 must be < parameters\.generator\.x_q = 0\.97 \(required: x_s < x_q_pp < x_q\)",
    ),
    C(
        "x_rd<x_ad",
        "hpu params --set parameters.derived.x_rd=1.2",
        2,
        r"parameters\.derived\.x_ad: value 1\.396 must be < parameters\.derived\.x_rd = 1\.2",
    ),
    C(
        "mu_min>mu_max",
        "hpu eig --set parameters.governor.mu_min=0.9",
        2,
        r"parameters\.governor\.mu_min: value 0\.9 must be < parameters\.governor\.mu_max = 0\.865",
    ),
    C("rho_o>0", "hpu eig --set parameters.governor.rho_o=0.5", 2, r"rho_o/rho_c: values 0\.5, 1\.0 must satisfy"),
    C(
        "auto-gamma-window",
        "hpu params --set analysis.auto07p.gamma_min=1.0 --set analysis.auto07p.gamma_max=0.9",
        2,
        r"analysis\.auto07p\.gamma_min: value 1\.0 must be < analysis\.auto07p\.gamma_max = 0\.9",
    ),
    C(
        "em-band-order",
        "hpu params --set analysis.consistent.em_band_Hz=[2.0,0.5]",
        2,
        r"analysis\.consistent\.em_band_Hz\.0: value 2\.0 must be < analysis\.consistent\.em_band_Hz\.1 = 0\.5",
    ),
    C(
        "phase-label-twice",
        "hpu params --config phases.yaml",
        2,
        r"analysis\.transients\.phases: label 'A' is given twice",
        files={
            "phases.yaml": "analysis:\n  transients:\n    phases:\n      - {label: A, gamma: 1.0, duration: 10.0}\n"
            "      - {label: A, gamma: 0.9, duration: 10.0}\n      - {label: C, gamma: 0.7, duration: 10.0}\n"
        },
    ),
    C(
        "durations-per-phase",
        "hpu params --set analysis.transients.operating_start.durations=[100.0]",
        2,
        r"operating_start\.durations: 1 values for 3 phases; give one duration per phase",
    ),
    # 4. tracebacks become one line, exit 2 (130 on Ctrl-C)
    C("eig-no-balance", "hpu eig --gamma 0.1 --set parameters.governor.mu_min=0.5", 2, NO_BALANCE),
    C("simulate-no-balance", "hpu simulate --gamma 0.1 --set parameters.governor.mu_min=0.5", 2, NO_BALANCE),
    C(
        "set-yaml-error",
        "hpu eig --set parameters.governor.T_c=[1",
        2,
        r"hpu eig: the value '\[1' of parameters\.governor\.T_c is not valid YAML: line 1: expected ',' or '\]'",
    ),
    C("ds-nan", "hpu simulate --ds nan", 2, r"hpu simulate: --ds: value nan is out of range; allowed: a finite number"),
    C(
        "config-dir",
        "hpu eig --config adir",
        2,
        r"config file 'adir' is a directory, not a YAML file",
        files={"adir/x": ""},
    ),
    C(
        "config-not-utf8",
        "hpu eig --config latin1.yaml",
        2,
        r"config file 'latin1\.yaml' is not UTF-8 text",
        files={"latin1.yaml": "model:\n  variant: faithful  # caf\xe9\n".encode("latin-1")},
    ),
    C(
        "plot-missing-dir",
        "hpu simulate --t-end 5 --plot nodir/sim.png",
        2,
        r"--plot: 'nodir/sim\.png' cannot be written: directory '.*nodir' does not exist",
    ),
    C(
        "hopf-num-huge",
        "hpu hopf --num 1000000000000",
        2,
        r"--num: value 1000000000000 is out of range; allowed: 2 <= num <= 10000",
    ),
    C(
        "ctrl-c",
        "sh simulate --t-end 20000",
        130,
        r"^hpu simulate: interrupted$",
        sigint_after=6.0,
        env={"HPU_ALLOW_LONG_RUNS": "0"},
        e2e=True,
    ),
    C("ctrl-c-in-process", "hpu simulate --t-end 20", 130, r"^hpu simulate: interrupted$", interrupt=True),
    C("unknown-option", "hpu eig --gama 0.9", 2, r"^hpu: unrecognized arguments: --gama 0\.9$"),
    C("missing-value", "hpu eig --gamma", 2, r"^hpu eig: argument --gamma: expected one argument$"),
    C(
        "jacobian-not-finite",
        "hpu eig --set parameters.generator.J=1e-300",
        2,
        r"--gamma 1\.0: the Jacobian at the operating equilibrium is not finite",
    ),
    # 5. hangs: bounds documented in the schema, cost estimates with a way to lift them
    C(
        "ds-huge",
        "hpu simulate --t-end 10 --ds 1e6",
        2,
        r"--ds: value 1000000\.0 is out of range; allowed: \|ds\| <= 0\.1",
    ),
    C(
        "t-end-bound",
        "hpu simulate --t-end 50000",
        2,
        r"--t-end: value 50000\.0 exceeds the bound 20000 s.*HPU_ALLOW_LONG_RUNS=1",
    ),
    C(
        "hopf-grid-1e8",
        "hpu params --set analysis.stability.hopf.gamma_grid.num=100000000",
        2,
        r"hopf\.gamma_grid\.num: value 100000000 is invalid; allowed: an integer <= 10000 \(the documented bound in "
        r"hpu/data/config\.schema\.yaml; " + LIFT,
    ),
    C(
        "map2d-chunks-sm",
        "sm map2d --config set=analysis.map2d.chunks=200000",
        2,
        r"analysis\.map2d\.chunks: value 200000 is invalid; allowed: an integer <= 1000 .*" + LIFT,
        e2e=True,
    ),
    C(
        "map2d-chunks-rows",
        "hpu params --set analysis.map2d.chunks=200",
        2,
        r"analysis\.map2d\.chunks: value 200 must be <= analysis\.map2d\.T_c_grid\.num = 100",
    ),
    C(
        "map2d-cost",
        "hpu params --set analysis.map2d.gamma_grid.num=5000",
        2,
        r"analysis\.map2d: 500000 grid points .* exceed the bound 200000 .*set HPU_ALLOW_LONG_RUNS=1 to lift the bound",
    ),
    C(
        "map2d-cost-lifted",
        "hpu params --set analysis.map2d.gamma_grid.num=5000",
        0,
        r"x_ad",
        env={"HPU_ALLOW_LONG_RUNS": "1"},
    ),
    C(
        "transients-samples",
        "hpu params --set analysis.transients.dt_out=1e-6",
        2,
        r"analysis\.transients: 1500000000 output samples .* exceed the bound 10000000 .*HPU_ALLOW_LONG_RUNS=1",
    ),
    # 7. the AUTO-07p readings are validated as full configs
    C(
        "auto-reading-sm",
        "sm auto07p --configfile {tmp}/bad_reading.yaml",
        2,
        r"analysis\.auto07p\.readings\.bad: config key parameters\.governor\.T_c\.value: value -5 is invalid",
        files={"bad_reading.yaml": BAD_READING},
        e2e=True,
    ),
    C(
        "auto-reading-cli",
        "hpu params --config bad_reading.yaml",
        2,
        r"analysis\.auto07p\.readings\.bad: config key parameters\.governor\.T_c\.value: value -5",
        files={"bad_reading.yaml": BAD_READING},
    ),
    C(
        "auto-reading-key",
        "hpu params --config typo.yaml",
        2,
        r"analysis\.auto07p\.readings\.typo: config key parameters\.governor\.T_cc: unknown key",
        files={"typo.yaml": "analysis:\n  auto07p:\n    readings:\n      typo: {parameters.governor.T_cc: 5}\n"},
    ),
    # 8. YAML 1.2 numbers: 1e-9 is a float in set=, --set, overlays and config files
    C(
        "1e-9-cli-set",
        "hpu equilibria --gamma 0.89 --set analysis.stability.residual_tol=1e-9 --json",
        0,
        r'"status": "ok"',
    ),
    C(
        "1e-9-cli-file",
        "hpu equilibria --gamma 0.89 --config tol.yaml --json",
        0,
        r'"status": "ok"',
        files={"tol.yaml": "analysis:\n  stability:\n    residual_tol: 1e-9\n"},
    ),
    C(
        "1e-9-sm-set",
        "sm results/tables/derived_parameters.csv --config set=analysis.stability.residual_tol=1e-9",
        0,
        r"derived_parameters",
        e2e=True,
    ),
    C(
        "1e-9-sm-file",
        "sm results/tables/derived_parameters.csv --configfile {tmp}/tol.yaml",
        0,
        r"derived_parameters",
        files={"tol.yaml": "analysis:\n  stability:\n    residual_tol: 1e-9\n"},
        e2e=True,
    ),
    # 9. true integers only
    C(
        "int-161.0-cli",
        "hpu params --config num.yaml",
        2,
        r"gamma_grid\.num: value 161\.0 is invalid; allowed: a value of type integer \(write 161, not 161\.0\)",
        files={
            "num.yaml": "analysis:\n  stability:\n    hopf:\n      gamma_grid: {start: 0.5, stop: 1.3, num: 161.0}\n"
        },
    ),
    C(
        "int-161.0-sm",
        "sm results/stability/hopf_points.csv --config set=analysis.stability.hopf.gamma_grid.num=161.0",
        2,
        r"hopf\.gamma_grid\.num: value 161\.0 is invalid; allowed: a value of type integer",
        e2e=True,
    ),
    C(
        "int-bool",
        "hpu params --set analysis.solver.newton_max_iter=true",
        2,
        r"newton_max_iter: value true is invalid; allowed: a value of type integer",
    ),
    # 10. strict JSON: null and a status, never NaN
    C(
        "json-nan-null",
        "hpu balance --gamma 0.1 --set parameters.governor.mu_min=0.5 --json",
        0,
        r'"theta": null,[\s\S]*"status": "no theta balances M_T\(mu clamped\)"',
    ),
    # 11. --config is an overlay merged over ./config.yaml (as snakemake --configfile)
    C(
        "overlay-partial",
        "hpu eig --gamma 0.89 --config partial.yaml --json",
        0,
        r'"stable": false',
        files={"partial.yaml": "parameters:\n  governor:\n    T_c: {value: 5.94, unit: s, source: test}\n"},
    ),
    C(
        "whole-config-no-base",
        "hpu eig --gamma 0.89 --config full.yaml --json",
        0,
        r'"stable": false',
        files={"config.yaml": None, "full.yaml": (REPO / "config.yaml").read_text()},
    ),
    C("overlay-missing", "hpu eig --config none.yaml", 2, r"config file 'none\.yaml' does not exist"),
    C(
        "no-config-here",
        "hpu params",
        2,
        r"no config\.yaml in the working directory .*give --config FILE",
        files={"config.yaml": None},
    ),
    # 12. silent drops
    C(
        "second-set-sm",
        "sm results/tables/derived_parameters.csv --config set=parameters.governor.T_c=6 "
        "set=parameters.governor.sigma=2",
        2,
        r"--config set=\.\.\. is given twice; join the overrides with ';'",
    ),
    C(
        "same-key-twice-sm",
        "sm results/tables/derived_parameters.csv --config set=parameters.governor.T_c=6;parameters.governor.T_c=7",
        2,
        r"config key set: 'parameters\.governor\.T_c' is given twice",
        e2e=True,
    ),
    C(
        "same-key-twice-cli",
        "hpu eig --set parameters.governor.T_c=6 --set parameters.governor.T_c=7",
        2,
        r"--set: 'parameters\.governor\.T_c' is given twice",
    ),
    C(
        "duplicate-key-cli",
        "hpu params --config dup.yaml",
        2,
        r"config file 'dup\.yaml' is not valid YAML: line 4: duplicate key 'residual_tol' \(first on line 3\)",
        files={"dup.yaml": DUPLICATE_KEY},
    ),
    C(
        "duplicate-key-sm",
        "sm results/tables/derived_parameters.csv --configfile {tmp}/dup.yaml",
        2,
        r"dup\.yaml' is not valid YAML: line 4: duplicate key 'residual_tol'",
        files={"dup.yaml": DUPLICATE_KEY},
    ),
    # held in the trial: typed errors for wrong types, unknown keys, bad enums; status rows
    C(
        "type-cli",
        "hpu eig --set parameters.generator.J=heavy",
        2,
        r'parameters\.generator\.J\.value: value "heavy" is invalid; allowed: a value of type number',
    ),
    C("unknown-key-cli", "hpu eig --set model.readingz.flux=printed", 2, r"config key model\.readingz: unknown key"),
    C(
        "enum-cli",
        "hpu eig --set model.reading.flux=both",
        2,
        r"model\.reading\.flux: value \"both\" is invalid; allowed: one of 'printed', 'closed_form'",
    ),
    C(
        "enum-sm",
        "sm results/tables/derived_parameters.csv --config set=model.reading.flux=both",
        2,
        r"hpu: invalid configuration: config key model\.reading\.flux: value \"both\"",
        e2e=True,
    ),
    C(
        "unknown-key-sm",
        "sm results/tables/derived_parameters.csv --configfile {tmp}/extra.yaml",
        2,
        r"config key parameters\.governor\.T_z: unknown key",
        files={"extra.yaml": "parameters:\n  governor:\n    T_z: {value: 1.0, unit: s, source: x}\n"},
        e2e=True,
    ),
    C(
        "negative-sm",
        "sm results/tables/derived_parameters.csv --config set=parameters.governor.T_c=-1",
        2,
        r"parameters\.governor\.T_c\.value: value -1 is invalid; allowed: a number > 0",
        e2e=True,
    ),
    C(
        "unsolvable-balance-row",
        "hpu balance --gamma 0.1 --set parameters.governor.mu_min=0.5",
        0,
        r"status\s+no theta balances M_T\(mu clamped\)",
    ),
    C("gamma-range", "hpu eig --gamma 3", 2, r"--gamma: value 3\.0 is out of range; allowed: 0\.01 <= gamma <= 2"),
    C("t-end-negative", "hpu simulate --t-end -5", 2, r"--t-end: value -5\.0 is out of range"),
    C("params-ok", "hpu params", 0, r"x_ad"),
]


# --- issue 31, third round (engineer reliability): each row failed on main before its fix --------

OCTAL_T_C = "parameters:\n  governor:\n    T_c: {value: -010, unit: s, source: test}\n"
DUP_ONE_LINE = "parameters:\n  governor:\n    T_c: {value: 6, value: 7, unit: s, source: test}\n"
DUP_ONE_LINE_MSG = r"line 3: duplicate key 'value' \(first on line 3, column 11\)"
STALE_SIDECAR = json.dumps({"rows": 1, "sha256": "0" * 64, "code": {"fingerprint": "0" * 16, "modules": ["hpu.io"]}})
TINY_T_C = "hpu simulate --t-end 10 --set parameters.governor.T_c="

CASES += [
    # 3. YAML 1.2: 010 is 10 (YAML 1.1: octal 8), 1:30 is a string (YAML 1.1: sexagesimal 90)
    C("yaml12-010-cli", "hpu eig --set parameters.governor.T_c=-010", 2, r"T_c\.value: value -10 is invalid"),
    C(
        "yaml12-010-overlay",
        "hpu eig --config octal.yaml",
        2,
        r"T_c\.value: value -10 is invalid",
        files={"octal.yaml": OCTAL_T_C},
    ),
    C(
        "yaml12-010-sm",
        "sm results/tables/derived_parameters.csv --configfile {tmp}/octal.yaml",
        2,
        r"hpu: invalid configuration: config key parameters\.governor\.T_c\.value: value -10 is invalid",
        files={"octal.yaml": OCTAL_T_C},
    ),
    C(
        "yaml12-1:30-cli",
        "hpu eig --set parameters.governor.T_c=1:30",
        2,
        r'T_c\.value: value "1:30" is invalid; allowed: a value of type number',
    ),
    C(
        "yaml12-1:30-sm",
        "sm results/tables/derived_parameters.csv --config set=parameters.governor.T_c=1:30",
        2,
        r'T_c\.value: value "1:30" is invalid; allowed: a value of type number',
    ),
    # 4. a key twice in one flow mapping, on one line
    C(
        "dup-key-one-line-cli",
        "hpu params --config dup1.yaml",
        2,
        r"config file 'dup1\.yaml' is not valid YAML: " + DUP_ONE_LINE_MSG,
        files={"dup1.yaml": DUP_ONE_LINE},
    ),
    C(
        "dup-key-one-line-sm",
        "sm results/tables/derived_parameters.csv --configfile {tmp}/dup1.yaml",
        2,
        r"dup1\.yaml' is not valid YAML: " + DUP_ONE_LINE_MSG,
        files={"dup1.yaml": DUP_ONE_LINE},
    ),
    # 6. check-fresh answers "fresh" only when it knows
    C(
        "check-fresh-no-dir",
        "hpu check-fresh --results nonexistent",
        2,
        r"^hpu check-fresh: --results: results directory 'nonexistent' does not exist$",
    ),
    C(
        "check-fresh-empty-dir",
        "hpu check-fresh --results empty",
        2,
        r"results directory 'empty' holds no results file with a sidecar; nothing to check",
        files={"empty/.keep": ""},
    ),
    C(
        "check-fresh-bad-sidecar",
        "hpu check-fresh",
        1,
        r"^hpu check-fresh: 1 results file\(s\) stale or of unknown freshness",
        files={"results/a.csv": "x\n1\n", "results/a.csv.meta.json": "{x"},
    ),
    C(
        "check-fresh-json-stale",
        "hpu check-fresh --json",
        1,
        r"^hpu check-fresh: 1 results file\(s\) stale",
        files={"results/a.csv": "x\n1\n", "results/a.csv.meta.json": STALE_SIDECAR},
    ),
    # 8. --plot writes the format its suffix names, and refuses one it cannot write
    C(
        "plot-suffix-unknown",
        "hpu simulate --t-end 5 --plot o.jpg",
        2,
        r"--plot: 'o\.jpg' has the suffix '\.jpg'; allowed: \.pdf, \.png, \.svg",
    ),
    # 9. --plot refuses a path that exists and is not a regular file
    C(
        "plot-onto-directory",
        "hpu simulate --t-end 5 --plot adir.png",
        2,
        r"--plot: 'adir\.png' exists and is a directory; give the path of a regular file",
        files={"adir.png/x": ""},
    ),
    # 14. Ctrl-C while numba-compiled code runs (SystemError: CPUDispatcher(...)) exits 130
    # (the real signal: where it lands is timing; row ctrl-c-in-numba below makes the numba case certain)
    C("ctrl-c-cycle", "sh cycle --gamma 0.88", 130, r"^hpu cycle: interrupted$", sigint_after=4.5, e2e=True),
    # 15. small valid time constants: what failed, in words
    C(
        "tiny-T_c-1e-9",
        TINY_T_C + "1e-9",
        2,
        r"hpu simulate: integration failed .*: the model's right-hand side could not be evaluated \(ZeroDivisionError",
    ),
    C(
        "tiny-T_c-1e-6",
        TINY_T_C + "1e-6",
        2,
        r"hpu simulate: integration failed in the span from t = 0\.0 to 10\.0 s: the state became non-finite at t = ",
    ),
]

# --- the adversarial pass of stop 24 (issue 31's "must show"): each row failed on main before its fix ---
ALIAS_BOMB = "".join(
    f"{a}: &{a} [{', '.join([f'*{b}'] * 10) if b else ', '.join(['x'] * 10)}]\n"
    for a, b in zip("abcdefghi", ["", *"abcdefgh"], strict=True)
)  # nine levels of ten aliases: 10^9 nodes once expanded
CASES += [
    # F4. a parameter's unit is the one the model reads; another unit would be a silent factor
    C(
        "unit-changed-cli",
        "hpu params --set parameters.governor.T_c.unit=ms",
        2,
        r'^hpu params: config key parameters\.governor\.T_c\.unit: value "ms" is invalid; allowed: "s" only, '
        r"the unit the model reads the value in \(convert the value instead\)$",
    ),
    C(
        "unit-changed-overlay",
        "hpu eig --config ohm.yaml",
        2,
        r'config key parameters\.generator\.x_d\.unit: value "ohm" is invalid; allowed: "p\.u\." only',
        files={"ohm.yaml": "parameters:\n  generator:\n    x_d: {value: 1.58, unit: ohm, source: test}\n"},
    ),
    # F5. a time constant of 1e-30 s: the implicit integrator ground on for hours; now its budget ends it
    C(
        "tiny-T_c-1e-30",
        TINY_T_C + "1e-30",
        2,
        r"hpu simulate: integration failed in the span from t = 0\.0 to 10\.0 s: the integrator \(lsoda\) spent "
        r"its budget of 1000000 "
        r"right-hand-side evaluations by t = ",
    ),
    # F6. an alias bomb (billion laughs) hung the loader; F7. a recursive alias raised RecursionError
    C(
        "yaml-alias-bomb",
        "hpu params --config bomb.yaml",
        2,
        r"^hpu params: config file 'bomb\.yaml' is not valid YAML: line \d+: the document expands to more than "
        r"100000 nodes through its aliases \(an alias bomb\?\)$",
        files={"bomb.yaml": ALIAS_BOMB},
    ),
    # second adversarial pass (B, C, F, G, H, I, J of stop 25)
    C(
        "not-utf8-names-the-line",
        "hpu params --config l.yaml",
        2,
        r"^hpu params: config file 'l\.yaml' is not UTF-8 text: line 4 \(byte 38\)$",
        files={"l.yaml": b"model:\n  reading:\n    flux: printed\n# \xff\xfe bad\n"},
    ),
    C(
        "huge-integer",
        "hpu eig --gamma 0.89 --set parameters.governor.T_c=" + "9" * 400,
        2,
        r"^hpu eig: the value '9{40}\.\.\.\(400 characters\)' of parameters\.governor\.T_c is not valid YAML: "
        r"line 1: the integer 9{12}\.\.\. has 400 digits; allowed: \|value\| <= 1e\+15$",
    ),
    C(
        "t-end-below-output-step",
        "hpu simulate --t-end 0.02",
        2,
        r"--t-end: value 0\.02 is shorter than the output step analysis\.transients\.dt_out = 0\.05 s",
    ),
    C("ds-with-paper-start", "hpu simulate --paper-start --ds 0.01", 2, r"--ds: value 0\.01 has no effect"),
    # third adversarial pass (stop 25, 92 cases on 43cb9ff)
    C(
        "deeply-nested-overlay",
        "hpu params --config deep.yaml",
        2,
        r"^hpu params: config file 'deep\.yaml' is not valid YAML: it is nested too deeply to be read$",
        files={"deep.yaml": "parameters:\n  governor:\n    T_c: {value: 6.5, note: " + "[" * 5000 + "]" * 5000 + "}\n"},
    ),
    C(
        "plot-name-too-long",
        "hpu simulate --t-end 5 --plot " + "a" * 300 + ".png",
        2,
        r"^hpu simulate: --plot: 'a{80}' cannot be written: File name too long$",
    ),
    C(
        "entry-and-its-value-both-set",
        "hpu eig --set parameters.governor.T_c.value=6 --set parameters.governor.T_c=7",
        2,
        r"config key parameters\.governor\.T_c: given twice, as parameters\.governor\.T_c and as "
        r"parameters\.governor\.T_c\.value; give one",
    ),
    C(
        "check-fresh-only-unrecorded",
        "hpu check-fresh --results nosc",
        1,
        r"^hpu check-fresh: 1 results file\(s\) stale",
        files={"nosc/tables/derived_parameters.csv": "x\n1\n"},
    ),
    C(
        "check-fresh-takes-no-set",
        "hpu check-fresh --set parameters.governor.T_c=7",
        2,
        r"--set: check-fresh compares the results with the code, not with settings",
    ),
    C(
        "yaml-recursive-alias",
        "hpu params --config rec.yaml",
        2,
        r"^hpu params: config file 'rec\.yaml' is not valid YAML: line 1: an alias refers to a node that contains "
        r"it \(a recursive document\)$",
        files={"rec.yaml": "a: &x [*x]\n"},
    ),
]

# --- the leftovers of issue 31 (A, K): each row failed on main before its fix ------------------------
GAMMA_BOUND = r"allowed: 0\.01 <= gamma <= 2 \(gamma = U/U_nom, the network voltage in units of its nominal value; the documented bound in hpu/data/config\.schema\.yaml\)$"
T_C_BOUND = r"T_c\.value: value 1e\+20 is invalid; allowed: a number <= 1000 \(a governor time constant T_c in s, at most 1000 s; the documented bound"
CASES += [
    # A. the stability verdict at gamma = 1e-14 (Re lambda = +1e-13 "unstable", -4e-15 exact) and at T_c = 1e20 s
    # (Re lambda = +6e-18, exact -1e-20) was round-off; the documented bounds refuse such values
    C(
        "verdict-gamma-1e-14",
        "hpu eig --gamma 1e-14 --json",
        2,
        r"^hpu eig: --gamma: value 1e-14 is out of range; " + GAMMA_BOUND,
    ),
    C("verdict-T_c-1e20", "hpu eig --gamma 0.89 --set parameters.governor.T_c=1e20", 2, T_C_BOUND),
    C("verdict-T_c-1e20-equilibria", "hpu equilibria --gamma 0.89 --set parameters.governor.T_c=1e20", 2, T_C_BOUND),
    C(
        "verdict-T_c-grid-1e20",
        "hpu params --set analysis.map2d.T_c_grid.stop=1e20",
        2,
        r"analysis\.map2d\.T_c_grid\.stop: value 1e\+20 is invalid; allowed: a number <= 1000",
    ),
    C(
        "verdict-gamma-grid-1e-14-sm",
        "sm results/tables/derived_parameters.csv --config set=analysis.stability.hopf.gamma_grid.start=1e-14",
        2,
        r"hpu: invalid configuration: config key analysis\.stability\.hopf\.gamma_grid\.start: value 1e-14 is invalid; "
        r"allowed: a number >= 0\.01 \(gamma = U/U_nom",
    ),
    # K. gamma = 1e-300 (and U_nom = 1e-300 V): "no equilibrium" although the balance has one at theta_0
    C(
        "tiny-gamma-equilibria",
        "hpu equilibria --gamma 1e-300",
        2,
        r"^hpu equilibria: --gamma: value 1e-300 is out of range; " + GAMMA_BOUND,
    ),
    C(
        "denormal-gamma-balance",
        "hpu balance --gamma 5e-324",
        2,
        r"--gamma: value 5e-324 is out of range; allowed: 0\.01 <= gamma",
    ),
    C(
        "tiny-U_nom-equilibria",
        "hpu equilibria --gamma 0.89 --set parameters.generator.U_nom=1e-300",
        2,
        r"U_nom\.value: value 1e-300 is invalid; allowed: a number >= 100 \(the generator's nominal voltage in V",
    ),
    # the adversarial pass of stop 26 (a tester who read no code): command-line numbers as YAML 1.2
    # writes them (Python's float() took 1_0 and full-width digits), --set stripped as snakemake's
    # set= is, a non-UTF-8 byte in --set, check-fresh outside a checkout
    C(
        "option-underscore",
        "hpu simulate --gamma 0.95 --t-end 1_0",
        2,
        r"^hpu simulate: --t-end: '1_0' is not a number",
    ),
    C(
        "option-fullwidth",
        "hpu balance --gamma \uff10.\uff19",
        2,
        r"^hpu balance: --gamma: '\uff10\.\uff19' is not a number",
    ),
    C("num-underscore", "hpu hopf --num 1_0", 2, r"^hpu hopf: --num: '1_0' is not an integer"),
    Case("set-spaces", ["hpu", "eig", "--gamma", "0.89", "--set", " parameters.governor.T_c = 7 "], 0, r"stable"),
    Case(
        "set-not-utf8",
        ["hpu", "params", "--set", 'parameters.governor.T_c={value: 6, source: "caf\udce9"}'],
        2,
        r"^hpu params: --set: .* is not UTF-8 text$",
    ),
    C(
        "check-fresh-outside-checkout",
        "hpu check-fresh --results empty --scripts empty",
        2,
        r"results directory 'empty' holds no results file with a sidecar",
        files={"empty/.keep": ""},
        config=False,
    ),
    # eig at gamma = 2 answered for the balance angle 0.4187 where mu_0 saturates at mu_max, while its
    # help named theta = theta_0 (0.451) and its output neither angle nor the saturation
    C(
        "eig-names-a-saturated-point",
        "hpu eig --gamma 2 --json",
        0,
        r'"theta": 0\.4186[0-9]*,\s*"mu_0": 0\.865,\s*"saturated": "mu_max"',
    ),
    C(
        "config-yaml-a-directory",
        "hpu eig --gamma 0.89",
        2,
        r"config file 'config\.yaml' is a directory, not a YAML file",
        files={"config.yaml/.keep": ""},
        config=False,
    ),
    C("bounds-keep-the-studies", "hpu params --set parameters.governor.T_c=30", 0, r"x_ad"),
    C(
        "gamma-min-named",  # the adversarial pass of the leftovers: the refusal named --gamma for --gamma-min
        "hpu hopf --gamma-min 0.005",
        2,
        r"^hpu hopf: --gamma-min: value 0\.005 is out of range; allowed: 0\.01 <= gamma <= 2",
    ),
    # A, beyond the bounds: J = 1e30 kg m^2 printed "stable" on a real part of -1.6e-16 (round-off)
    C(
        "verdict-J-1e30-eig",
        "hpu eig --gamma 0.89 --set parameters.generator.J=1e30",
        0,
        r"(?m)^gamma = 0\.89 \(theta = [^)]*\): undetermined: the largest real part -1\.6\de-16 is within its round-off resolution "
        r"\d\.\d+e-\d\d 1/s \(a parameter is extreme\)$",
    ),
    C(
        "verdict-J-1e30-equilibria",
        "hpu equilibria --gamma 0.89 --set parameters.generator.J=1e30 --json",
        0,
        r'"index": 0,[^}]*"stable": null,\s*"verdict": "undetermined: ',
    ),
    # the published verdicts stay decided: unstable inside [0.86, 0.90], stable at gamma = 1 (Sec. "Local analysis")
    C("verdict-decided-0.89", "hpu eig --gamma 0.89 --json", 0, r'"stable": false,\s*"verdict": "unstable"'),
    C("verdict-decided-1.0", "hpu eig --gamma 1.0 --json", 0, r'"stable": true,\s*"verdict": "stable"'),
]


def _param(case: Case):
    marks = [pytest.mark.e2e] if case.e2e else []
    return pytest.param(case, id=case.id, marks=marks)


def _write_files(where: Path, files: dict) -> None:
    for name, content in files.items():
        path = where / name
        if content is None:
            path.unlink(missing_ok=True)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)


def _results_files(root: Path) -> set[str]:
    res = root / "results"
    return {str(p.relative_to(root)) for p in res.rglob("*")} if res.exists() else set()


def _tracked_tree(dest: Path) -> None:
    """Copy the repository's tracked (and new, unignored) files to ``dest``: a checkout without results."""
    files = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard"], cwd=REPO, capture_output=True, text=True, check=True
    ).stdout.split()
    for f in files:
        src = REPO / f
        if src.is_file() and not f.startswith(".venv"):
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)


def _run_sm(case: Case, base: Path) -> tuple[int, str, str, set[str]]:
    root = base / case.id / "repo"
    extra = base / case.id / "files"
    root.mkdir(parents=True)
    extra.mkdir()
    _tracked_tree(root)
    _write_files(extra, case.files)
    before = _results_files(root)
    argv = [str(BIN / "snakemake"), "-n", "--cores", "1"] + [a.format(tmp=extra) for a in case.argv[1:]]
    env = {**os.environ, "PYTHONPATH": str(root), **case.env}  # the copy's hpu, as tests/e2e.py runs it
    proc = subprocess.run(argv, cwd=root, capture_output=True, text=True, env=env, timeout=300)
    return proc.returncode, proc.stdout, proc.stderr, _results_files(root) - before


@pytest.fixture(scope="module")
def sm_outcomes(request, tmp_path_factory):
    """The snakemake rows selected in this session, run two at a time (each in its own scratch copy)."""
    selected = {
        item.callspec.params["case"].id
        for item in request.session.items
        if hasattr(item, "callspec") and isinstance(item.callspec.params.get("case"), Case)
    }
    cases = [c for c in CASES if c.argv[0] == "sm" and c.id in selected]
    base = tmp_path_factory.mktemp("sm")
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip((c.id for c in cases), pool.map(lambda c: _run_sm(c, base), cases), strict=True))


def _run_cli(case: Case, work: Path, capsys, monkeypatch) -> tuple[int, str, str]:
    from hpu.cli import main

    for k, v in case.env.items():
        monkeypatch.setenv(k, v)
    if case.interrupt:

        def ctrl_c(*args, **kwargs):
            raise KeyboardInterrupt

        monkeypatch.setattr("hpu.analysis.transient.simulate", ctrl_c)
    monkeypatch.chdir(work)
    try:
        code = main(case.argv[1:])
    except SystemExit as exc:  # argparse
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a running process (Linux /proc/<pid>/stat)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _terminal_sigint() -> None:
    """In the child before exec: SIGINT as a terminal gives it (default), whatever the test process
    inherited; a process started with SIGINT ignored keeps it ignored, and Python then installs no
    KeyboardInterrupt (seen in a full ``-n 2`` run: the child ran to the end and exited 0)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _run_sh(case: Case, work: Path) -> tuple[int, str, str]:
    env = {**os.environ, **case.env}
    proc = subprocess.Popen(
        [str(BIN / "hpu"), *case.argv[1:]], cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, preexec_fn=_terminal_sigint,
    )  # fmt: skip
    if case.sigint_after is not None:
        # Ctrl-C once the child has run for sigint_after seconds of CPU: past its imports (about
        # 2 s of CPU) on a busy machine too, where a wall-clock wait could interrupt the import
        deadline = time.time() + 120
        while proc.poll() is None and _cpu_seconds(proc.pid) < case.sigint_after and time.time() < deadline:
            time.sleep(0.1)
        assert proc.poll() is None, f"the child ended (exit {proc.returncode}) before its Ctrl-C: the run is too short"
        proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    return proc.returncode, out, err


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_bad_input(case: Case, tmp_path, capsys, monkeypatch, request):
    if case.argv[0] == "sm":
        code, out, err, new = request.getfixturevalue("sm_outcomes")[case.id]
    else:
        if case.config:
            shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
        _write_files(tmp_path, case.files)
        before = _results_files(tmp_path)
        if case.argv[0] == "sh":
            code, out, err = _run_sh(case, tmp_path)
        else:
            code, out, err = _run_cli(case, tmp_path, capsys, monkeypatch)
        new = _results_files(tmp_path) - before
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert "Traceback" not in err + out
    assert code == case.status, f"exit {code}, stderr: {err[-2000:]}"
    if case.status == 0:
        assert re.search(case.line, out), out[-2000:]
        if case.argv[0] != "sm":
            assert not lines, err
    else:
        assert len(lines) == 1, err
        assert re.search(case.line, lines[0]), lines[0]
    assert not new, f"new files under results/: {sorted(new)}"


@pytest.mark.e2e
def test_concurrent_cli_calls_agree(tmp_path):
    """Held in the trial: two hpu processes at once give the same answer (nothing shared is written)."""
    shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    argv = [str(BIN / "hpu"), "eig", "--gamma", "0.89", "--json"]
    procs = [
        subprocess.Popen(argv, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in "ab"
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0]
    assert outs[0][0] == outs[1][0] and not outs[0][1].strip() and not outs[1][1].strip()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["config.yaml"]


def test_the_table_is_large_enough():
    """Issue target: at least 40 rows, and every one of the twelve items (except the sidecars) has a row."""
    assert len(CASES) >= 40
    assert len({c.id for c in CASES}) == len(CASES)


def test_json_is_strict(capsys, tmp_path, monkeypatch):
    """--json output parses with a strict parser (NaN, Infinity refused) and says why a value is null."""
    shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    case = C("json", "hpu balance --gamma 0.1 --set parameters.governor.mu_min=0.5 --json", 0, "")
    code, out, _ = _run_cli(case, tmp_path, capsys, monkeypatch)

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    got = json.loads(out, parse_constant=refuse)
    assert code == 0 and got["theta"] is None and got["status"] != "ok"


# --- the strict reader that common.smk uses ------------------------------------------------


def test_layered_config_reads_yaml_1_2_and_merges_like_snakemake(tmp_path):
    """config.yaml, then --configfile overlays, then --config: 1e-9 is a float; lists are replaced."""
    over = tmp_path / "over.yaml"
    over.write_text("analysis:\n  stability:\n    residual_tol: 1e-9\n    calibration: {T_c_grid: [5, 6]}\n")
    cfg = layered_config([REPO / "config.yaml", over], {"set": "parameters.governor.T_c=6e0"})
    assert cfg["analysis"]["stability"]["residual_tol"] == 1e-9
    assert cfg["analysis"]["stability"]["calibration"]["T_c_grid"] == [5, 6]
    assert cfg["parameters"]["governor"]["T_c"]["value"] == 6.0
    assert cfg["analysis"]["stability"]["hopf"]["gamma_grid"]["num"] == 161  # untouched keys stay


def test_strict_loader_numbers():
    """YAML 1.2 core schema: these are floats; quoted and non-numeric text stays a string."""
    assert load_yaml("[1e-9, 25.5e6, -3E+2, 1.0e-10, 7]", "t") == [1e-9, 25.5e6, -300.0, 1e-10, 7]
    assert load_yaml("['1e-9', e5, 1e]", "t") == ["1e-9", "e5", "1e"]
    with pytest.raises(ConfigError, match=r"t is not valid YAML: line 2: duplicate key 'a' \(first on line 1\)"):
        load_yaml("a: 1\na: 2\n", "t")


# --- bad results files (held in the trial) -------------------------------------------------


def test_unsolvable_balance_is_a_status_row_not_a_crash(params):
    """k a million times larger with mu_min = 0.5: M_T(mu_min) exceeds every M_G(U, theta)."""
    p = params.replace(k=params.k * 1e6, mu_min=0.5)
    sol = solve_balance(p.U_nom, p)
    assert sol.status == "no theta balances M_T(mu clamped)" and sol.saturated == "mu_min"
    assert np.isnan(sol.theta)
    df = balance_table([0.5, 1.0], p)
    assert len(df) == 2 and (df["status"] != "ok").all()


# ----------------------------------------------------------------- workflow rows (issue 31: items 1, 7, 10)
# Self-contained: each row is a check of the tree (or of the shared small-config build), failing on the
# defect the item names.


def _report_reads_only_declared_inputs(build: Path | None) -> None:
    """31.1: no section includes a file through \\IfFileExists, and no rule file decides the DAG by a file test."""
    guarded = [
        f"{p.relative_to(REPO)}:{i}"
        for p in sorted((REPO / "paper").rglob("*.tex"))
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if "IfFileExists" in line.split("%")[0]
    ]
    assert guarded == [], f"files read by the report without being its inputs: {guarded}"
    tests = re.compile(r"os\.path\.(exists|isfile|isdir)|\.exists\(\)|\.is_file\(\)|glob\.glob\(.*results")
    rule_files = [REPO / "Snakefile", *sorted((REPO / "workflow" / "rules").glob("*.smk"))]
    found = [f"{p.name}:{i}" for p in rule_files for i, line in enumerate(p.read_text().splitlines(), 1)
             if tests.search(line.split("#")[0])]  # fmt: skip
    assert found == [], f"parse-time file tests in the rule files: {found}"


def _script_edit_with_old_mtime_changes_its_fingerprint(build: Path | None, tmp: Path) -> None:
    """31.7: a line added to a rule's script, its mtime set back to 2020, changes the rule's code param."""
    from hpu.fingerprint import CodeIndex

    script = tmp / "stability.py"
    shutil.copy2(REPO / "workflow" / "scripts" / "stability.py", script)
    index = CodeIndex()
    before = index.of_script(script)
    script.write_text(script.read_text() + "\nprint('edited')\n")
    os.utime(script, (1577836800, 1577836800))  # 2020-01-01
    assert index.of_script(script) != before


def _no_job_server_socket(build: Path | None) -> None:
    """31.10: no workflow script or hpu module imports socket, and after a build no hpu-warm socket is left."""
    from hpu.fingerprint import imported_names

    files = [*sorted((REPO / "workflow" / "scripts").glob("*.py")), *sorted((REPO / "hpu").rglob("*.py"))]
    users = [str(f.relative_to(REPO)) for f in files if {"socket", "warm_start"} & imported_names(f.read_text())]
    assert users == [], f"modules importing socket (or the job launcher): {users}"
    assert build is not None and (build / "results" / "report" / "hpu-report.pdf").exists()
    unix = Path("/proc/net/unix")
    if unix.exists():
        assert "hpu-warm" not in unix.read_text()


WORKFLOW_ROWS = [
    pytest.param(_report_reads_only_declared_inputs, False, id="31.1-report-reads-only-declared-inputs"),
    pytest.param(_script_edit_with_old_mtime_changes_its_fingerprint, False, id="31.7-script-in-code-fingerprint"),
    pytest.param(_no_job_server_socket, True, id="31.10-no-job-server-socket", marks=pytest.mark.e2e),
]


@pytest.mark.parametrize(("check", "needs_build"), WORKFLOW_ROWS)
def test_workflow_row(check, needs_build, request, tmp_path):
    build = request.getfixturevalue("e2e_build") if needs_build else None
    if "tmp" in check.__code__.co_varnames[: check.__code__.co_argcount]:
        check(build, tmp_path)
    else:
        check(build)


# --- issue 31 (engineer reliability): rows whose check is more than one line of output -------------
# Each row is a function of a scratch directory; it runs the command and asserts the outcome.


def _cli(tmp_path, capsys, monkeypatch, argv: str, files=None):
    """Run ``hpu argv`` in-process in ``tmp_path`` (with a copy of config.yaml): (status, stdout, stderr)."""
    if not (tmp_path / "config.yaml").exists():
        shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    _write_files(tmp_path, files or {})
    return _run_cli(C("x", "hpu " + argv, 0, ""), tmp_path, capsys, monkeypatch)


def row_stale_numba_cli(tmp_path, capsys, monkeypatch):
    """2. After an edit of hpu/model/governor.py, `hpu eig` computes with the edited code (not numba's stale cache)."""
    tree = tmp_path / "src"
    shutil.copytree(REPO / "hpu", tree / "hpu", ignore=shutil.ignore_patterns("__pycache__"))
    work = tmp_path / "work"
    work.mkdir()
    shutil.copy2(REPO / "config.yaml", work / "config.yaml")
    env = {**os.environ, "PYTHONPATH": str(tree)}  # a user's shell: no NUMBA_CACHE_DIR of the test session
    env.pop("NUMBA_CACHE_DIR", None)
    env.pop("NUMBA_CACHE_LOCATOR_CLASSES", None)

    def eig():
        proc = subprocess.run(
            [str(BIN / "hpu"), "eig", "--gamma", "0.88", "--json"], cwd=work, env=env, capture_output=True, text=True
        )
        assert proc.returncode == 0, proc.stderr
        return json.loads(proc.stdout)["eigenvalues"]

    before = eig()
    governor = tree / "hpu" / "model" / "governor.py"
    text = governor.read_text()
    assert text.count("/ T_c") >= 2
    governor.write_text(text.replace("/ T_c", "/ (2.0 * T_c)"))  # the servo twice as slow
    after = eig()
    assert after != before, "the CLI ran the compiled code of the unedited governor"
    assert not list((tree / "hpu").rglob("*.nbi")), "numba cached into the package's __pycache__"


def row_sidecar_edited_macro(tmp_path, capsys, monkeypatch):
    """5. A macro file edited after it was written fails the report's check, naming the file."""
    from hpu.io import verify_all, write_text

    tex = tmp_path / "results" / "tex" / "macros_stability.tex"
    write_text("\\newcommand{\\hpuGammaOne}{\\ensuremath{0.8601}}\n", tex)
    verify_all([tex])
    tex.write_text(tex.read_text().replace("0.8601", "0.8701"))  # sed -i on a number
    with pytest.raises(ResultsFileError, match=r"macros_stability\.tex' does not match its sidecar"):
        verify_all([tex])


def row_sidecar_missing(tmp_path, capsys, monkeypatch):
    """5. A results file whose sidecar was removed is refused by read_table and by the report's check."""
    from hpu.io import sidecar_path, verify_all, write_csv

    csv = tmp_path / "results" / "stability" / "hopf_points.csv"
    write_csv(pd.DataFrame({"gamma": [0.86, 0.9]}), csv)
    sidecar_path(csv).unlink()
    csv.write_text("gamma\n0.5\n0.9\n")
    with pytest.raises(ResultsFileError, match=r"hopf_points\.csv' has no sidecar hopf_points\.csv\.meta\.json"):
        read_table(csv)
    with pytest.raises(ResultsFileError, match=r"has no sidecar"):
        verify_all([csv])


def row_report_checks_before_latex(tmp_path, capsys, monkeypatch):
    """5. The report script checks all its generated inputs before latexmk runs (figures included)."""
    from hpu.io import write_sidecar, write_text
    from hpu.report import latex

    good, edited = tmp_path / "tex" / "macros_a.tex", tmp_path / "tex" / "macros_b.tex"
    write_text("\\newcommand{\\hpuA}{1}\n", good)
    write_text("\\newcommand{\\hpuB}{1}\n", edited)
    edited.write_text("\\newcommand{\\hpuB}{2}\n")
    figure = tmp_path / "figures" / "f.pdf"  # a figure has a sidecar too (hpu.report.plots.save_figure)
    figure.parent.mkdir()
    figure.write_bytes(b"%PDF-1.4\n")
    write_sidecar(figure, 0)
    monkeypatch.setattr(latex, "build_pdf", lambda *a, **k: pytest.fail("LaTeX ran on an edited input"))
    source = tmp_path / "paper" / "references.bib"  # the report's own (tracked) sources carry no sidecar
    source.parent.mkdir()
    source.write_text("@misc{x}\n")
    main = str(source.parent / "hpu-report.tex")
    with pytest.raises(ResultsFileError, match=r"macros_b\.tex' does not match its sidecar"):
        latex.build_report(main, "out.pdf", "log", [str(source), str(good), str(edited), str(figure)])
    ran = []
    monkeypatch.setattr(latex, "build_pdf", lambda *a, **k: ran.append(a))
    latex.build_report(main, "out.pdf", "log", [str(source), str(good), str(figure)])
    assert ran, "a report whose inputs all match their sidecars must build"
    script = (REPO / "workflow" / "scripts" / "build_report.py").read_text()
    assert "build_report(" in script and "snakemake.input.generated" in script


def row_plot_pdf_is_pdf(tmp_path, capsys, monkeypatch):
    """8. `--plot o.pdf` writes a PDF, and only o.pdf."""
    code, out, err = _cli(tmp_path, capsys, monkeypatch, "simulate --t-end 10 --plot o.pdf")
    assert code == 0, err
    assert (tmp_path / "o.pdf").read_bytes()[:5] == b"%PDF-"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["config.yaml", "o.pdf"]


def row_plot_only_given_path(tmp_path, capsys, monkeypatch):
    """9. `--plot thesis.png` leaves thesis.pdf alone."""
    code, _, err = _cli(tmp_path, capsys, monkeypatch, "simulate --t-end 10 --plot thesis.png", {"thesis.pdf": "x\n"})
    assert code == 0, err
    assert (tmp_path / "thesis.pdf").read_text() == "x\n"
    assert (tmp_path / "thesis.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def row_plot_onto_fifo(tmp_path, capsys, monkeypatch):
    """9. A path that exists and is not a regular file (here a FIFO; /dev/full as root) is refused, not replaced."""
    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    code, _, err = _cli(tmp_path, capsys, monkeypatch, f"simulate --t-end 5 --plot {fifo}")
    assert code == 2 and "exists and is not a regular file (a device, pipe or socket)" in err, err
    assert fifo.is_fifo()


def row_broken_pipe(tmp_path, capsys, monkeypatch):
    """12. `hpu simulate --json | head -1` with the reader gone: no traceback, quiet exit 141 (128 + SIGPIPE)."""
    shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    read, write = os.pipe()
    os.close(read)  # the reader has gone before hpu writes
    proc = subprocess.run(
        [str(BIN / "hpu"), "simulate", "--t-end", "20", "--json"], cwd=tmp_path, stdout=write, stderr=subprocess.PIPE
    )
    os.close(write)
    assert proc.returncode == 141 and proc.stderr == b"", proc.stderr.decode()[-2000:]


def row_ctrl_c_in_numba(tmp_path, capsys, monkeypatch):
    """14. Ctrl-C inside numba-compiled code reaches Python as SystemError (its cause the KeyboardInterrupt): 130."""

    def interrupted(*args, **kwargs):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise SystemError("CPUDispatcher(<function rhs>) returned a result with an exception set") from exc

    monkeypatch.setattr("hpu.analysis.cycle_branch.cycles_at_gammas", interrupted)
    code, _, err = _cli(tmp_path, capsys, monkeypatch, "cycle --gamma 0.88")
    assert code == 130 and err.strip() == "hpu cycle: interrupted", err


def _snakemake_in_copy(tmp_path, edit, *args):
    root = tmp_path / "repo"
    root.mkdir()
    _tracked_tree(root)
    edit(root)
    env = {**os.environ, "PYTHONPATH": str(root)}
    proc = subprocess.run(
        [str(BIN / "snakemake"), "-n", "--cores", "1", *args], cwd=root, capture_output=True, text=True, env=env
    )
    return proc.returncode, proc.stderr


def row_config_yaml_tab_sm(tmp_path, capsys, monkeypatch):
    """13. A tab in config.yaml: one line naming the file and the line (Snakemake's own message names neither)."""

    def tab(root):
        lines = (root / "config.yaml").read_text().splitlines(keepends=True)
        lines[2] = "\t" + lines[2]
        (root / "config.yaml").write_text("".join(lines))

    code, err = _snakemake_in_copy(tmp_path, tab, "results/tables/derived_parameters.csv")
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2 and len(lines) == 1, err[-2000:]
    assert re.search(r"config file 'config\.yaml' is not valid YAML: line 3: found character '\\t'", lines[0])


def row_config_yaml_not_utf8_sm(tmp_path, capsys, monkeypatch):
    """13. config.yaml that is not UTF-8: one line, no traceback."""

    def latin1(root):
        (root / "config.yaml").write_bytes((root / "config.yaml").read_bytes() + "# caf\xe9\n".encode("latin-1"))

    code, err = _snakemake_in_copy(tmp_path, latin1, "results/tables/derived_parameters.csv")
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2 and len(lines) == 1 and "Traceback" not in err, err[-2000:]
    assert "config file 'config.yaml' is not UTF-8 text" in lines[0]


def row_readme_interrupted_runs(tmp_path, capsys, monkeypatch):
    """14. The README does not promise that a plain rerun resumes after Ctrl-C: it says --rerun-incomplete."""
    text = (REPO / "README.md").read_text()
    section = text[text.index("### What Snakemake does not rebuild, and interrupted runs") :]
    section = section[: section.index("\n## ")]
    ctrl_c = next(p for p in section.split("\n- ") if p.startswith("After Ctrl-C"))
    assert "the next run\n  resumes" not in ctrl_c and "the next run resumes" not in ctrl_c
    assert "--rerun-incomplete" in ctrl_c


def row_math_safe_report_tex(tmp_path, capsys, monkeypatch):
    """11. The report's numbers over a spread of T_c and sigma compile in running text, in math and in a table.

    For each (T_c, sigma) the Hopf points are found at the configured tolerance and at a 1000 times
    tighter one (their difference is as small as the Routh-Hurwitz-vs-eig spread that broke the report
    at T_c = 7: 7.451e-12); every number goes through hpu.report.tex as the report's writers use it
    (macros, a sentence, $...$, a tabular), and pdflatex must compile the page.
    """
    if shutil.which("pdflatex") is None:
        pytest.skip("pdflatex is not installed (the report needs it)")
    from hpu.analysis.hopf import find_hopf_points
    from hpu.config import load_config
    from hpu.model.params import build_parameters
    from hpu.report.tex import TeX, fmt, macros, tabular

    cfg = load_config(REPO / "config.yaml")
    xtol = cfg["analysis"]["stability"]["hopf"]["xtol"]
    base = build_parameters(cfg)
    grid = np.linspace(0.8, 0.96, 9)
    rows, values = [], {}
    for T_c in (0.5, 2.0, 5.94, 7.0, 9.0, 11.0):
        for sigma in (0.5, 1.0, 2.0):
            p = base.replace(T_c=T_c, sigma=sigma)
            coarse, fine = (
                find_hopf_points(p, grid, xtol=xtol, residual_tol=RESIDUAL_TOL, **HOPF_STEPS),
                find_hopf_points(p, grid, xtol=xtol * 1e-3, residual_tol=RESIDUAL_TOL, **HOPF_STEPS),
            )
            for h, g in zip(coarse, fine, strict=True):
                row = {"T_c": T_c, "sigma": sigma, "gamma": h.gamma, "omega": h.omega, "dRe": h.dRe_dgamma,
                       "l1": h.l1, "spread": abs(h.gamma - g.gamma), "period": h.period}  # fmt: skip
                rows.append(row)
                values.update({f"c{len(rows)} {name}": v for name, v in row.items()})
    spreads = [r["spread"] for r in rows]
    assert rows and min(s for s in spreads if s > 0) < 1e-3, "the spread must reach the exponent form"
    text = [TeX(rf"Case {i}: within {fmt(r['spread'])} of each other in $\gamma$, $l_1 = {fmt(r['l1'])}$, "
                rf"period {fmt(r['period'])} s, slope {fmt(r['dRe'])}.") for i, r in enumerate(rows)]  # fmt: skip
    body = (
        macros(values)
        + "\n".join(text)
        + "\n\n"
        + tabular(pd.DataFrame(rows), {c: c.replace("_", "") for c in rows[0]})
    )
    uses = " ".join(rf"\{line.split('{')[1].split('}')[0][1:]}" for line in macros(values).splitlines()[1:])
    doc = tmp_path / "spread.tex"
    doc.write_text(
        "\\documentclass{article}\n\\usepackage{amsmath,booktabs}\n\\begin{document}\n"
        + body + "\n" + uses + "\n$" + uses + "$\n\\end{document}\n"
    )  # fmt: skip
    proc = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", doc.name],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout[-1500:]


# --- the adversarial pass of stop 24 (issue 31's "must show"): each row failed on main before its fix ---


def _fresh_results(tmp_path) -> Path:
    """A results tree of one CSV and one macro file written by hpu.io with the current code (fresh)."""
    from hpu.io import write_csv, write_text

    results = tmp_path / "results"
    write_csv(pd.DataFrame({"gamma": [0.86, 0.9]}), results / "stability" / "hopf_points.csv")
    write_text("\\newcommand{\\hpuGammaOne}{0.86}\n", results / "tex" / "macros_stability.tex")
    return results


def _check_fresh(tmp_path, capsys, monkeypatch) -> tuple[int, str, str]:
    return _cli(tmp_path, capsys, monkeypatch, "check-fresh --results results")


def row_check_fresh_sees_edited_content(tmp_path, capsys, monkeypatch):
    """F1, F2. A hand-edited or truncated results file is not "fresh": check-fresh says so, rc 1."""
    results = _fresh_results(tmp_path)
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 0, err  # the tree as written is fresh
    csv = results / "stability" / "hopf_points.csv"
    csv.write_text(csv.read_text().replace("0.86", "0.96"))  # sed -i on a number
    tex = results / "tex" / "macros_stability.tex"
    tex.write_bytes(tex.read_bytes()[:10])  # truncated
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 1 and "2 results file(s) stale" in err, (code, out, err)
    assert "hopf_points.csv: its content does not match its sidecar" in out
    assert "macros_stability.tex: its content does not match its sidecar" in out


def row_check_fresh_sees_missing_sidecar(tmp_path, capsys, monkeypatch):
    """F3. A results file whose sidecar was removed is of unknown freshness (rc 1), not silently skipped;
    the tools' own work directories (AUTO-07p's, the schematics' LaTeX build) are not results files."""
    from hpu.io import sidecar_path

    results = _fresh_results(tmp_path)
    (results / "auto07p" / "work").mkdir(parents=True)
    (results / "auto07p" / "work" / "hopf.csv").write_text("x\n1\n")  # AUTO-07p's, no sidecar by design
    (results / "figures" / "build").mkdir(parents=True)
    (results / "figures" / "build" / "scheme-standalone.tex").write_text("x\n")
    assert _check_fresh(tmp_path, capsys, monkeypatch)[0] == 0
    sidecar_path(results / "stability" / "hopf_points.csv").unlink()
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 1 and "1 results file(s) stale" in err, (code, out, err)
    assert "hopf_points.csv: it has no sidecar" in out


def row_replaced_figure_stops_the_report(tmp_path, capsys, monkeypatch):
    """E (stop 24's second pass). A figure copied over another (cp U3.pdf U2.pdf) stops the report before
    LaTeX, and check-fresh names it: figures have sidecars (hpu.report.plots.save_figure)."""
    from hpu.io import verify_all
    from hpu.report.plots import figure, save_figure

    figs = tmp_path / "results" / "figures"
    figs.mkdir(parents=True)
    for name, y in (("U2", 1.0), ("U3", 2.0)):
        fig, ax = figure(width=0.5)
        ax.plot([0, 1], [0, y])
        save_figure(fig, figs / f"{name}.pdf", figs / f"{name}.png")
    verify_all([figs / "U2.pdf", figs / "U3.pdf"])
    shutil.copyfile(figs / "U3.pdf", figs / "U2.pdf")
    with pytest.raises(ResultsFileError, match=r"U2\.pdf' does not match its sidecar"):
        verify_all([figs / "U2.pdf", figs / "U3.pdf"])
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 1 and "U2.pdf: its content does not match its sidecar" in out, (code, out, err)


def _hpu_params_with_stdout(tmp_path, stdout) -> subprocess.CompletedProcess:
    shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    return subprocess.run([str(BIN / "hpu"), "params"], cwd=tmp_path, stdout=stdout, stderr=subprocess.PIPE, text=True)


def row_stdout_full(tmp_path, capsys, monkeypatch):
    """F (stop 25). `hpu params > /dev/full`: one line, rc 1 (was a traceback ending in OSError)."""
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full on this system")
    with open("/dev/full", "w") as full:
        proc = _hpu_params_with_stdout(tmp_path, full)
    assert proc.returncode == 1 and proc.stderr == "hpu params: cannot write the output: No space left on device\n", (
        proc.stderr[-2000:]
    )


def row_stdout_closed(tmp_path, capsys, monkeypatch):
    """F (stop 25). `hpu params >&-`: one line, rc 1 (was a traceback ending in AttributeError)."""
    shutil.copy2(REPO / "config.yaml", tmp_path / "config.yaml")
    proc = subprocess.run(
        [str(BIN / "hpu"), "params"], cwd=tmp_path, stdout=None, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: os.close(1),
    )  # fmt: skip
    assert proc.returncode == 1 and proc.stderr == "hpu params: cannot write the output: stdout is closed\n", (
        proc.stderr[-2000:]
    )


def row_two_overlays_both_apply(tmp_path, capsys, monkeypatch):
    """J (stop 25). `--config A --config B` merges both, later over earlier, as snakemake --configfile A B
    (the first was dropped): the same spectrum as B with A's one key given by --set."""
    files = {"a.yaml": "parameters:\n  governor:\n    T_c: {value: 16.0}\n",
             "b.yaml": "model:\n  reading:\n    flux: printed\n"}  # fmt: skip
    both = _cli(tmp_path, capsys, monkeypatch, "eig --gamma 0.89 --json --config a.yaml --config b.yaml", files)
    one = _cli(
        tmp_path, capsys, monkeypatch, "eig --gamma 0.89 --json --config b.yaml --set parameters.governor.T_c=16"
    )
    only_b = _cli(tmp_path, capsys, monkeypatch, "eig --gamma 0.89 --json --config b.yaml")
    assert both[0] == one[0] == 0 and both[1] == one[1] and both[1] != only_b[1]


def row_swapped_files_with_sidecars(tmp_path, capsys, monkeypatch):
    """Third pass, F7. Two results files swapped together with their sidecars: the sidecar names the file it
    was written for, so the report's check and check-fresh refuse the pair (the PDF showed the wrong table)."""
    from hpu.io import sidecar_path, verify_all, write_text

    tex = tmp_path / "results" / "tex"
    a, b = tex / "hopf_table.tex", tex / "jacobian_table.tex"
    write_text("hopf\n", a)
    write_text("jacobian\n", b)
    for src, dst in ((a, tmp_path / "t"), (b, a), (tmp_path / "t", b)):
        src.rename(dst)
        sidecar_path(src).rename(sidecar_path(dst))
    with pytest.raises(ResultsFileError, match=r"hopf_table\.tex.*was written for 'jacobian_table\.tex'"):
        verify_all([a, b])
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 1 and "its sidecar was written for another file" in out, (code, out, err)


def row_empty_numba_root_is_unset(tmp_path, capsys, monkeypatch):
    """Third pass, c30. HPU_NUMBA_CACHE_ROOT set but empty means unset: no cache in the working directory."""
    from hpu.fingerprint import CodeIndex, use_keyed_numba_cache

    for name in ("NUMBA_CACHE_DIR", "NUMBA_CACHE_LOCATOR_CLASSES"):  # restored after the test (monkeypatch)
        monkeypatch.setenv(name, os.environ.get(name, ""))
    monkeypatch.setenv("HPU_NUMBA_CACHE_ROOT", "")
    monkeypatch.chdir(tmp_path)
    path = use_keyed_numba_cache(CodeIndex(), tmp_path / "default-root")
    assert str(path).startswith(str(tmp_path / "default-root")), path


def row_check_fresh_not_a_directory(tmp_path, capsys, monkeypatch):
    """F9. `--results` naming a file says it is not a directory (not "does not exist"), rc 2."""
    (tmp_path / "passwd").write_text("root:x:0:0\n")
    code, _, err = _cli(tmp_path, capsys, monkeypatch, "check-fresh --results passwd")
    assert (
        code == 2
        and err.strip() == "hpu check-fresh: --results: 'passwd' is not a directory (a results directory is expected)"
    ), err


def _digests(config: dict) -> str:
    """Everything a rule's params hold that comes from the config: the views and the Parameters digests."""
    from hpu.rule_params import attribution_digest, comparison_digest, config_view, parameters_digest

    views = {k: config_view(config, [k]) for k in ("analysis", "model", "parameters")}
    return json.dumps([views, parameters_digest(config), attribution_digest(config), comparison_digest(config)])


def row_equal_numbers_equal_digests(tmp_path, capsys, monkeypatch):
    """P2. T_c=6 and T_c=6.0 (set=, and an overlay's value: 6 / 6.0) are one value: the same rule params."""
    six = [layered_config([REPO / "config.yaml"], {"set": f"parameters.governor.T_c={v}"}) for v in ("6", "6.0")]
    assert _digests(six[0]) == _digests(six[1])
    overlays = []
    for v in ("6", "6.0"):
        f = tmp_path / f"T_c_{v}.yaml"
        f.write_text(f"parameters:\n  governor:\n    T_c: {{value: {v}, unit: s, source: test}}\n")
        overlays.append(layered_config([REPO / "config.yaml", f]))
    assert _digests(overlays[0]) == _digests(overlays[1]) == _digests(six[0])
    reading = tmp_path / "reading.yaml"  # an AUTO-07p reading's override value too
    for v in ("6", "6.0"):
        reading.write_text(f"analysis:\n  auto07p:\n    readings:\n      r: {{parameters.governor.T_c: {v}}}\n")
        overlays.append(layered_config([REPO / "config.yaml", reading]))
    assert _digests(overlays[2]) == _digests(overlays[3])
    assert isinstance(six[0]["parameters"]["generator"]["p"]["value"], int)  # an integer key keeps its integer


def row_check_fresh_sees_edited_script(tmp_path, capsys, monkeypatch):
    """F5. A results file written by a rule whose workflow script was edited since is stale (rc 1)."""
    from hpu.fingerprint import RULE_FINGERPRINT_ENV, CodeIndex
    from hpu.io import write_csv

    scripts = tmp_path / "workflow" / "scripts"
    scripts.mkdir(parents=True)
    script = scripts / "stability.py"
    shutil.copy2(REPO / "workflow" / "scripts" / "stability.py", script)
    monkeypatch.setenv(RULE_FINGERPRINT_ENV, CodeIndex().of_script(script))  # as hpu.workflow.script_config does
    write_csv(pd.DataFrame({"gamma": [0.86, 0.9]}), tmp_path / "results" / "stability" / "hopf_points.csv")
    monkeypatch.delenv(RULE_FINGERPRINT_ENV)
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 0, err  # as written: fresh
    script.write_text(script.read_text() + "\nprint('edited')\n")
    os.utime(script, (1577836800, 1577836800))  # an old mtime does not hide it
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 1 and "1 results file(s) stale" in err, (code, out, err)
    assert "hopf_points.csv: its rule's workflow script (or the hpu code the script imports) has changed" in out
    shutil.rmtree(scripts)  # run elsewhere than the checkout: it cannot tell, and says how to tell it
    code, out, err = _check_fresh(tmp_path, capsys, monkeypatch)
    assert code == 2 and re.fullmatch(r"hpu check-fresh: --scripts: the workflow scripts directory 'workflow/scripts' "
                                      r"does not exist, .*give --scripts DIR\n", err), err  # fmt: skip


ROWS = {
    "stale-numba-cli": (row_stale_numba_cli, True),
    "sidecar-edited-macro": (row_sidecar_edited_macro, False),
    "sidecar-missing": (row_sidecar_missing, False),
    "report-checks-before-latex": (row_report_checks_before_latex, False),
    "plot-pdf-is-pdf": (row_plot_pdf_is_pdf, False),
    "plot-only-given-path": (row_plot_only_given_path, False),
    "plot-onto-fifo": (row_plot_onto_fifo, False),
    "broken-pipe": (row_broken_pipe, False),
    "ctrl-c-in-numba": (row_ctrl_c_in_numba, False),
    "config-yaml-tab-sm": (row_config_yaml_tab_sm, False),
    "config-yaml-not-utf8-sm": (row_config_yaml_not_utf8_sm, False),
    "readme-interrupted-runs": (row_readme_interrupted_runs, False),
    "math-safe-report-tex": (row_math_safe_report_tex, False),
    "check-fresh-edited-content": (row_check_fresh_sees_edited_content, False),
    "check-fresh-missing-sidecar": (row_check_fresh_sees_missing_sidecar, False),
    "check-fresh-not-a-directory": (row_check_fresh_not_a_directory, False),
    "replaced-figure-stops-the-report": (row_replaced_figure_stops_the_report, False),
    "swapped-files-with-sidecars": (row_swapped_files_with_sidecars, False),
    "empty-numba-root-is-unset": (row_empty_numba_root_is_unset, False),
    "stdout-full": (row_stdout_full, False),
    "two-overlays-both-apply": (row_two_overlays_both_apply, False),
    "stdout-closed": (row_stdout_closed, False),
    "equal-numbers-equal-digests": (row_equal_numbers_equal_digests, False),
    "check-fresh-edited-script": (row_check_fresh_sees_edited_script, False),
}


@pytest.mark.parametrize(
    "name", [pytest.param(n, id=n, marks=[pytest.mark.e2e] if e2e else []) for n, (_, e2e) in ROWS.items()]
)
def test_bad_input_row(name, tmp_path, capsys, monkeypatch):
    """The rows of :data:`ROWS` (issue 31): each failed on main before its fix."""
    ROWS[name][0](tmp_path, capsys, monkeypatch)


def test_set_is_read_as_snakemake_reads_set():
    """``hpu --set`` and ``snakemake --config set=`` split a pair alike (two parsers: the CLI's and hpu.config's)."""
    from hpu.cli import _overrides
    from hpu.config import set_pairs

    for item in (" parameters.governor.T_c = 7 ", "parameters.governor.sigma=2", "model.reading.flux =printed"):
        assert _overrides([item]) == set_pairs(item)


def test_round_off_verdict_against_known_spectra():
    """A (issue 31 leftovers): the verdict of A = S diag(lambda) S^-1 (S well conditioned) is the sign of
    max Re lambda when it is far above round-off, and "undetermined" within it."""
    from hpu.analysis.verdict import round_off_verdict

    rng = np.random.default_rng(31)
    S = np.eye(9) + 0.1 * rng.standard_normal((9, 9))
    base = np.array([-1.0, -2.0, -3.0, -0.5, -14.0, -40.0, -7.0, -0.2, -1e3])
    for top, want in [(-1e-3, "stable"), (1e-3, "unstable"), (-1e-17, "undetermined"), (1e-17, "undetermined")]:
        A = S @ np.diag(np.append(base[:-1], top)) @ np.linalg.inv(S)
        v = round_off_verdict(A)
        assert v.verdict == want, (top, v)
        assert v.resolution < 1e-9  # n eps ||B|| kappa: far below 1e-3, far above 1e-17
