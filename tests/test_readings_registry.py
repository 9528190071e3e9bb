"""The readings registry (hpu.model.readings): one declaration per reading, used by the schema, the map and the model."""

import pandas as pd
import pytest

from hpu.config import ConfigError, apply_overrides, load_config, load_schema
from hpu.model import readings
from hpu.model.params import build_parameters


@pytest.mark.parametrize("r", readings.READINGS, ids=lambda r: r.name)
def test_every_option_builds_a_model_and_others_are_refused(base_config, r):
    """Each declared option is accepted by the parameter builder; an undeclared one is refused, naming the key."""
    for option in r.options:
        build_parameters(apply_overrides(base_config, {f"model.reading.{r.name}": option}))
    with pytest.raises(ConfigError, match=rf"model\.reading\.{r.name}"):
        load_config(overrides={f"model.reading.{r.name}": "no_such_option"})


def test_config_ships_the_registry_defaults(base_config):
    assert readings.default_reading(base_config) == readings.defaults()


def test_the_readings_map_axes_allow_the_declared_options():
    rm = load_schema()["properties"]["analysis"]["properties"]["stability"]["properties"]["readings_map"]
    for axis in readings.MAP_AXES:
        assert set(rm["properties"][axis]["items"]["enum"]) == set(readings.reading(axis).options)


def test_default_mask_follows_the_config(base_config):
    table = pd.DataFrame({"flux": ["printed", "closed_form", "closed_form"], "deadband": ["neglected"] * 3,
                          "inertia": ["J", "J", "base_power"], "derived": ["published"] * 3})  # fmt: skip
    assert readings.default_mask(table, base_config).tolist() == [False, True, False]
    other = apply_overrides(base_config, {"model.reading.flux": "printed"})
    assert readings.default_mask(table, other).tolist() == [True, False, False]


def test_mg_form_is_a_reading_of_the_parameters(base_config):
    """The printed closed form of M_G differs from the currents' by ~0.5 % at r = 0.0034 (balance module)."""
    from hpu.analysis.balance import solve_balance

    p = build_parameters(base_config)
    q = build_parameters(apply_overrides(base_config, {"model.reading.mg_form": "printed"}))
    assert (p.mg_form, q.mg_form) == ("currents", "printed")
    a, b = solve_balance(p.U_nom, p).mu_0, solve_balance(q.U_nom, q).mu_0
    assert a != b and abs(b - a) / a < 0.02
    assert solve_balance(p.U_nom, p, "printed").mu_0 == b


def test_unknown_reading_names_the_known_ones():
    with pytest.raises(KeyError, match="known: flux"):
        readings.reading("fluxx")
