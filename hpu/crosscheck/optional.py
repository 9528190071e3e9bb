"""Optional cross-checks (AUTO-07p, ANDES): whether the report includes one.

Each optional tool says why it cannot run here (its ``missing_reason``: ``None`` when it can);
the setting ``analysis.<tool>.in_report`` is ``True``, ``False`` or ``"auto"``. The checks look
for the tools without importing the cross-checks (the Snakefile asks them at every invocation).
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from importlib.util import find_spec
from pathlib import Path

#: Debian's location of AUTO-07p (package auto-07p); $AUTO_DIR overrides it.
DEFAULT_AUTO_DIR = "/usr/lib/auto-07p"


def report_includes(setting: bool | str, missing_reason: Callable[[], str | None]) -> bool:
    """Whether the report includes an optional cross-check.

    ``True``/``False`` as given; ``"auto"`` when the tool is installed (``missing_reason()`` is ``None``).
    """
    if setting == "auto":
        return missing_reason() is None
    return bool(setting)


def auto_dir() -> Path:
    """AUTO-07p's installation directory: $AUTO_DIR, else Debian's /usr/lib/auto-07p."""
    return Path(os.environ.get("AUTO_DIR", DEFAULT_AUTO_DIR))


def auto07p_missing_reason() -> str | None:
    """Why the AUTO-07p cross-check cannot run here (``None`` if AUTO-07p and gfortran are present)."""
    if shutil.which("gfortran") is None:
        return "gfortran is not on PATH (apt-get install gfortran)"
    libs = sorted((auto_dir() / "lib").glob("*.o"))
    if not libs:
        return f"AUTO-07p's library objects are not in {auto_dir() / 'lib'} (apt-get install auto-07p, or set AUTO_DIR)"
    return None


def auto07p_in_report(setting: bool | str) -> bool:
    """Whether the report includes the AUTO-07p cross-check: ``analysis.auto07p.in_report``.

    ``True``/``False`` as given; ``"auto"`` when AUTO-07p and gfortran are installed.
    """
    return report_includes(setting, auto07p_missing_reason)


def andes_missing_reason() -> str | None:
    """Why the ANDES cross-check cannot run here (``None`` if ANDES is installed; found without importing it)."""
    if find_spec("andes") is None:
        return "ANDES is not installed; pip install 'andes>=2.0' (it is in the 'test' extra)"
    return None


def andes_in_report(setting: bool | str) -> bool:
    """Whether the report includes the cross-check: ``analysis.andes.in_report`` (``"auto"``: if ANDES is installed)."""
    return report_includes(setting, andes_missing_reason)
