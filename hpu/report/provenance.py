"""Provenance of a build: git commit, package versions, solvers and tolerances, config hash, date.

:func:`collect` gathers the facts; :func:`provenance_tex` writes the block that ends the
report. The build date is ``SOURCE_DATE_EPOCH`` if set (reproducible builds), else the
commit date, so that two builds of one commit give the same PDF.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import os
import platform
import subprocess
from importlib import metadata

PACKAGES = (
    "numpy",
    "scipy",
    "control",
    "numba",
    "pandas",
    "pyarrow",
    "matplotlib",
    "snakemake",
    "pyyaml",
    "jsonschema",
)
#: config keys (anywhere under ``analysis``) that describe solvers and tolerances
SOLVER_KEYS = (
    "method",
    "solver",
    "rtol",
    "atol",
    "tol",
    "xtol",
    "ftol",
    "max_step",
    "first_step",
    "residual_tol",
    "newton_tol",
    "n_mesh",
    "mesh",
    "collocation",
    "t_end",
    "dt",
    "step",
)


def _git(*args: str, cwd: str = ".") -> str:
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return ""
    return out.stdout.strip()


def git_state(cwd: str = ".") -> dict[str, str]:
    """Commit hash, dirty flag ("yes"/"no", or "unknown" outside git) and commit date (ISO, UTC)."""
    commit = _git("rev-parse", "HEAD", cwd=cwd)
    if not commit:
        return {"commit": "unknown (not a git checkout)", "dirty": "unknown", "commit_epoch": ""}
    status = _git("status", "--porcelain", "--untracked-files=no", cwd=cwd)
    # untracked files under hpu/ and workflow/ change the build as much as edited ones
    untracked = _git("ls-files", "--others", "--exclude-standard", "--", "hpu", "workflow", cwd=cwd)
    return {
        "commit": commit,
        "dirty": "yes" if status or untracked else "no",
        "commit_epoch": _git("log", "-1", "--format=%ct", cwd=cwd),
    }


def build_date(commit_epoch: str = "") -> str:
    """The build date (UTC): SOURCE_DATE_EPOCH if set, else the commit's date, else 'unknown'."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH") or commit_epoch
    if not epoch:
        return "unknown"
    when = dt.datetime.fromtimestamp(int(epoch), tz=dt.timezone.utc)
    src = "SOURCE_DATE_EPOCH" if os.environ.get("SOURCE_DATE_EPOCH") else "commit date"
    return f"{when:%Y-%m-%d %H:%M} UTC ({src})"


def config_hash(config: dict) -> str:
    """SHA-256 of the effective config as canonical JSON (sorted keys)."""
    blob = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str).encode()
    return hashlib.sha256(blob).hexdigest()


def package_versions() -> dict[str, str]:
    """Versions of Python, the key packages and pdfTeX."""
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    try:
        tex = subprocess.run(["pdflatex", "--version"], capture_output=True, text=True, check=True).stdout
        out["pdfTeX"] = tex.splitlines()[0].replace("pdfTeX ", "")
    except (OSError, subprocess.CalledProcessError, IndexError):
        out["pdfTeX"] = "not found"
    return out


def solver_settings(config: dict) -> list[tuple[str, str]]:
    """(dotted key, value) of every solver or tolerance setting under ``config['analysis']``."""
    found = []

    def leaves(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                leaves(v, f"{path}.{k}")
        else:
            found.append((path, json.dumps(node) if isinstance(node, list) else str(node)))

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                key = f"{path}.{k}"
                if k in SOLVER_KEYS or k.endswith(("_tol", "_rtol", "_atol", "_method", "_solver")):
                    leaves(v, key)
                else:
                    walk(v, key)

    walk(config.get("analysis", {}), "analysis")
    return found


def collect(config: dict, git: dict[str, str]) -> dict:
    """All provenance facts for one build."""
    return {
        "commit": git["commit"],
        "dirty": git["dirty"],
        "date": build_date(git.get("commit_epoch", "")),
        "config_sha256": config_hash(config),
        "readings": dict(
            config.get("model", {}).get("reading", {}), variant=config.get("model", {}).get("variant", "")
        ),
        "packages": package_versions(),
        "solvers": solver_settings(config),
    }


def provenance_tex(facts: dict) -> str:
    """The provenance block (a section) that ends the report."""
    from hpu.report.tex import escape

    def tt(x):
        return r"\texttt{" + escape(x) + "}"

    lines = [
        r"\section*{Provenance}",
        r"\addcontentsline{toc}{section}{Provenance}",
        r"\label{sec:provenance}",
        r"\begin{small}",
        r"\begin{tabular}{@{}>{\raggedright\arraybackslash}p{0.22\linewidth}>{\raggedright\arraybackslash}p{0.74\linewidth}@{}}",
        r"\toprule",
        rf"git commit & {tt(facts['commit'])}{' with uncommitted changes' if facts['dirty'] == 'yes' else ''} \\",
        rf"build date & {escape(facts['date'])} \\",
        rf"config (SHA-256) & {tt(facts['config_sha256'])} \\",
        "model readings & " + ", ".join(tt(f"{k}={v}") for k, v in facts["readings"].items()) + r" \\",
        "packages & " + ", ".join(f"{escape(k)} {escape(v)}" for k, v in facts["packages"].items()) + r" \\",
    ]
    if facts["solvers"]:
        lines.append("solvers, tolerances & " + "; ".join(f"{tt(k)} = {tt(v)}" for k, v in facts["solvers"]) + r" \\")
    else:
        lines.append(r"solvers, tolerances & none configured in this build's \texttt{analysis} stages \\")
    lines += [r"\bottomrule", r"\end{tabular}", r"\end{small}"]
    return "\n".join(lines) + "\n"
