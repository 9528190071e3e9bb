"""End-to-end: the whole DAG on the small test config, determinism, interruption and re-runs.

These run real ``snakemake`` processes in scratch copies of the repository.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time

import pytest

from .e2e import SNAKEMAKE, TEST_CONFIG, copy_repo, env_for, result_files, snakemake

pytestmark = pytest.mark.e2e


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    """One clean build of the test config; returns its directory."""
    work = copy_repo(tmp_path_factory.mktemp("build"))
    snakemake(work)
    return work


def test_report_pdf_is_built(build):
    pdf = build / "results" / "report" / "hpu-report.pdf"
    assert pdf.exists() and pdf.read_bytes().startswith(b"%PDF")


def test_derived_parameters_table(build):
    import pandas as pd

    df = pd.read_csv(build / "results" / "tables" / "derived_parameters.csv")
    assert list(df.columns) == ["name", "unit", "formula", "published", "computed", "rel_error", "status"]
    assert set(df["status"]) <= {"reproduced", "deviates"}
    assert df.set_index("name").loc["r_rd", "status"] == "deviates"


def test_dry_run_after_build_is_empty(build):
    out = snakemake(build, "-n").stdout
    assert "Nothing to be done" in out


def test_parameter_change_reruns_only_dependants(build):
    """k (turbine) changes Table 2 and the assumptions-free tables stay; Table 1 and derived stay."""
    out = snakemake(build, "-n", "--config", "set=parameters.turbine.k=41").stdout
    planned = {line.split()[1].rstrip(":") for line in out.splitlines() if line.startswith("rule ")}
    assert "table2" in planned
    assert "table1" not in planned and "derived_parameters" not in planned


def test_bad_config_fails_with_one_line(build):
    proc = snakemake(build, "-n", "--config", "set=parameters.governor.T_c=-1", check=False)
    assert proc.returncode != 0
    msg = [line for line in (proc.stdout + proc.stderr).splitlines() if "invalid configuration" in line]
    expected = "config key parameters.governor.T_c.value: value -1 is invalid; allowed: a number > 0"
    assert msg == [f"hpu: invalid configuration: {expected}"]


def test_two_clean_builds_are_byte_identical(build, tmp_path):
    other = copy_repo(tmp_path)
    snakemake(other)
    a, b = result_files(build), result_files(other)
    assert a.keys() == b.keys()
    differing = [k for k in a if a[k] != b[k]]
    assert not differing, f"non-deterministic outputs: {differing}"


def test_interrupted_run_resumes_to_the_same_outputs(build, tmp_path):
    """Kill snakemake part-way, re-run it, compare with the uninterrupted build."""
    work = copy_repo(tmp_path)
    cmd = [*SNAKEMAKE, "--cores", "2", "--configfile", TEST_CONFIG]
    proc = subprocess.Popen(cmd, cwd=work, env=env_for(work), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # fmt: skip
    deadline = time.time() + 120
    while time.time() < deadline and not any((work / "results" / "tables").glob("*.csv")):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    snakemake(work, "--unlock")  # a killed run leaves its lock, as after a power loss
    snakemake(work, "--rerun-incomplete")
    a, b = result_files(build), result_files(work)
    assert a.keys() == b.keys()
    assert [k for k in a if a[k] != b[k]] == []


def test_slurm_profile_dry_run(build):
    """The SLURM profile plans the whole DAG (no cluster needed for a dry run)."""
    out = snakemake(build, "-n", "-F", "--profile", "profiles/slurm").stdout
    assert "rule report:" in out and "rule derived_parameters:" in out


def test_macro_names_unique_across_stages(build):
    """Each stage writes its own macro file; a name defined twice would stop LaTeX."""
    import re

    seen = {}
    for f in sorted((build / "results" / "tex").glob("macros_*.tex")):
        for name in re.findall(r"\\newcommand\{\\([A-Za-z]+)\}", f.read_text()):
            assert name not in seen, f"\\{name} defined in {seen.get(name)} and {f.name}"
            seen[name] = f.name
    assert len(seen) > 50


def test_corrupt_results_file_given_to_a_figure_rule(build, tmp_path):
    """A garbled amplitude.csv makes the figure rule fail with a message naming the file."""
    import shutil

    work = tmp_path / "copy"
    shutil.copytree(build, work, symlinks=True)
    (work / "results" / "cycles" / "amplitude.csv").write_text("gamma;period\n\x00garbage\n")
    proc = snakemake(work, "--forcerun", "fig_amplituda", "results/figures/amplituda.pdf", check=False)
    assert proc.returncode != 0
    log = (work / "results" / "logs" / "fig_amplituda.log").read_text() + proc.stderr
    assert "results/cycles/amplitude.csv" in log and "lacks column(s)" in log
