"""Atomic writing and checked reading of results files."""

import pandas as pd
import pytest

from hpu.io import ResultsFileError, atomic_path, read_table, write_csv


def test_failed_write_leaves_nothing(tmp_path):
    target = tmp_path / "a.csv"
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []


def test_stale_temporary_of_a_killed_writer_is_removed(tmp_path):
    (tmp_path / ".a.csv.xyz.csv").write_text("half")
    write_csv(pd.DataFrame({"x": [1.0]}), tmp_path / "a.csv")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv"]


def test_read_table_errors(tmp_path):
    with pytest.raises(ResultsFileError, match="does not exist"):
        read_table(tmp_path / "none.csv")
    bad = tmp_path / "bad.parquet"
    bad.write_bytes(b"not parquet")
    with pytest.raises(ResultsFileError, match="unreadable"):
        read_table(bad)
    ok = tmp_path / "ok.csv"
    write_csv(pd.DataFrame({"gamma": [1.0]}), ok)
    with pytest.raises(ResultsFileError, match=r"lacks column\(s\) \['theta'\]"):
        read_table(ok, required=("gamma", "theta"))


def test_csv_is_deterministic(tmp_path):
    df = pd.DataFrame({"x": [0.1 + 0.2, 1e-17, 12345.678901234]})
    write_csv(df, tmp_path / "a.csv")
    write_csv(df, tmp_path / "b.csv")
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
