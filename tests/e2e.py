"""Helpers for end-to-end Snakemake runs in a scratch copy of the repository."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
TEST_CONFIG = "tests/config.test.yaml"


def copy_repo(dest: Path) -> Path:
    """Copy the tracked and new (not ignored) files of the repository to ``dest``."""
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
        cwd=REPO, check=True, capture_output=True, text=True,
    ).stdout.split("\0")  # fmt: skip
    for rel in filter(None, files):
        src = REPO / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    return dest


def copy_build(build: Path, dest: Path) -> Path:
    """A copy of a built tree (results, Snakemake's metadata, timestamps kept) to change and re-run."""
    shutil.copytree(build, dest, symlinks=True)
    return dest


def env_for(workdir: Path) -> dict:
    """Environment of a run: the copy's hpu first on the path, fixed dates, no user matplotlib config.

    numba's cache is the test session's (``$HPU_NUMBA_CACHE_ROOT``, set by conftest outside the
    checkout): the workflow keys it by the fingerprint of its compiled code, and numba files it by
    the path inside the package (hpu.numba_cache), so copies of the same code compile once.
    """
    env = dict(os.environ)
    env["PYTHONPATH"] = str(workdir) + os.pathsep + env.get("PYTHONPATH", "")
    env["SOURCE_DATE_EPOCH"] = "0"
    env["MPLBACKEND"] = "Agg"
    env.pop("NUMBA_CACHE_DIR", None)  # the workflow sets it, keyed by the copy's code
    return env


def snakemake(workdir: Path, *args: str, check: bool = True, **kw) -> subprocess.CompletedProcess:
    """Run snakemake in ``workdir`` with the test config."""
    cmd = [*SNAKEMAKE, *args, "--cores", "2", "--configfile", TEST_CONFIG]  # targets before --configfile
    proc = subprocess.run(cmd, cwd=workdir, env=env_for(workdir), capture_output=True, text=True, **kw)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return proc


def result_files(workdir: Path, suffixes=(".csv", ".parquet", ".tex", ".pdf", ".png")) -> dict[str, bytes]:
    """The generated files under results/ (without logs and LaTeX build files), by relative path."""
    out = {}
    for f in sorted((workdir / "results").rglob("*")):
        rel = f.relative_to(workdir).as_posix()
        if f.is_file() and f.suffix in suffixes and "/logs/" not in rel and "/build/" not in rel:
            out[rel] = f.read_bytes()
    return out


def planned(proc: subprocess.CompletedProcess) -> Counter:
    """Jobs per rule that a ``snakemake -n`` run plans (empty when there is nothing to be done)."""
    text = proc.stdout + proc.stderr
    return Counter(re.findall(r"^(?:local)?rule (\w+):$", text, flags=re.M))


def rebuild_plan(workdir: Path, *args: str) -> Counter:
    """The plan of a plain ``snakemake`` (no -F) in ``workdir``: jobs per rule, without ``all``."""
    jobs = planned(snakemake(workdir, "-n", *args))
    jobs.pop("all", None)
    return jobs
