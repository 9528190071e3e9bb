"""The starts of the hidden-oscillation search (hpu.analysis.hidden) and its typed settings."""

import numpy as np

from hpu.analysis.hidden import HiddenSettings, hidden_initial_conditions, hidden_tasks


def test_settings_and_mapping_give_the_same_starts(base_config, params):
    """The typed settings and the plain mapping (how other analyses call it) name the same starts."""
    hs = HiddenSettings.from_config(base_config)
    mapping = {"s_offsets": list(hs.s_offsets), "manifold_offset": hs.manifold_offset, "state_scale": hs.state_scale}
    a = hidden_initial_conditions(0.92, params, hs, hs.paper_start, [])
    b = hidden_initial_conditions(0.92, params, mapping, hs.paper_start, [])
    assert [(n, near) for n, near, _ in a] == [(n, near) for n, near, _ in b]
    assert all(np.array_equal(x, y) for (_, _, x), (_, _, y) in zip(a, b, strict=True))
    assert hs.tasks() == hidden_tasks(base_config)
