"""No solver tolerance typed into the code of the stages that read theirs from config.yaml (issue 30).

CONTRIBUTING: config.yaml is the single source of numbers; each analysis reads its settings through
its settings dataclass, with no default of its own. :data:`CONFIGURED` lists the functions whose
tolerances were moved to config.yaml; :func:`typed_tolerances` reads them with ``ast``.
"""

from __future__ import annotations

import ast
import sys
import tokenize
from pathlib import Path

import pytest

HPU = Path(__file__).resolve().parents[1] / "hpu"


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), filename=str(path))


#: functions whose solver tolerances come from config.yaml (issue 30): none of them has a numeric default
#: argument or a float literal below 1e-3 (a tolerance typed in) in its body
CONFIGURED = {
    "analysis/codim2.py": (
        "correct",
        "refine_event",
        "start_point",
        "from_config",
        "continue_direction",
        "lyapunov",
        "_dedupe",
        "hopf_curve",
        "codim2_tables",
    ),
    "analysis/homotopy.py": ("_start", "homotopy_settings", "homotopy_branches", "grid_windows"),
    # the refined operating point and the one Hopf search take the residual tolerance of the refinement
    # (analysis.stability.residual_tol) from their caller: no default (residual_tol=None is the closed form)
    "analysis/operating.py": ("operating_point",),
    "analysis/hopf.py": ("critical_real_part", "scan_critical", "hopf_points", "unstable_verdicts"),
    "analysis/readings_map.py": (
        "evaluation_point",
        "evaluation_points",
        "stability_scan",
        "run_cases",
        "run_case",
        "hopf_window",
        "calibrate_T_c",
        "sign_flip_candidates",
        "peak_real_part",
        "vanishing_T_c",
        "calibration_table",
    ),
    "analysis/consistent.py": ("max_real_part", "equilibrium_scan", "instability_interval_rows", "comparison_tables"),
    "crosscheck/auto_codim2.py": ("auto_hopf_curve",),
    "crosscheck/auto07p/continuation.py": ("continue_equilibria", "continue_cycles"),
    "crosscheck/auto_elastic.py": ("elastic_hopf_table", "elastic_auto_macros"),
    "crosscheck/auto07p/crosscheck.py": (
        "reference_orbit",
        "crosscheck",
        "critical_eigenvalue",
        "reference_hopf_points",
        "crosscheck_tables",
        "_summary",
    ),
}


#: AUTO-07p's numerical constants (mesh, steps, tolerances, step limits): a number typed into a run's constants
#: is a setting of config ``analysis.auto07p`` (issue 30)
AUTO_SETTINGS = ("NTST", "NCOL", "DS", "DSMIN", "DSMAX", "NMX", "EPSL", "EPSU", "EPSS")


def comments(path: Path) -> dict[int, str]:
    """The comment of each line of ``path`` that has one."""
    with path.open() as fh:
        return {t.start[0]: t.string for t in tokenize.generate_tokens(fh.readline) if t.type == tokenize.COMMENT}


def said_round_off(notes: dict[int, str], line: int) -> bool:
    """A comment on ``line`` or the line above says the number there is a round-off guard, not a setting."""
    return any("round-off" in notes.get(k, "") for k in (line, line - 1))


def typed_tolerances(rel: str, names: tuple[str, ...]) -> list[str]:
    """``name: what`` of each numeric default argument, float literal below 1e-3 (unless a comment says it
    is a round-off guard) and AUTO constant (:data:`AUTO_SETTINGS`) given a number in the functions
    ``names`` of ``hpu/<rel>`` (docstrings aside), and module-level numeric constants named like a tolerance."""
    tree, out, notes = _tree(HPU / rel), [], comments(HPU / rel)
    for node in tree.body:  # SHOOTING_RTOL = 1e-12, STOP_MARGIN = 1e-3, TOLERANCES = {"period": 1e-6} and the like
        numbers = isinstance(node, ast.Assign) and isinstance(node.value, ast.Dict) and node.value.values
        if numbers and all(isinstance(v, ast.Constant) and isinstance(v.value, float) for v in node.value.values):
            node = ast.Assign(targets=node.targets, value=ast.Constant(ast.unparse(node.value)))
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.Constant):
            for t in node.targets:
                if isinstance(t, ast.Name) and any(k in t.id for k in ("TOL", "RESIDUAL", "MARGIN")):
                    out.append(f"module constant {t.id} = {node.value.value!r}")
    for fn in ast.walk(tree):
        if not (isinstance(fn, ast.FunctionDef) and fn.name in names):
            continue
        args = fn.args.posonlyargs + fn.args.args
        defaults = list(zip(args[len(args) - len(fn.args.defaults) :], fn.args.defaults, strict=True))
        defaults += [(a, d) for a, d in zip(fn.args.kwonlyargs, fn.args.kw_defaults, strict=True) if d is not None]
        for arg, d in defaults:  # a number, not a position (``index``)
            if isinstance(d, ast.Constant) and isinstance(d.value, (int, float)) and not isinstance(d.value, bool):
                if arg.arg not in ("index",):
                    out.append(f"{fn.name}: default {arg.arg}={d.value!r}")
        for node in ast.walk(fn):
            if isinstance(node, ast.Constant) and isinstance(node.value, float) and 0 < abs(node.value) < 1e-3:
                if not said_round_off(notes, node.lineno):
                    out.append(f"{fn.name}: literal {node.value!r}")
            if isinstance(node, ast.keyword) and node.arg in AUTO_SETTINGS:
                v = node.value.operand if isinstance(node.value, ast.UnaryOp) else node.value
                if isinstance(v, ast.Constant):
                    out.append(f"{fn.name}: AUTO {node.arg}={v.value!r}")
    return out


@pytest.mark.parametrize("rel", sorted(CONFIGURED))
def test_no_tolerance_is_typed_in(rel):
    assert (HPU / rel).exists(), rel
    found = typed_tolerances(rel, CONFIGURED[rel])
    assert not found, f"hpu/{rel}: {found} (read them from config.yaml through the stage's settings)"


#: where every number below 1e-11 is a round-off guard (a setting that small would be one): the layers that
#: compute and report; hpu/model is left out (its complex steps and fsolve tolerance, issue 30's remainder)
ROUND_OFF_SCOPE = ("analysis", "crosscheck", "report")


def unexplained_tiny_literals() -> list[str]:
    """``path:line value`` of each number 0 < x <= 1e-11 in :data:`ROUND_OFF_SCOPE` that no comment on its
    line or the line above calls a round-off guard (a complex step, a division guard, Brent to round-off)."""
    out = []
    for path in sorted(p for d in ROUND_OFF_SCOPE for p in (HPU / d).rglob("*.py")):
        notes = comments(path)
        with path.open() as fh:
            for t in tokenize.generate_tokens(fh.readline):
                if t.type == tokenize.NUMBER and not t.string.endswith(("j", "J")):
                    v = float(t.string.replace("_", "")) if not t.string.startswith("0x") else 1.0
                    if 0 < v <= 1e-11 and not said_round_off(notes, t.start[0]):
                        out.append(f"{path.relative_to(HPU.parent)}:{t.start[0]} {t.string}")
    return out


def test_tiny_numbers_are_round_off_guards_and_say_so():
    """A number this small is not a setting (a setting lives in config.yaml): each says why it is typed in."""
    assert not unexplained_tiny_literals()


def test_the_round_off_scan_finds_numbers():
    """Not vacuous: the scan sees the complex steps and Brent tolerances it exempts."""
    found = []
    for path in (HPU / "analysis" / "harmonic.py", HPU / "analysis" / "balance.py"):
        with path.open() as fh:
            found += [t.string for t in tokenize.generate_tokens(fh.readline) if t.type == tokenize.NUMBER]
    assert {"1e-30", "1e-14"} <= set(found)


# ---------------------------------------------------------------------------------------------------------
# no numeric default in a public signature of the layers that compute (issue 30, "Settings defaults")
# ---------------------------------------------------------------------------------------------------------

#: the layers whose public functions take every setting from their caller (config.yaml through a stage's view)
SIGNATURE_SCOPE = ("analysis", "crosscheck", "model")

#: numeric defaults that are not settings: a count of threads (no result depends on it), a position, the
#: structure or identity of a case, a unit, a sentinel
NOT_SETTINGS = {
    "analysis/codim2.py:start_point:index": "the position of the Hopf point a curve starts from",
    "analysis/codim2.py:hopf_curve:index": "the position of the Hopf point a curve starts from",
    "analysis/elastic.py:elastic:factor": "the identity: the wave speed of the parameters as given",
    "analysis/linear.py:state_scale:floor": "the scaling max(|x_k|, 1) of every Newton and form in hpu (a method)",
    "analysis/integrator.py:integrate:h0": "0 means: the integrator chooses its first step (a sentinel)",
    "model/consistent.py:rated_operating_point:U": "the network voltage of 1 p.u. (a unit, not a setting)",
    "model/states.py:n_states:n_sections": "the rigid column's one section (the structure of the default model)",
    "model/states.py:state_names:n_sections": "the rigid column's one section (the structure of the default model)",
}


def numeric_defaults(rel: str) -> list[str]:
    """``path:function:argument`` of each numeric default (not a boolean) of a public function (its name
    without a leading underscore, methods included) of ``hpu/<rel>``; ``threads`` aside (a count of workers)."""
    out = []
    for fn in ast.walk(_tree(HPU / rel)):
        if not isinstance(fn, ast.FunctionDef) or fn.name.startswith("_"):
            continue
        args = fn.args.posonlyargs + fn.args.args
        pairs = list(zip(args[len(args) - len(fn.args.defaults) :], fn.args.defaults, strict=True))
        pairs += [(a, d) for a, d in zip(fn.args.kwonlyargs, fn.args.kw_defaults, strict=True) if d is not None]
        for arg, d in pairs:
            v = d.operand if isinstance(d, ast.UnaryOp) else d
            number = isinstance(v, ast.Constant) and isinstance(v.value, (int, float)) and not isinstance(v.value, bool)
            if number and arg.arg != "threads":
                out.append(f"{rel}:{fn.name}:{arg.arg}")
    return out


def signature_defaults() -> set[str]:
    """:func:`numeric_defaults` of every module of :data:`SIGNATURE_SCOPE`."""
    files = sorted(p for d in SIGNATURE_SCOPE for p in (HPU / d).rglob("*.py"))
    return {k for p in files for k in numeric_defaults(str(p.relative_to(HPU)))}


def test_no_public_function_has_a_numeric_default():
    """A setting is read from config.yaml and passed in: a public function of analysis, crosscheck or model with a
    numeric default is one that is not (issue 30), unless it is listed as no setting."""
    found = signature_defaults()
    assert not found - set(NOT_SETTINGS), "numeric defaults: pass the value from config.yaml"
    assert not set(NOT_SETTINGS) - found, "stale entries: the default is gone, drop it from the list"


def test_the_signature_scan_sees_defaults(tmp_path, monkeypatch):
    """Not vacuous: a numeric default re-introduced into a Hopf search is found (the one issue 30 moved)."""
    monkeypatch.setattr(sys.modules[__name__], "HPU", tmp_path)
    (tmp_path / "analysis").mkdir()
    (tmp_path / "analysis" / "hopf.py").write_text(
        "def find_hopf_points(p, grid, xtol, *, h_transversal=1e-5, residual_tol):\n    pass\n"
        "def _private(h=1e-4):\n    pass\n"
    )
    assert numeric_defaults("analysis/hopf.py") == ["analysis/hopf.py:find_hopf_points:h_transversal"]
