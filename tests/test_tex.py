"""The LaTeX helpers, and the uniqueness of macro names across the stages' macro files."""

import re
from pathlib import Path

import pytest

from hpu.report.tex import TeX, fmt, macro_name, macros


def test_macro_names_are_letters_only():
    assert macro_name("hopf_1_gamma") == "hpuHopfOneGamma"
    assert macro_name("cycles hopf 2 period") == "hpuCyclesHopfTwoPeriod"
    assert re.fullmatch(r"hpu[A-Za-z]+", macro_name("a-b_c 12"))


def test_fmt():
    assert fmt(0.86321) == "0.8632"
    assert fmt(2.55e7) == "\\ensuremath{2.55\\times 10^{7}}"  # the printed J: no padded zero; math-safe in text
    assert fmt(float("nan")) == "--"


@pytest.mark.parametrize(
    "x, text",
    [
        (1e-4, "\\ensuremath{10^{-4}}"),
        (0.05, "0.05"),
        (50.0, "50"),
        (0.99996, "1.0000"),
        (1.0000001, "1.000"),
        (0.8776, "0.8776"),
        (9.99999e-8, "\\ensuremath{1.000\\times 10^{-7}}"),  # the mantissa rounds up to 10: one power up
    ],
)
def test_fmt_pads_no_zeros_of_exact_settings(x, text):
    """A setting such as 1e-4, 0.05 or 50 Hz prints as given; a rounded value keeps its digits."""
    assert fmt(x) == text


def test_macros_file():
    text = macros({"x_ad": 1.396, "name": "closed_form"})
    assert "\\newcommand{\\hpuXAd}{\\ensuremath{1.396}}" in text
    assert "\\newcommand{\\hpuName}{closed\\_form}" in text


#: template leftovers a referee flags in generated text: a count of zero
#: printed as a number, "(s)" plurals, yes/no slots, and digits padded beyond what the value says
LEFTOVERS = {
    "zero count": re.compile(r"(?<![\d.,])0 (?:points?|cases?|rows?|Bautin|oscillations?|intervals?|equilibri)"
                             r"|in 0 cases|: 0(?!\.?\d)"),
    "(s) plural": re.compile(r"[a-z]\(s\)"),
    "yes/no slot": re.compile(r"\((?:[a-z ]+): (?:yes|no)\)"),
    # a setting padded to four digits (0.05000, 1.000e-4, 50.00 Hz); a computed value shown with more
    # digits than printed, to show how it rounds (1.39600 in the derived-parameter table), is not one
    "padded digits": re.compile(r"(?<![\d.])0\.0*[1-9]0{3,}(?![\d])|(?<![\d.])\d\.0{2,}\\times|(?<![\d.])\d+\.0{2,}\s*Hz"),
}  # fmt: skip


def leftovers(text: str) -> list[str]:
    """The template leftovers in ``text``, as ``"kind: excerpt"``."""
    found = []
    for kind, pattern in LEFTOVERS.items():
        for m in pattern.finditer(text):
            found.append(f"{kind}: {text[max(m.start() - 40, 0) : m.end() + 20]!r}")
    return found


@pytest.mark.parametrize(
    "text, n",
    [
        ("Equilibria that failed: 0.", 1),
        ("at 0 Bautin points", 1),
        ("(closes in range: yes)", 1),
        ("found in 2 case(s)", 1),
        ("a step of $1.000\\times 10^{-4}$", 1),
        ("from 0.05000 to 1.5", 1),
        ("at 50.00 Hz", 1),
        ("no point failed; 10 points; 0.05 to 1.5; 1.0000 (0.99996 rounded); 0.8776; $10^{-4}$; 50 Hz; 0.1", 0),
    ],
)
def test_leftover_guard_sees_the_phrases_and_not_good_text(text, n):
    assert len(leftovers(text)) == n, leftovers(text)


def _generated_text(results: Path) -> str:
    return "\n".join(p.read_text() for p in sorted((results / "tex").glob("*.tex")))


@pytest.mark.e2e
def test_generated_tex_of_the_test_build_has_no_template_leftovers(e2e_build):
    """Every generated macro and table of the small build (tests/conftest.py's e2e_build)."""
    assert leftovers(_generated_text(e2e_build / "results")) == []


@pytest.mark.e2e
def test_generated_tex_of_the_test_build_covers_the_deadband_stage(e2e_build):
    """The small build writes the deadband section's macros and tables (a stage only a default build had),
    so the leftover check above covers them."""
    tex = e2e_build / "results" / "tex"
    assert all((tex / n).exists() for n in ("macros_deadband.tex", "deadband_fates.tex", "deadband_confirm.tex"))


def test_macros_escape_text_but_pass_tex_through():
    text = macros({"phrase": TeX(r"\emph{hidden} at $\gamma =$ $0.88$"), "plain": r"a_b \emph{x}"})
    assert r"\newcommand{\hpuPhrase}{\emph{hidden} at $\gamma =$ $0.88$}" in text
    assert r"\emph{x}" not in text.split(r"\hpuPlain")[1]  # ordinary strings are escaped


@pytest.mark.parametrize("x", [2.55e7, 7.451e-12, 0.8632, 1e-5])
def test_fmt_mathtext_parses_in_matplotlib(x):
    """Figure labels take numbers through fmt_mathtext: matplotlib's own mathtext parser must accept them
    (fmt's \\ensuremath form broke the homotopy figure)."""
    from matplotlib.mathtext import MathTextParser

    from hpu.report.tex import fmt_mathtext

    MathTextParser("path").parse(f"${fmt_mathtext(x, 3)}$")
