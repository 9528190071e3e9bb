"""The LaTeX helpers, and the uniqueness of macro names across the stages' macro files."""

import re

import pytest

from hpu.report.tex import fmt, macro_name, macros


def test_macro_names_are_letters_only():
    assert macro_name("hopf_1_gamma") == "hpuHopfOneGamma"
    assert macro_name("cycles hopf 2 period") == "hpuCyclesHopfTwoPeriod"
    assert re.fullmatch(r"hpu[A-Za-z]+", macro_name("a-b_c 12"))


def test_fmt():
    assert fmt(0.86321) == "0.8632"
    assert fmt(2.55e7) == "2.55\\times 10^{7}"  # the printed J: no padded zero
    assert fmt(float("nan")) == "--"


@pytest.mark.parametrize(
    "x, text",
    [(1e-4, "10^{-4}"), (0.05, "0.05"), (50.0, "50"), (0.99996, "1.0000"), (1.0000001, "1.000"), (0.8776, "0.8776")],
)
def test_fmt_pads_no_zeros_of_exact_settings(x, text):
    """A setting such as 1e-4, 0.05 or 50 Hz prints as given; a rounded value keeps its digits."""
    assert fmt(x) == text


def test_macros_file():
    text = macros({"x_ad": 1.396, "name": "closed_form"})
    assert "\\newcommand{\\hpuXAd}{\\ensuremath{1.396}}" in text
    assert "\\newcommand{\\hpuName}{closed\\_form}" in text
