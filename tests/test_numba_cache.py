"""numba's cache locator for hpu (hpu.numba_cache): copies of the package share compiled code."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from hpu.fingerprint import NUMBA_LOCATORS

ROOT = Path(__file__).resolve().parents[1]
#: prints the hpu imported and, for its integrator, numba's own subpath and hpu's
PROBE = """
import pathlib, hpu
from numba.core.caching import UserProvidedCacheLocator
from hpu.numba_cache import PackageRelativeLocator
src = str(pathlib.Path(hpu.__file__).parent / "analysis" / "integrator.py")
print(hpu.__file__, UserProvidedCacheLocator.get_suitable_cache_subpath(src),
      PackageRelativeLocator.get_suitable_cache_subpath(src))
"""


def _probe(pythonpath: Path, cwd: Path) -> list[str]:
    env = dict(os.environ, PYTHONPATH=str(pythonpath))
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=cwd, env=env, capture_output=True, text=True, check=True)
    return out.stdout.split()


def test_two_copies_of_the_package_file_their_code_under_one_subpath(tmp_path):
    """numba's own locator gives each copy its own directory; hpu's gives both the same one."""
    shutil.copytree(ROOT / "hpu", tmp_path / "copy" / "hpu", ignore=shutil.ignore_patterns("__pycache__"))
    here, ours_numba, ours = _probe(ROOT, tmp_path)
    there, copy_numba, copy = _probe(tmp_path / "copy", tmp_path)
    assert Path(there).is_relative_to(tmp_path / "copy") and Path(here).is_relative_to(ROOT)
    assert ours_numba != copy_numba
    assert ours == copy


def test_the_locator_list_is_hpus_then_numbas_defaults():
    """After hpu's locator (which replaces numba's UserProvidedCacheLocator) come numba's other defaults, in order."""
    from numba.core.caching import CacheImpl, UserProvidedCacheLocator

    defaults = [c.__name__ for c in CacheImpl._locator_classes]
    assert defaults[0] == UserProvidedCacheLocator.__name__
    assert NUMBA_LOCATORS.split(",") == ["hpu.numba_cache.PackageRelativeLocator", *defaults[1:]]
