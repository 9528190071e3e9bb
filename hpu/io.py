"""Atomic, deterministic writing and checked reading of results files.

Every output is written to a temporary file in the target directory and renamed
into place, so an interrupted run never leaves a half-written file behind.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

import pandas as pd


class ResultsFileError(ValueError):
    """A results file is missing, unreadable or lacks required columns."""


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str | None = None):
    """Yield a temporary path beside ``path``; rename it to ``path`` on success.

    On an exception the temporary file is removed and ``path`` is left untouched. A
    temporary file left by a writer that was killed (SIGKILL) is removed by the next
    writer of the same output.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    for stale in path.parent.glob(f".{path.name}.*"):  # left by a killed writer of this same output
        stale.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix or path.suffix)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the file ordinary permissions
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def write_text(text: str, path: str | os.PathLike) -> None:
    """Write ``text`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_csv(df: pd.DataFrame, path: str | os.PathLike, float_format: str = "%.10g") -> None:
    """Write a table as CSV atomically, with a fixed float format (byte-identical re-runs)."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")


def write_parquet(df: pd.DataFrame, path: str | os.PathLike) -> None:
    """Write a large table (time series) as Parquet atomically, without volatile metadata."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False).replace_schema_metadata(None)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")


def read_table(path: str | os.PathLike, required: tuple[str, ...] = ()) -> pd.DataFrame:
    """Read a CSV or Parquet results file and check that ``required`` columns exist.

    Raises :class:`ResultsFileError` naming the file and what is wrong.
    """
    path = Path(path)
    if not path.exists():
        raise ResultsFileError(f"results file {str(path)!r} does not exist")
    try:
        df = pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path)
    except Exception as exc:  # pandas/pyarrow raise many types for corrupt input
        raise ResultsFileError(f"results file {str(path)!r} is unreadable: {type(exc).__name__}: {exc}") from None
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise ResultsFileError(f"results file {str(path)!r} lacks column(s) {missing}; it has {list(df.columns)}")
    return df
