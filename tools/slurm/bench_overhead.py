"""SLURM overhead of a sweep: one target through the local one-node cluster against ``--cores 2``.

    .venv/bin/python tools/slurm/bench_overhead.py [--target map2d] [--rounds 1]

Each round runs, in scratch copies of the repository (never the checkout), alternating:
``snakemake --cores 2 TARGET``, then ``snakemake --profile profiles/slurm TARGET`` as shipped,
then (unless ``--no-fast-poll``) the same with ``--slurm-init-seconds-before-status-checks 5``
(the plugin's first status poll after 5 s instead of 40 s). All runs share one numba cache, warmed before the first.
For the SLURM runs it splits each job's wall time from squeue and the rule logs into: queue
(submit -> start), start-up (start -> rule log opened, i.e. snakemake starting inside the job),
compute (rule log opened -> output written) and poll (job end -> snakemake reports it).
Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path
from statistics import median

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import localcluster  # noqa: E402

from tests.e2e import SNAKEMAKE, copy_repo, env_for  # noqa: E402

FINISHED = re.compile(r"^\[(?P<t>\w{3} \w{3} +\d+ [\d:]+ \d{4})\]\nFinished jobid: (?P<job>\d+) ", re.M)
SUBMITTED = re.compile(r"Job (?P<job>\d+) has been submitted with SLURM jobid (?P<id>\d+)")


def run(workdir: Path, args: list[str], env: dict) -> tuple[float, str]:
    t0 = time.time()
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=workdir, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    if proc.returncode != 0:
        raise SystemExit(f"snakemake {' '.join(args)} failed:\n{proc.stderr[-3000:]}")
    return wall, proc.stderr


def slurm_jobs(env: dict) -> list[dict]:
    fmt = "%i|%k|%V|%S|%e|%T"
    out = subprocess.run(["squeue", "--states=all", "-h", f"--format={fmt}"], env=env, capture_output=True,
                         text=True, check=True).stdout  # fmt: skip
    jobs = []
    for line in out.splitlines():
        jid, comment, submit, start, end, state = line.split("|")
        ts = [datetime.fromisoformat(x).timestamp() for x in (submit, start, end)]
        jobs.append({"id": jid, "comment": comment, "submit": ts[0], "start": ts[1], "end": ts[2], "state": state})
    return jobs


def breakdown(workdir: Path, jobs: list[dict], log: str) -> dict[str, float]:
    """Median seconds per job of queue, start-up, compute and poll latency (chunk jobs only)."""
    finished = {m["job"]: datetime.strptime(m["t"], "%a %b %d %H:%M:%S %Y").timestamp() for m in FINISHED.finditer(log)}
    slurm_to_job = {m["id"]: m["job"] for m in SUBMITTED.finditer(log)}
    parts = {"queue": [], "startup": [], "compute": [], "poll": []}
    for j in jobs:
        m = re.fullmatch(r"rule_map2d_chunk_wildcards_(\d+)", j["comment"])
        if not m or j["state"] != "COMPLETED":
            continue
        chunk = m[1]
        rule_log = workdir / "results" / "logs" / f"map2d_chunk_{chunk}.log"
        output = workdir / "results" / "map2d" / "chunks" / f"chunk_{chunk}.csv"
        opened = _birth(rule_log)  # the script opens its log first thing
        parts["queue"].append(j["start"] - j["submit"])
        parts["startup"].append(opened - j["start"])
        parts["compute"].append(output.stat().st_mtime - opened)
        if slurm_to_job.get(j["id"]) in finished:  # the log's clock has 1 s resolution
            parts["poll"].append(finished[slurm_to_job[j["id"]]] - j["end"])
    return {k: median(v) if v else float("nan") for k, v in parts.items()}


def _birth(path: Path) -> float:
    out = subprocess.run(["stat", "-c", "%W", str(path)], capture_output=True, text=True, check=True).stdout
    return float(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--target", default="map2d")
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--configfile", default=None, help="e.g. tests/config.test.yaml for a quick check")
    ap.add_argument("--set", default=None, help='config overrides for every run, as --config set="..."')
    ap.add_argument("--no-fast-poll", action="store_true", help="skip the run with the first poll after 5 s")
    args = ap.parse_args(argv)
    scratch = Path(tempfile.mkdtemp(prefix="hpu-slurm-bench-"))
    extra = ["--configfile", args.configfile] if args.configfile else []
    extra += ["--config", f"set={args.set}"] if args.set else []
    cluster = localcluster.start(scratch / "cluster")
    rows = []
    try:
        cache = scratch / "numba-cache"
        warm = copy_repo(scratch / "warm")
        env = env_for(warm)
        env["NUMBA_CACHE_DIR"] = str(cache)
        run(warm, ["--cores", "2", "--configfile", "tests/config.test.yaml", "--", "map2d"], env)  # compiles once
        variants = {
            "--cores 2": ["--cores", "2"],
            "--profile profiles/slurm": ["--profile", "profiles/slurm"],
            "--profile profiles/slurm, first poll after 5 s": [
                "--profile", "profiles/slurm", "--slurm-init-seconds-before-status-checks", "5"],
        }  # fmt: skip
        if args.no_fast_poll:
            variants.popitem()
        for r in range(args.rounds):
            for name, opts in variants.items():
                work = copy_repo(scratch / f"run{r}-{len(rows)}")
                env = cluster.env(env_for(work))
                env["NUMBA_CACHE_DIR"] = str(cache)
                before = {j["id"] for j in slurm_jobs(env)}
                wall, log = run(work, [*opts, *extra, "--", args.target], env)
                jobs = [j for j in slurm_jobs(env) if j["id"] not in before]
                row = {"variant": name, "wall": wall, "jobs": len(jobs) or len(re.findall(r"^localrule ", log, re.M))}
                if jobs:
                    row.update(breakdown(work, jobs, log))
                rows.append(row)
                print(row, flush=True)
                shutil.rmtree(work, ignore_errors=True)
    finally:
        localcluster.stop(cluster.root)
    print(f"\nTarget `{args.target}` {' '.join(extra)}, {datetime.now():%Y-%m-%d %H:%M}, median s per chunk job:\n")
    print("| run | wall (s) | jobs | queue | start-up | compute | poll |")
    print("|---|---|---|---|---|---|---|")
    for row in rows:
        cells = [f"{row.get(k, float('nan')):.1f}" for k in ("queue", "startup", "compute", "poll")]
        print(f"| {row['variant']} | {row['wall']:.0f} | {row['jobs']} | " + " | ".join(cells) + " |")
    shutil.rmtree(scratch, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
