"""Parameter tables (Tables 1, 2, the derived list, the assumptions): content and presentation."""

from __future__ import annotations

import math

import pytest

from hpu.config import load_config
from hpu.report.tables import derived_parameters, derived_tex, group_table, group_tex, printed_number, texify


@pytest.fixture(scope="module")
def config():
    return load_config()


def test_derived_csv_columns_unchanged(config):
    df = derived_parameters(config)
    assert list(df.columns) == ["name", "unit", "formula", "published", "computed", "rel_error", "status"]


def test_derived_values_independent(config):
    """The computed column against the paper's formulas typed out here from Table 1."""
    g = {k: e["value"] for k, e in config["parameters"]["generator"].items()}
    w0 = 2 * math.pi * 142.8 / 60
    x_ad, x_aq = g["x_d"] - g["x_s"], g["x_q"] - g["x_s"]
    x_r = x_ad**2 / (g["x_d"] - g["x_d_p"])
    x_rd = x_ad + 1 / (1 / (g["x_d_pp"] - g["x_s"]) - 1 / x_ad - 1 / (x_r - x_ad))
    x_rq = x_aq + 1 / (1 / (g["x_q_pp"] - g["x_s"]) - 1 / x_aq)
    expect = {
        "omega_0": w0,
        "x_ad": x_ad,
        "x_aq": x_aq,
        "x_r": x_r,
        "x_rd": x_rd,
        "x_rq": x_rq,
        "r_rq": (x_rq * g["x_q"] - x_aq**2) / (w0 * g["x_q"] * g["T_q_pp"]),
    }
    df = derived_parameters(config).set_index("name")
    for name, value in expect.items():
        assert df.loc[name, "computed"] == pytest.approx(value, rel=1e-12), name


def test_derived_status_recomputed(config):
    """A row says reproduced iff the computed value rounds to the printed digits."""
    for _, r in derived_parameters(config).iterrows():
        text = f"{r['published']:.10g}"
        decimals = len(text.split(".")[1]) if "." in text else 0
        rounds = abs(r["computed"] - r["published"]) <= 0.5 * 10**-decimals * (1 + 1e-9)
        assert (r["status"] == "reproduced") == rounds, r["name"]


def test_derived_tex_uses_symbols(config):
    tex = derived_tex(derived_parameters(config))
    for sym in (r"$x_{ad}$", r"$x_{rd}$", r"$T_{rq}$", r"$\omega_0$", r"$x_{d}''$"):
        assert sym in tex
    assert r"x\_ad" not in tex  # no escaped plain identifiers left
    assert "$0.1246$" in tex and "$0.671277$" in tex  # printed digits, computed with two more


def test_group_tables(config):
    t1 = group_table(config, ("generator",), False)
    assert "T_q_pp" not in set(t1["name"])  # an assumption, not Table 1
    assert {"r", "x_d", "J", "E_r"} <= set(t1["name"])
    tex = group_tex(t1, with_note=False)
    assert r"$2.55\times 10^{7}$" in tex and "$0.0034$" in tex
    assumed = group_table(config, ("generator", "turbine", "governor", "base"), True)
    assert {"T_q_pp", "sigma", "T_c", "S_b"} <= set(assumed["name"])
    assert "assumption:" not in group_tex(assumed, with_note=True)


@pytest.mark.parametrize(
    ("text", "tex"),
    [
        ("x_ad", "$x_{ad}$"),
        ("psi_rq^st", r"$\Psi_{rq}^{st}$"),
        ("theta_D", r"$\theta_{\Delta}$"),
        ("T_d''", "$T_{d}''$"),
        ("m^3/s", "m$^{3}$/s"),
        ("penstock_length", r"penstock\_length"),
        ("2 pi f", r"2 $\pi$ f"),
        ("±0.005", r"$\pm$0.005"),
        # formulas become one math expression: a minus sign, a root, an arrow, never ASCII
        ("x_d - x_s", "$x_{d} - x_{s}$"),
        ("C = S/sqrt(rho)", r"$C = S/\sqrt{\rho}$"),
        ("Q_st = C mu sqrt(p_u - p_l) reaches", r"$Q_{st} = C \mu \sqrt{p_{u} - p_{l}}$ reaches"),
        ("with mu_D -> -mu_D (row 9)", r"with $\mu_{\Delta} \to -\mu_{\Delta}$ (row 9)"),
        ("j_2,9 and j_92 = 1/T_c", r"$j_{2,9}$ and $j_{92} = 1/T_{c}$"),
    ],
)
def test_texify(text, tex):
    assert texify(text) == tex


def test_printed_number():
    assert printed_number(192.0) == "$192$"
    assert printed_number(0.002) == "$0.002$"
    assert printed_number(2.7e6) == r"$2.7\times 10^{6}$"
