#!/bin/sh
# Re-times every row of the issue-15 table in benchmarks/README.md, side by side with the anchor.
# Run it on the quiet machine from the repository root:  sh benchmarks/retime_all.sh [anchor]
# anchor: the commit "before" (default 46d4992, main before the speed work). Takes about 30 min quiet.
set -eu
ANCHOR=${1:-46d4992}
ROOT=$(pwd)
BEFORE=$(mktemp -d /tmp/hpu-anchor-XXXXXX)
git archive "$ANCHOR" | tar -x -C "$BEFORE"
PY="env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE PYTHONPATH=$ROOT $ROOT/.venv/bin/python"
# the cycles the hidden search starts on (a build's orbits table)
$ROOT/.venv/bin/snakemake --cores 2 --quiet results/cycles/orbits.parquet
$PY benchmarks/bench_integrator.py --repeats 7                                   # in-loop steps/s vs the C harness
$PY benchmarks/bench_sweeps.py --before "$BEFORE" --repeats 3 --workloads hidden brute stability \
    --orbits results/cycles/orbits.parquet                                         # hidden search, brute force, 1000 s test
$PY benchmarks/bench_map2d.py --before "$BEFORE" --repeats 1                      # the whole 2-D map, and the maps compared
$PY benchmarks/bench_speed.py                                                     # (b) curve vs brute force, (c) clean rebuild
rm -rf "$BEFORE"
