"""The pre-started interpreter of the workflow's jobs (workflow/scripts/warm_start.py).

A job script is emulated by a file that defines ``snakemake`` (as Snakemake's preamble does) and
then imports ``warm_start``; the tests run it as Snakemake would (``python file``) with an owner
process standing in for Snakemake, and check that the body ran in the server's child with the
job's command line, directory, environment and streams, that exit codes and tracebacks come
back, that a killed job takes its child with it, and that the server ends with its owner.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCRIPTS = REPO / "workflow" / "scripts"

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="abstract Unix sockets: Linux only")

JOB = textwrap.dedent(
    """
    import types
    snakemake = types.SimpleNamespace(bench_iteration={bench})
    import warm_start  # noqa: F401
    import json, os, sys, time
    what = sys.argv[1]
    if what == "report":
        print("to stdout"); print("to stderr", file=sys.stderr)
        json.dump({{"pid": os.getpid(), "ppid": os.getppid(), "child": os.environ.get("HPU_WARM_CHILD"),
                   "argv": sys.argv, "cwd": os.getcwd(), "marker": os.environ.get("MARKER"),
                   "pandas_preloaded": "pandas" in sys.modules}}, open(sys.argv[2], "w"))
    elif what == "exit":
        sys.exit(int(sys.argv[2]))
    elif what == "raise":
        raise RuntimeError("the job failed")
    elif what == "sleep":
        open(sys.argv[2], "w").write(str(os.getpid()))
        time.sleep(60)
    """
)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie (ended, not yet reaped by its parent) counts as ended
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def _wait_gone(pid: int, timeout: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if not _alive(pid):
            return True
        time.sleep(0.05)
    return False


@pytest.fixture(scope="module")
def owner():
    """A process standing in for the Snakemake invocation that owns the server."""
    proc = subprocess.Popen(["sleep", "600"])
    yield proc
    proc.kill()
    proc.wait()


def _job(tmp_path: Path, owner, *args: str, bench="None", extra_env=None, **kw):
    script = tmp_path / "job.py"
    script.write_text(JOB.format(bench=bench))
    env = {k: v for k, v in os.environ.items() if not k.startswith("HPU_WARM") and k != "PYTEST_CURRENT_TEST"}
    env.update(HPU_WARM_OWNER=str(owner.pid), PYTHONPATH=str(SCRIPTS), MARKER="m1")
    env.update(extra_env or {})
    return script, env, [sys.executable, str(script), *args]


def _run(tmp_path, owner, *args, **kw):
    _, env, cmd = _job(tmp_path, owner, *args, **kw)
    return subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)


def test_job_runs_in_the_servers_child_with_its_own_context(tmp_path, owner):
    out = tmp_path / "report.json"
    proc = _run(tmp_path, owner, "report", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "to stdout" in proc.stdout and "to stderr" in proc.stderr  # the job's own streams
    rep = json.loads(out.read_text())
    assert rep["child"] == "1" and rep["pandas_preloaded"]  # ran in a child of the pre-started server
    assert rep["ppid"] != os.getpid() and rep["cwd"] == str(tmp_path) and rep["marker"] == "m1"
    assert rep["argv"] == [str(tmp_path / "job.py"), "report", str(out)]


def test_exit_status_and_traceback_come_back(tmp_path, owner):
    assert _run(tmp_path, owner, "exit", "3").returncode == 3
    proc = _run(tmp_path, owner, "raise")
    assert proc.returncode == 1
    assert "RuntimeError: the job failed" in proc.stderr and "Traceback" in proc.stderr


@pytest.mark.parametrize("env", [{"HPU_WARM": "0"}, {"HPU_WARM_OWNER": ""}])
def test_switched_off_runs_in_the_job_process(tmp_path, owner, env):
    out = tmp_path / "report.json"
    proc = _run(tmp_path, owner, "report", str(out), extra_env=env)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text())["child"] is None


def test_a_server_that_dies_at_start_leaves_the_job_to_its_own_process(tmp_path, owner):
    """No wait for the time-out: the job says why in one line and runs as a fresh process would."""
    fake = tmp_path / "fake"
    fake.mkdir()
    (fake / "numpy.py").write_text("import os\nos._exit(3)\n")  # the server's first preload ends it
    out = tmp_path / "report.json"
    started = time.monotonic()
    proc = _run(tmp_path, owner, "report", str(out), extra_env={"PYTHONPATH": f"{fake}{os.pathsep}{SCRIPTS}"})
    assert proc.returncode == 0, proc.stderr
    assert time.monotonic() - started < 30
    assert json.loads(out.read_text())["child"] is None
    assert "warm_start: no server (exit status 3" in proc.stderr


def test_benchmarked_job_runs_in_its_own_process(tmp_path, owner):
    """Snakemake's benchmark measures the job's process tree, which the child is not part of."""
    out = tmp_path / "report.json"
    assert _run(tmp_path, owner, "report", str(out), bench="0").returncode == 0
    assert json.loads(out.read_text())["child"] is None


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_a_killed_job_takes_its_child_with_it(tmp_path, owner, sig):
    """SIGTERM is passed on to the child; after SIGKILL, the child sees the connection close."""
    pidfile = tmp_path / "child.pid"
    _, env, cmd = _job(tmp_path, owner, "sleep", str(pidfile))
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not (pidfile.exists() and pidfile.read_text()) and time.monotonic() < deadline:
        time.sleep(0.05)
    child = int(pidfile.read_text())
    assert child != proc.pid and _alive(child)
    proc.send_signal(sig)
    code = proc.wait(timeout=30)
    assert _wait_gone(child), "the child outlived its job"
    assert code == (128 + signal.SIGTERM if sig == signal.SIGTERM else -signal.SIGKILL)


def test_server_ends_with_its_owner(tmp_path):
    own = subprocess.Popen(["sleep", "600"])
    try:
        out = tmp_path / "report.json"
        assert _run(tmp_path, own, "report", str(out)).returncode == 0
        server = json.loads(out.read_text())["ppid"]
        assert _alive(server)
    finally:
        own.kill()
        own.wait()
    assert _wait_gone(server), "the server outlived its owner"


def test_workflow_scripts_import_it_first():
    """Every script hands its job over before it imports anything heavy (ruff's isort keeps it first)."""
    import ast

    for path in sorted(SCRIPTS.glob("*.py")):
        if path.name == "warm_start.py":
            continue
        body = [n for n in ast.parse(path.read_text()).body if isinstance(n, (ast.Import, ast.ImportFrom))]
        assert body and isinstance(body[0], ast.Import) and body[0].names[0].name == "warm_start", path.name


def test_benchmark_files_only_on_request():
    """Without HPU_BENCHMARKS=1 no rule has a benchmark file (so that heavy jobs run warm too); with it, the heavy ones do."""

    def planned_benchmarks(**env):
        proc = subprocess.run(
            [sys.executable, "-m", "snakemake", "-n", "--forceall", "--cores", "1"],
            cwd=REPO,
            env={**{k: v for k, v in os.environ.items() if k != "HPU_BENCHMARKS"}, **env},
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert proc.returncode == 0, proc.stderr[-2000:]
        return proc.stdout.count("benchmark: ")

    assert planned_benchmarks() == 0
    assert planned_benchmarks(HPU_BENCHMARKS="1") >= 10
