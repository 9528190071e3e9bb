"""Start-vector readings (issue 13 item 4): bad input is named."""

from __future__ import annotations

import pytest

from hpu.analysis.start_vector import start_outcomes
from hpu.config import load_config


def test_a_start_of_the_wrong_length_is_named():
    config = load_config()
    config["analysis"]["start_vector"] = {"readings": {"short": [0.0, 1.0]}}
    with pytest.raises(ValueError, match="analysis.start_vector.readings.short"):
        start_outcomes(config)
