"""Shared fixtures: the default config and its parameters, the paper's source, the one e2e build."""

from __future__ import annotations

import copy
import os
from pathlib import Path

import pytest
import yaml

from hpu.fingerprint import CodeIndex, use_keyed_numba_cache

ROOT = Path(__file__).resolve().parents[1]
# numba's on-disk cache outside the checkout (tests never write into it), keyed by the compiled
# code and its callees, so a cache from another version of the code is never used; the e2e builds
# (scratch copies of the tree) share it (tests/e2e.py), as their code is the same
if "NUMBA_CACHE_DIR" not in os.environ:
    _cache_home = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    os.environ.setdefault("HPU_NUMBA_CACHE_ROOT", str(_cache_home / "hpu" / "numba"))
    use_keyed_numba_cache(CodeIndex())

from hpu.config import load_config  # noqa: E402  (after NUMBA_CACHE_DIR)
from hpu.model.params import build_parameters  # noqa: E402

#: the paper's LaTeX source (the seed); HPU_SEED_PAPER names it, else */shared/seed/ above the checkout
SEED_NAME = "000_b13cb6c54317f30a.txt"


class FrozenDict(dict):
    """A dict that refuses to change; ``copy.deepcopy`` gives a plain, mutable dict."""

    def _frozen(self, *args, **kwargs):
        raise TypeError("base_config is frozen (session-scoped): change a copy, the `config` fixture")

    __setitem__ = __delitem__ = __ior__ = clear = pop = popitem = setdefault = update = _frozen

    def __deepcopy__(self, memo):
        return {k: copy.deepcopy(v, memo) for k, v in self.items()}


class FrozenList(list):
    """A list that refuses to change; ``copy.deepcopy`` gives a plain, mutable list."""

    def _frozen(self, *args, **kwargs):
        raise TypeError("base_config is frozen (session-scoped): change a copy, the `config` fixture")

    __setitem__ = __delitem__ = __iadd__ = __imul__ = append = clear = extend = insert = pop = remove = _frozen
    reverse = sort = _frozen

    def __deepcopy__(self, memo):
        return [copy.deepcopy(v, memo) for v in self]


yaml.SafeDumper.add_representer(FrozenDict, yaml.representer.SafeRepresenter.represent_dict)
yaml.SafeDumper.add_representer(FrozenList, yaml.representer.SafeRepresenter.represent_list)


def freeze(node):
    """``node`` with every dict and list (recursively) frozen: :class:`FrozenDict`, :class:`FrozenList`."""
    if isinstance(node, dict):
        return FrozenDict({k: freeze(v) for k, v in node.items()})
    if isinstance(node, list):
        return FrozenList(freeze(v) for v in node)
    return node


@pytest.fixture(scope="session")
def base_config() -> dict:
    """The repository's config.yaml, validated and frozen (a test that changes it fails: use ``config``)."""
    return freeze(load_config())


@pytest.fixture()
def config(base_config) -> dict:
    """A fresh, mutable copy of the default config."""
    return copy.deepcopy(base_config)


@pytest.fixture(scope="session")
def params(base_config):
    """Parameters of the default readings."""
    return build_parameters(base_config)


#: the relative residual of a refined operating equilibrium, from config.yaml (``analysis.stability.residual_tol``)
RESIDUAL_TOL = float(load_config()["analysis"]["stability"]["residual_tol"])
#: the central-difference steps of a Hopf point's transversality and l1, from config.yaml
#: (``analysis.stability.hopf.h_transversal`` and ``h_forms``): ``find_hopf_points(..., **HOPF_STEPS)``
HOPF_STEPS = {k: float(load_config()["analysis"]["stability"]["hopf"][k]) for k in ("h_transversal", "h_forms")}


def with_reading(config: dict, **reading) -> dict:
    """A copy of ``config`` with some ``model.reading`` entries changed."""
    c = copy.deepcopy(config)
    c["model"]["reading"].update(reading)
    return c


def cli_run(capsys, *argv):
    """Run the hpu console script in-process: (exit code, stdout, stderr)."""
    from hpu.cli import main

    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="session")
def seed_paper() -> Path:
    """The paper's LaTeX source: $HPU_SEED_PAPER, else shared/seed/ beside an ancestor of the checkout.

    Skips (with the reason) only when it is truly absent; a wrong HPU_SEED_PAPER fails.
    """
    env = os.environ.get("HPU_SEED_PAPER")
    if env:
        if not Path(env).is_file():
            pytest.fail(f"HPU_SEED_PAPER={env!r} is not a file")
        return Path(env)
    for base in ROOT.parents:
        candidate = base / "shared" / "seed" / SEED_NAME
        if candidate.is_file():
            return candidate
    pytest.skip(f"the paper's source is absent: set HPU_SEED_PAPER to {SEED_NAME} (not in */shared/seed/ above {ROOT})")


@pytest.fixture(scope="session")
def repo_copy(tmp_path_factory) -> Path:
    """A scratch copy of the repository (tracked and new files), for runs that must not write into the checkout."""
    from .e2e import copy_repo

    return copy_repo(tmp_path_factory.mktemp("repo"))


def pytest_collection_modifyitems(items):
    """With pytest-xdist (``-n 2``), every test of the shared build runs on one worker, so it is built once.

    That includes tests that ask for the build at run time (``request.getfixturevalue("e2e_build")``,
    flagged by a ``needs_build`` parameter): one of them on the other worker built the small config a
    second time there (two e2e-build directories, one per worker, in the README test command).
    """
    for item in items:
        params = getattr(getattr(item, "callspec", None), "params", {})
        if "e2e_build" in getattr(item, "fixturenames", ()) or params.get("needs_build") is True:
            item.add_marker(pytest.mark.xdist_group("e2e_build"))


@pytest.fixture(scope="session")
def e2e_build(tmp_path_factory) -> Path:
    """The ONE clean build of ``tests/config.test.yaml`` that the end-to-end tests share (a scratch copy).

    Tests that change files work on a copy of it (:func:`tests.e2e.copy_build`).
    """
    from .e2e import copy_repo, snakemake

    reuse = os.environ.get("HPU_E2E_BUILD")  # a developer's shortcut to re-run one e2e test; CI never sets it
    if reuse:
        return Path(reuse)
    work = copy_repo(tmp_path_factory.mktemp("e2e-build"))
    snakemake(work)
    return work
