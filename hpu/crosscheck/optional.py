"""Optional cross-checks (AUTO-07p, ANDES): whether the report includes one.

Each optional tool says why it cannot run here (its ``missing_reason``: ``None`` when it can);
the setting ``analysis.<tool>.in_report`` is ``True``, ``False`` or ``"auto"``.
"""

from __future__ import annotations

from collections.abc import Callable


def report_includes(setting: bool | str, missing_reason: Callable[[], str | None]) -> bool:
    """Whether the report includes an optional cross-check.

    ``True``/``False`` as given; ``"auto"`` when the tool is installed (``missing_reason()`` is ``None``).
    """
    if setting == "auto":
        return missing_reason() is None
    return bool(setting)
