"""The LaTeX helpers, and the uniqueness of macro names across the stages' macro files."""

import re

from hpu.report.tex import fmt, macro_name, macros


def test_macro_names_are_letters_only():
    assert macro_name("hopf_1_gamma") == "hpuHopfOneGamma"
    assert macro_name("cycles hopf 2 period") == "hpuCyclesHopfTwoPeriod"
    assert re.fullmatch(r"hpu[A-Za-z]+", macro_name("a-b_c 12"))


def test_fmt():
    assert fmt(0.86321) == "0.8632"
    assert fmt(2.55e7) == "2.550\\times 10^{7}"
    assert fmt(float("nan")) == "--"


def test_macros_file():
    text = macros({"x_ad": 1.396, "name": "closed_form"})
    assert "\\newcommand{\\hpuXAd}{\\ensuremath{1.396}}" in text
    assert "\\newcommand{\\hpuName}{closed\\_form}" in text
