"""Chunks of a sweep (hpu.analysis.sweeps)."""

import pytest

from hpu.analysis.sweeps import chunk_indices


@pytest.mark.parametrize("n_tasks, n_chunks", [(17, 4), (10, 3), (5, 7), (0, 2)])
def test_chunks_partition_the_tasks(n_tasks, n_chunks):
    chunks = [chunk_indices(n_tasks, n_chunks, c) for c in range(n_chunks)]
    assert sorted(i for c in chunks for i in c) == list(range(n_tasks))
    sizes = [len(c) for c in chunks]
    assert max(sizes) - min(sizes) <= 1  # round robin: balanced


def test_chunk_outside_the_range_names_the_key():
    with pytest.raises(ValueError, match=r"analysis.map2d.chunks: chunk 3 is outside 0..2"):
        chunk_indices(10, 3, 3, "analysis.map2d.chunks")
