"""Code fingerprints: a hash of the hpu source a script (or a set of modules) runs.

Snakemake re-runs a rule when its inputs or params change or its script is newer than its
outputs, but it does not see the hpu modules the script imports, nor an edited script with an
old modification time. Each rule therefore carries, as a param, the fingerprint of its script's
source and of the hpu modules the script imports, *transitively*: the import graph of
the package is read with :mod:`ast` (module-level and function-level imports alike), and
the fingerprint is the SHA-256 of the sorted (module, SHA-256 of its source) pairs. The
package data a module names by file name (the matplotlib style, the schema) is hashed with it.
Editing ``hpu/model/governor.py`` thus changes the fingerprint of every script that
reaches it, and of no other.

The hash is of the source text: the same tree gives the same fingerprint on any machine
and in any order of file listing; a whitespace- or comment-only edit changes it (and re-runs
its dependants), which is safe.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import importlib.util
import json
import os
import sys
from collections.abc import Iterable
from pathlib import Path

PACKAGE = "hpu"
#: Environment variable holding the fingerprint of the running rule (set by hpu.workflow.script_config).
RULE_FINGERPRINT_ENV = "HPU_CODE_FINGERPRINT"


def package_root() -> Path:
    """The directory of the installed (or checked-out) hpu package."""
    spec = importlib.util.find_spec(PACKAGE)
    if spec is None or spec.origin is None:
        raise ModuleNotFoundError("hpu is not importable")
    return Path(spec.origin).parent


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _resolve(node: ast.ImportFrom, module: str, is_package: bool) -> str | None:
    """The absolute module name of a ``from ... import`` (relative imports resolved)."""
    if node.level == 0:
        return node.module
    parts = module.split(".")
    base = parts if is_package else parts[:-1]
    base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
    return ".".join([*base, node.module] if node.module else base)


def imported_names(source: str, module: str = "__main__", is_package: bool = False) -> set[str]:
    """Every module name (and ``from X import name`` candidate ``X.name``) imported anywhere in ``source``.

    Walks the whole tree, so imports inside functions count as well as module-level ones.
    """
    names: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(node, module, is_package)
            if base:
                names.add(base)
                names.update(f"{base}.{alias.name}" for alias in node.names)
    return names


#: entries (module, source hash) kept in the imports cache: about 20 checkouts' worth of hpu's modules
IMPORTS_CACHE_SIZE = 4096


class CodeIndex:
    """The hpu package's modules, their sources and import graph, read once.

    Parameters
    ----------
    root : path, optional
        The package directory (default: the importable hpu).
    """

    def __init__(self, root: str | os.PathLike | None = None, imports_cache: str | os.PathLike | None = None):
        self.root = Path(root) if root is not None else package_root()
        self.imports_cache = Path(imports_cache) if imports_cache is not None else None
        self.files: dict[str, Path] = {}
        for path in sorted(self.root.rglob("*.py")):
            rel = path.relative_to(self.root).with_suffix("")
            parts = [PACKAGE, *rel.parts]
            if parts[-1] == "__init__":
                parts = parts[:-1]
            self.files[".".join(parts)] = path
        self.data = sorted(
            p
            for p in self.root.rglob("*")
            if p.is_file() and p.suffix not in (".py", ".pyc") and "__pycache__" not in p.parts
        )
        self.source_sha: dict[str, str] = {}
        self.text: dict[str, str] = {}  # the source of each module, read once
        for name, path in self.files.items():
            raw = path.read_bytes()
            self.text[name] = raw.decode()
            self.source_sha[name] = _sha(raw)
        for d in self.data:
            self.source_sha[f"data:{d.relative_to(self.root).as_posix()}"] = _sha(d.read_bytes())

    def data_of(self, name: str) -> set[str]:
        """The package data a module names by file name (``data:<path>``)."""
        text = self.text[name]
        return {f"data:{d.relative_to(self.root).as_posix()}" for d in self.data if d.name in text}

    @functools.cached_property
    def edges(self) -> dict[str, set[str]]:
        """The import graph: each module's hpu imports and the package data it names.

        Built on first use only: a results file's record (:func:`hpu.io.code_record`) needs the
        sources' hashes and :meth:`data_of`, not the graph, and parsing every module with ``ast``
        is most of the cost of an index (about 0.5 s per process). With ``imports_cache`` (a JSON
        file) the imports of each module are kept by its source hash, so only edited modules are
        parsed again.
        """
        cached = self._read_imports_cache()
        imports, edges = {}, {}
        for name, path in self.files.items():
            key = f"{name}:{self.source_sha[name]}"
            names = cached.get(key)
            if names is None:
                names = sorted(imported_names(self.text[name], name, path.name == "__init__.py"))
            imports[key] = names
            edges[name] = {m for m in names if m in self.files} | self.data_of(name)
        # keep the other checkouts' entries (the cache is shared: two trees run in turn must not evict each
        # other's modules), the newest last, at most IMPORTS_CACHE_SIZE of them
        merged = {k: v for k, v in cached.items() if k not in imports} | imports
        merged = dict(list(merged.items())[-IMPORTS_CACHE_SIZE:])
        if merged != cached:
            self._write_imports_cache(merged)
        return edges

    def _read_imports_cache(self) -> dict:
        """The imports of each (module, source hash) parsed before, from ``imports_cache`` ({} if none or unreadable)."""
        if self.imports_cache is None:
            return {}
        try:
            data = json.loads(self.imports_cache.read_text())
        except (OSError, ValueError):
            return {}
        return data if isinstance(data, dict) else {}

    def _write_imports_cache(self, imports: dict) -> None:
        if self.imports_cache is None:
            return
        try:
            self.imports_cache.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.imports_cache.with_name(f".{self.imports_cache.name}.{os.getpid()}")
            tmp.write_text(json.dumps(imports, sort_keys=True))
            os.replace(tmp, self.imports_cache)  # atomic: concurrent invocations never read half a file
        except OSError:
            pass  # a cache only: without it the graph is parsed again next time

    def _with_parents(self, name: str) -> set[str]:
        """A module and the packages above it (importing hpu.a.b runs hpu/__init__ and hpu/a/__init__)."""
        parts = name.split(".")
        return {".".join(parts[:i]) for i in range(1, len(parts) + 1)} & set(self.files)

    def closure(self, names: Iterable[str]) -> set[str]:
        """The hpu modules (and package data) reached from ``names``, transitively."""
        todo = [m for n in names if n in self.files for m in self._with_parents(n)]
        seen: set[str] = set()
        while todo:
            name = todo.pop()
            if name in seen:
                continue
            seen.add(name)
            for dep in self.edges.get(name, ()):
                todo.extend(self._with_parents(dep) if not dep.startswith("data:") else [dep])
        return seen

    def digest(self, names: Iterable[str]) -> str:
        """The fingerprint of exactly these modules (sorted, so listing order does not matter)."""
        lines = "".join(f"{n}\0{self.source_sha[n]}\n" for n in sorted(names))
        return _sha(lines.encode())[:16]

    def modules_of_script(self, script: str | os.PathLike) -> set[str]:
        """The hpu modules a script reaches through its imports."""
        text = Path(script).read_text()
        return self.closure(m for m in imported_names(text) if m.split(".")[0] == PACKAGE)

    def of_script(self, script: str | os.PathLike) -> str:
        """The fingerprint of a workflow script: its own source and the hpu code it runs.

        Snakemake re-runs a job whose script is newer than its outputs, but an edited script with
        an old modification time (a checkout, ``touch -d``, a copy with ``cp -p``) would be missed:
        the script's source is hashed with the hpu modules it reaches.
        """
        own = _sha(Path(script).read_bytes())
        modules = self.modules_of_script(script)
        lines = "".join(f"{n}\0{self.source_sha[n]}\n" for n in sorted(modules)) + f"script\0{own}\n"
        return _sha(lines.encode())[:16]

    def of_modules(self, modules: Iterable[str]) -> str:
        """The fingerprint of the closure of some modules (e.g. the numba-compiled ones)."""
        return self.digest(self.closure(modules))

    def current(self, names: Iterable[str]) -> str | None:
        """The fingerprint of a recorded module list with today's sources (None if a module is gone)."""
        names = list(names)
        if any(n not in self.source_sha for n in names):
            return None
        return self.digest(names)


def numba_modules(index: CodeIndex) -> list[str]:
    """The modules that define numba-compiled functions with an on-disk cache (``cache=True``)."""
    return sorted(n for n, text in index.text.items() if "cache=True" in text)


def numba_cache_dir(index: CodeIndex, base: str | os.PathLike) -> Path:
    """A NUMBA_CACHE_DIR keyed by the fingerprint of the compiled code and everything it calls.

    numba's ``cache=True`` checks only the source of the file that defines a function, not of
    the modules it calls (the integrator calls the RHS, which calls the governor), so the cache
    directory itself changes with any of them.
    """
    return Path(base) / index.of_modules(numba_modules(index))


#: numba's cache locators, first hpu's (:mod:`hpu.numba_cache`, by the name numba imports it under; it
#: needs NUMBA_CACHE_DIR), then numba's own defaults after its UserProvidedCacheLocator, in their order
NUMBA_LOCATORS = ",".join(
    [
        "hpu.numba_cache.PackageRelativeLocator",
        "InTreeCacheLocator",
        "UserWideCacheLocator",
        "IPythonCacheLocator",
        "ZipCacheLocator",
    ]  # fmt: skip
)


def use_keyed_numba_cache(index: CodeIndex, default_root: str | os.PathLike = ".snakemake/numba") -> Path:
    """Set ``NUMBA_CACHE_DIR`` (for this process and the jobs it starts) to :func:`numba_cache_dir`.

    The root is ``$HPU_NUMBA_CACHE_ROOT`` if set, else ``default_root`` (made absolute). The
    cached code is filed by its path inside the package (``NUMBA_CACHE_LOCATOR_CLASSES``,
    :mod:`hpu.numba_cache`), so copies of the same tree under one root share it. Takes effect
    in processes that import numba after the call.
    """
    root = os.path.abspath(os.environ.get("HPU_NUMBA_CACHE_ROOT") or default_root)  # set but empty: the default
    path = numba_cache_dir(index, root)
    os.environ["NUMBA_CACHE_DIR"] = str(path)
    os.environ["NUMBA_CACHE_LOCATOR_CLASSES"] = NUMBA_LOCATORS
    return path


def user_cache_dir() -> Path:
    """hpu's directory in the user's cache (``$XDG_CACHE_HOME/hpu``, else ``~/.cache/hpu``), outside any checkout."""
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "hpu"


def loaded_modules() -> list[str]:
    """The hpu modules imported in this process (what a results file was computed with)."""
    return sorted(n for n in sys.modules if n == PACKAGE or n.startswith(PACKAGE + "."))
