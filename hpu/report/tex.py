"""Writing numbers and tables for the LaTeX report.

No number is typed into the ``.tex`` by hand: the pipeline writes macro files
(``\\newcommand``) and ``tabular`` bodies with these helpers.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

_TEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


class TeX(str):
    """A macro value that is LaTeX already: :func:`macros` passes it through unescaped."""


def escape(text: str) -> str:
    """Escape LaTeX special characters in plain text."""
    return "".join(_TEX_SPECIAL.get(c, c) for c in str(text))


def fmt(x, digits: int = 4) -> str:
    """A number with ``digits`` significant digits, safe in text and in math mode alike.

    Plain decimals are bare (``0.8632``); a power of ten is wrapped in ``\\ensuremath``
    (``\\ensuremath{7.451\\times 10^{-12}}``), so the same text works inside ``$...$``, in a
    macro and in running text: which form a value takes depends on its size, and a sentence
    that received a decimal for one T_c must not break for another (issue 31, item 11).
    """
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "--"
    if isinstance(x, str):
        return escape(x)
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if x == 0.0:
        return "0"
    exp = int(math.floor(math.log10(abs(x))))
    if -3 <= exp < 6:
        return _unpad(f"{x:.{max(digits - 1 - exp, 0)}f}", x)
    mant = x / 10**exp
    if abs(float(f"{mant:.{digits - 1}f}")) >= 10.0:  # 9.9999e-8 rounds to 10.000: one power up, 1.000e-7
        exp += 1
        mant = x / 10**exp
    text = _unpad(f"{mant:.{digits - 1}f}", mant)
    power = f"{text}\\times 10^{{{exp}}}" if text != "1" else f"10^{{{exp}}}"
    return TeX(f"\\ensuremath{{{power}}}")  # LaTeX already: macros() passes it through


_ENSUREMATH = "\\ensuremath{"


def fmt_mathtext(x, digits: int = 4) -> str:
    """:func:`fmt` for use inside ``$...$`` of a matplotlib label: mathtext has no ``\\ensuremath``.

    >>> print(fmt_mathtext(2.55e7, 3))
    2.55\\times 10^{7}
    """
    text = fmt(x, digits)
    return text[len(_ENSUREMATH) : -1] if text.startswith(_ENSUREMATH) else text


def _unpad(text: str, x: float) -> str:
    """Drop trailing zeros that carry no information: only where the number is exactly what the
    shorter text says (a setting such as 1e-4 or 0.05; a rounded 0.99996 stays 1.0000)."""
    if "." not in text:
        return text
    short = text.rstrip("0").rstrip(".")
    # rel_tol 1e-12: the same number up to round-off, not a setting
    return short if math.isclose(float(short), x, rel_tol=1e-12, abs_tol=0.0) else text


def num(x: float, digits: int = 4) -> str:
    """A number for the audit table: ``digits`` significant digits, trailing zeros dropped."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    x = float(x)
    if x == 0:
        return "0"
    exp = int(math.floor(math.log10(abs(x))))
    if -3 <= exp < 6:
        text = f"{x:.{max(digits - 1 - exp, 0)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    mant = f"{x / 10**exp:.{digits - 1}f}".rstrip("0").rstrip(".")
    return f"{mant}e{exp}"


_NUMBER_WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
                 "eleven", "twelve")  # fmt: skip


def count_word(n: int) -> str:
    """A count in words up to twelve (as a journal prints it), in digits above; zero is "no"."""
    return _NUMBER_WORDS[n] if 0 <= n < len(_NUMBER_WORDS) else str(n)


def count_noun(n: int, singular: str, plural: str) -> str:
    """ "no case", "one case", "two cases", "14 cases": a count that reads well, zero included."""
    return f"{count_word(int(n))} {singular if int(n) == 1 else plural}"


def count_phrases(values: dict, keys, noun: tuple[str, str]) -> dict[str, str]:
    """``{key + " phrase": "no grid point" | "one grid point" | ...}`` for the counts ``values[key]``."""
    return {f"{k} phrase": count_noun(int(values[k]), *noun) for k in keys if k in values}


def macro_name(name: str) -> str:
    """A valid LaTeX macro name from an identifier: letters only, prefixed ``hpu``.

    Digits and separators become CamelCase words (``hopf_gamma_1`` -> ``hpuHopfGammaOne``).
    """
    words = {"0": "Zero", "1": "One", "2": "Two", "3": "Three", "4": "Four", "5": "Five",
             "6": "Six", "7": "Seven", "8": "Eight", "9": "Nine"}  # fmt: skip
    parts = re.split(r"[^A-Za-z0-9]+", name)
    out = "hpu"
    for part in parts:
        for chunk in re.findall(r"[A-Za-z]+|[0-9]", part):
            out += words.get(chunk, chunk[:1].upper() + chunk[1:])
    return out


def macros(values: dict[str, object], digits: int = 4) -> str:
    """A macro file: one ``\\newcommand`` per entry, numbers formatted with :func:`fmt`;
    strings are escaped unless they are :class:`TeX` or start with ``$``."""
    lines = ["% generated by hpu; do not edit"]
    for name, value in values.items():
        if isinstance(value, str):
            body = value if isinstance(value, TeX) or value.startswith("$") else escape(value)
        else:
            text = fmt(value, digits)
            body = text if text.startswith("\\ensuremath") else f"\\ensuremath{{{text}}}"
        lines.append(f"\\newcommand{{\\{macro_name(name)}}}{{{body}}}")
    return "\n".join(lines) + "\n"


def tabular(
    df: pd.DataFrame, columns: dict[str, str], align: str | None = None, digits: int = 4, math_cols=(), raw_cols=()
) -> str:
    """A ``tabular`` (booktabs) from ``df``.

    Parameters
    ----------
    columns : dict
        Column of ``df`` -> header text (LaTeX allowed in headers).
    math_cols : iterable of str
        Columns whose formatted numbers are set in math mode.
    raw_cols : iterable of str
        Columns holding LaTeX, passed through unescaped.
    """
    align = align or "l" * len(columns)
    lines = [f"\\begin{{tabular}}{{{align}}}", "\\toprule", " & ".join(columns.values()) + r" \\", "\\midrule"]
    for _, row in df.iterrows():
        cells = []
        for col in columns:
            v = row[col]
            if col in raw_cols:
                cell = str(v)
            else:
                cell = escape(v) if isinstance(v, str) else fmt(v, digits)
            if not isinstance(v, str) and cell.startswith(_ENSUREMATH):  # a power of ten: in $...$, as before
                cell = f"${cell[len(_ENSUREMATH) : -1]}$"
            elif not isinstance(v, str) and col in math_cols:
                cell = f"${cell}$"
            cells.append(cell)
        lines.append(" & ".join(cells) + r" \\")
    lines += ["\\bottomrule", "\\end{tabular}"]
    return "\n".join(lines) + "\n"


def longtable_head(widths, caption: str, label: str, head: str) -> list[str]:
    """The opening lines of a ``longtable`` of ragged-right ``p`` columns (fractions of the line
    width), with its caption, label and a header repeated on every page."""
    spec = "".join(rf">{{\raggedright\arraybackslash}}p{{{w}\linewidth}}" for w in widths)
    return [
        r"\begin{longtable}{@{}" + spec + "@{}}",
        rf"\caption{{{caption}}}\label{{{label}}}\\",
        r"\toprule",
        head,
        r"\midrule",
        r"\endfirsthead",
        r"\toprule",
        head,
        r"\midrule",
        r"\endhead",
        r"\bottomrule",
        r"\endfoot",
    ]
