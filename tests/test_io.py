"""Atomic writing and checked reading of results files."""

import json
import shutil

import pandas as pd
import pytest

from hpu.fingerprint import CodeIndex, package_root
from hpu.io import (
    ResultsFileError,
    atomic_path,
    read_table,
    sidecar_path,
    stale_results,
    write_csv,
    write_parquet,
)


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
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "a.csv.meta.json"]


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


HOPF = pd.DataFrame({"gamma": [0.857, 0.897], "omega": [3.1, 3.3], "criticality": ["supercritical", "supercritical"]})


def test_sidecar_records_rows_and_checksum(tmp_path):
    import hashlib

    f = tmp_path / "hopf_points.csv"
    write_csv(HOPF, f)
    meta = json.loads(sidecar_path(f).read_text())
    assert meta["rows"] == 2
    assert meta["sha256"] == hashlib.sha256(f.read_bytes()).hexdigest()
    assert "hpu.io" in meta["code"]["modules"]
    assert pd.read_csv(f).equals(HOPF)  # the data file itself is plain CSV


def test_row_cut_in_the_middle_fails_naming_the_file(tmp_path):
    """Issue: a CSV truncated in the middle of row 2 was read as a row of NaN."""
    f = tmp_path / "hopf_points.csv"
    write_csv(HOPF, f)
    text = f.read_text()
    f.write_text(text[: text.rindex(",")])  # cut inside the last row
    with pytest.raises(ResultsFileError, match=r"hopf_points\.csv.*does not match its sidecar"):
        read_table(f)
    sidecar_path(f).unlink()  # without the sidecar the short row itself is caught
    with pytest.raises(ResultsFileError, match=r"hopf_points\.csv.*line 3 has 2 field\(s\), the header 3"):
        read_table(f)


def test_parquet_edited_after_writing_fails(tmp_path):
    f = tmp_path / "orbits.parquet"
    write_parquet(HOPF, f)
    assert len(read_table(f)) == 2
    write_parquet(HOPF.iloc[:1], tmp_path / "other.parquet")
    shutil.copy(tmp_path / "other.parquet", f)  # replaced behind the writer's back
    with pytest.raises(ResultsFileError, match="orbits.parquet.*does not match its sidecar"):
        read_table(f)


def test_check_fresh_lists_results_of_changed_code(tmp_path):
    """A results file written with hpu.io is stale once a module it was written with changes."""
    results = tmp_path / "results"
    write_csv(HOPF, results / "stability" / "hopf_points.csv")
    tree = tmp_path / "copy" / "hpu"
    shutil.copytree(package_root(), tree, ignore=shutil.ignore_patterns("__pycache__"))
    assert stale_results(results, CodeIndex(tree)) == []
    io_py = tree / "io.py"
    io_py.write_text(io_py.read_text() + "\n# edited\n")
    stale = stale_results(results, CodeIndex(tree))
    assert [s["path"] for s in stale] == [str(results / "stability" / "hopf_points.csv")]
    assert stale[0]["recorded"] != stale[0]["current"]
