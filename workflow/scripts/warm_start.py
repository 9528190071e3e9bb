"""Run a workflow script in a pre-started interpreter instead of a fresh one (imported first by every script).

Each job of the workflow is a fresh Python process that spends about a second importing numpy,
pandas, matplotlib, scipy and numba before it does a few tenths of a second of work. When the
workflow is run locally (``workflow/rules/common.smk`` sets ``HPU_WARM_OWNER`` to the Snakemake
process), ``import warm_start`` at the top of a script instead

1. connects to a server of this Snakemake invocation (starting it on first use), which has
   imported those libraries once (not hpu: see ``PRELOAD``);
2. hands it the job's command line, working directory, environment and standard streams;
3. the server forks a child, which runs the whole script file (Snakemake's preamble included)
   exactly as ``python script`` would, and the job process exits with the child's status.

The child is a copy of an interpreter that has only imported libraries and built what any
process builds on their first use (``_warm_up``), so the script computes what it would in a
fresh process (tests/test_warm_start.py; the whole default build was compared byte for byte
both ways, benchmarks/README.md). Not used, and
the import does nothing, when ``HPU_WARM_OWNER`` is unset (jobs on a cluster, scripts run by
hand), when ``HPU_WARM=0``, for a rule with a ``benchmark:`` file (Snakemake measures the job's
own process tree, which the child is not part of), in the child itself, or when the server
cannot be reached (then the job runs as usual after one line on stderr).

Lifetime: the server is keyed by the owner's PID, the interpreter and the job's environment
(thread counts included), listens on an abstract Unix socket (Linux; peers of another uid are
refused), and exits with its children once the owner has ended. A child ends itself when its job
process does (Snakemake cancelling a job, Ctrl-C). The server runs one thread of its own (the
other is pyarrow's jemalloc background thread, which jemalloc's fork handlers account for).
"""

from __future__ import annotations

import array
import hashlib
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import time

OWNER = "HPU_WARM_OWNER"  # pid of the Snakemake process whose jobs may use the server
CHILD = "HPU_WARM_CHILD"  # set in the forked child: the import then does nothing
SWITCH = "HPU_WARM"  # "0": never use the server
SOCKET_PREFIX = "\0hpu-warm-"  # + the server's key: an abstract Unix socket (no file to clean up)
START_TIMEOUT_S = 60.0
#: what the server imports before it accepts jobs: libraries only. A job imports the hpu modules
#: it needs itself, so that the modules its results record having been computed with
#: (hpu.fingerprint.loaded_modules) are the same as in a fresh process.
PRELOAD = (
    "numpy",
    "scipy.linalg",
    "scipy.integrate",
    "scipy.optimize",
    "scipy.interpolate",
    "pandas",
    "pyarrow.parquet",
    "matplotlib.pyplot",
    "numba",
    "control",
    "jsonschema",
    "fontTools.subset",
    "matplotlib.backends.backend_agg",
    "matplotlib.backends.backend_pdf",
    "pyarrow.pandas_compat",
    "pandas.io.formats.csvs",
    "PIL.PngImagePlugin",
    "snakemake.script",
    "snakemake.logging",
)


def _warm_up() -> None:
    """Build what every process builds on first use: numba's typing and target contexts (loaded
    before the first compiled function is called or read from the cache) and matplotlib's
    mathtext parser (built at the first formula); neither depends on the job."""
    from matplotlib import mathtext
    from numba.core.registry import cpu_target

    cpu_target.typing_context.refresh()
    cpu_target.target_context.refresh()
    mathtext.MathTextParser("path").parse(r"$x_1$")


def _server_key(env: dict[str, str]) -> str:
    """The key of the server for this owner, interpreter and environment (its socket: ``SOCKET_PREFIX + key``)."""
    text = json.dumps([sys.executable, sorted(env.items())])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def _send(sock: socket.socket, obj, fds=()) -> None:
    data = json.dumps(obj).encode()
    msg = struct.pack("!I", len(data)) + data
    if fds:
        sock.sendmsg([msg], [(socket.SOL_SOCKET, socket.SCM_RIGHTS, array.array("i", fds))])
    else:
        sock.sendall(msg)


def _recv_exact(sock: socket.socket, n: int) -> bytes:
    buf = b""
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            raise ConnectionError("connection closed")
        buf += chunk
    return buf


def _recv(sock: socket.socket, with_fds: int = 0):
    fds: list[int] = []
    if with_fds:
        msg, anc, _, _ = sock.recvmsg(4, socket.CMSG_LEN(with_fds * array.array("i").itemsize))
        for level, kind, data in anc:
            if level == socket.SOL_SOCKET and kind == socket.SCM_RIGHTS:
                fds.extend(array.array("i", data[: len(data) - len(data) % array.array("i").itemsize]))
        if len(msg) < 4:
            msg += _recv_exact(sock, 4 - len(msg))
    else:
        msg = _recv_exact(sock, 4)
    (n,) = struct.unpack("!I", msg)
    return json.loads(_recv_exact(sock, n)), fds


# --- the job's side -----------------------------------------------------------------------------


def _connect(address: str) -> socket.socket | None:
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(address)
        return sock
    except OSError:
        sock.close()
        return None


def _start_server(key: str, owner: str) -> subprocess.Popen:
    """Start the server ``key`` (its stderr in .snakemake/warm/server-<key>.log)."""
    log_dir = os.path.join(".snakemake", "warm")
    os.makedirs(log_dir, exist_ok=True)
    with open(os.path.join(log_dir, f"server-{key[:12]}.log"), "ab") as log:
        return subprocess.Popen(
            [sys.executable, os.path.abspath(__file__), "serve", key, owner],
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=log,
            start_new_session=True,
        )


def delegate() -> None:
    """Run this process's script in the warm server and exit with its status, or return."""
    env = dict(os.environ)
    owner = env.get(OWNER)
    if not owner or env.get(CHILD) or env.get(SWITCH) == "0" or not sys.platform.startswith("linux"):
        return
    job = getattr(sys.modules["__main__"], "snakemake", None)
    if job is None or getattr(job, "bench_iteration", None) is not None:
        return  # not a Snakemake job, or one with a `benchmark:` file, which must measure this process
    key = _server_key(env)
    address = SOCKET_PREFIX + key
    sock = _connect(address)
    if sock is None:
        server = _start_server(key, owner)
        deadline = time.monotonic() + START_TIMEOUT_S
        while sock is None and time.monotonic() < deadline:
            if server.poll() not in (None, 0):  # 0: another job's server took the address first
                break
            time.sleep(0.02)
            sock = _connect(address)
        if sock is None:
            why = f"exit status {server.returncode}" if server.returncode else f"none after {START_TIMEOUT_S:.0f} s"
            print(f"warm_start: no server ({why}, .snakemake/warm/); running in this process", file=sys.stderr)
            return
    try:
        _send(sock, {"argv": sys.argv, "cwd": os.getcwd(), "env": env}, fds=(0, 1, 2))
        reply, _ = _recv(sock)
    except (OSError, ValueError) as err:
        print(f"warm_start: the server did not take the job ({err}); running in this process", file=sys.stderr)
        sock.close()
        return
    child = int(reply["pid"])

    def forward(signum, _frame):
        try:
            os.kill(child, signum)
        except ProcessLookupError:
            pass

    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, forward)
    try:
        reply, _ = _recv(sock)
        status = int(reply["status"])
    except (OSError, ValueError) as err:
        print(f"warm_start: lost the server while it ran the job ({err})", file=sys.stderr)
        status = 1
    os._exit(status)


# --- the server's side --------------------------------------------------------------------------


def _run_child(conn: socket.socket, job: dict, fds: list[int]) -> None:
    """In the forked child: become the job's process and run its script; never returns.

    The server changes no signal disposition, so the child has a fresh interpreter's.
    """
    status = 1
    try:
        for target, fd in enumerate(fds[:3]):
            os.dup2(fd, target)
        for fd in fds:
            if fd > 2:
                os.close(fd)
        os.chdir(job["cwd"])
        os.environ.clear()
        os.environ.update(job["env"])
        os.environ[CHILD] = "1"
        sys.argv = list(job["argv"])
        sys.path[0] = os.path.dirname(os.path.abspath(sys.argv[0]))

        import threading

        def watch():  # the job process closes the connection only by ending: end with it
            try:
                conn.recv(1)
            finally:
                os.kill(os.getpid(), signal.SIGKILL)

        threading.Thread(target=watch, daemon=True).start()
        import runpy

        try:
            runpy.run_path(sys.argv[0], run_name="__main__")
            status = 0
        except SystemExit as exc:  # as the interpreter treats it: None is 0, a non-integer is printed, then 1
            if exc.code is None or isinstance(exc.code, int):
                status = exc.code or 0
            else:
                print(exc.code, file=sys.stderr)
                status = 1
        except BaseException as exc:
            import traceback

            traceback.print_exc()
            status = 130 if isinstance(exc, KeyboardInterrupt) else 1
        import atexit
        import gc

        gc.collect()  # as at the end of a fresh interpreter: close what the script left open, run exit handlers
        atexit._run_exitfuncs()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(status)


def serve(address: str, owner: int, idle_s: float = 600.0) -> None:
    """Bind ``address`` (or leave, if another server has it), import, then fork a child per job.

    One thread: a selector waits on the listening socket and on a pidfd per running child, and
    every 0.5 s checks that the owner is alive. Exits with its children when the owner has ended,
    or after ``idle_s`` without a job.
    """
    import selectors

    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        listener.bind(address)
    except OSError:
        return  # another job started the same server first
    import importlib

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception as err:  # noqa: BLE001 -- the child imports it again, and fails as a fresh process would
            print(f"warm_start: preload {name}: {err!r}", file=sys.stderr)
    try:
        _warm_up()
    except Exception as err:  # noqa: BLE001 -- a child then builds them itself, as a fresh process would
        print(f"warm_start: warm-up: {err!r}", file=sys.stderr)
    import gc

    gc.collect()
    gc.freeze()  # the preloaded objects: out of the collector's sight, so that a child's collections stay as short as a fresh process's (and leave the shared pages unwritten)
    listener.listen(16)
    uid = os.getuid()
    running: dict[int, tuple[int, socket.socket]] = {}  # pidfd -> (pid, connection to its job process)
    sel = selectors.DefaultSelector()
    sel.register(listener, selectors.EVENT_READ)
    last_job = time.monotonic()
    while True:
        try:
            os.kill(owner, 0)
        except ProcessLookupError:
            break
        if not running and time.monotonic() - last_job > idle_s:
            break
        for key, _ in sel.select(timeout=0.5):
            if key.fileobj is listener:
                conn, _ = listener.accept()
                creds = conn.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED, struct.calcsize("3i"))
                if struct.unpack("3i", creds)[1] != uid:
                    conn.close()
                    continue
                try:
                    conn.settimeout(5.0)
                    job, fds = _recv(conn, with_fds=3)
                    conn.settimeout(None)
                except (OSError, ValueError):
                    conn.close()
                    continue
                sys.stdout.flush()  # nothing of the server's may reach the job's streams
                sys.stderr.flush()
                pid = os.fork()
                if pid == 0:
                    sel.close()
                    listener.close()
                    for pidfd, (_, other) in running.items():
                        os.close(pidfd)
                        other.close()
                    _run_child(conn, job, fds)
                for fd in fds:
                    os.close(fd)
                pidfd = os.pidfd_open(pid)
                running[pidfd] = (pid, conn)
                sel.register(pidfd, selectors.EVENT_READ)
                _send(conn, {"pid": pid})
                last_job = time.monotonic()
            else:
                pidfd = key.fd
                pid, conn = running.pop(pidfd)
                sel.unregister(pidfd)
                os.close(pidfd)
                _, wstatus = os.waitpid(pid, 0)
                code = os.waitstatus_to_exitcode(wstatus)
                try:
                    _send(conn, {"status": code if code >= 0 else 128 - code})
                except OSError:
                    pass
                conn.close()
                last_job = time.monotonic()
    for pid, _ in running.values():
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "serve":
        serve(SOCKET_PREFIX + sys.argv[2], int(sys.argv[3]))
    else:
        raise SystemExit("usage: python warm_start.py serve KEY OWNER_PID (started by `import warm_start`)")
else:
    delegate()
