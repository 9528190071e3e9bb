"""Code fingerprints (hpu.fingerprint): the hpu code a script reaches, through any import."""

import textwrap

from hpu.fingerprint import CodeIndex, imported_names, numba_cache_dir


def _package(root, files):
    for rel, text in files.items():
        f = root / rel
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(textwrap.dedent(text))
    return root


FILES = {
    "hpu/__init__.py": "",
    "hpu/sub/__init__.py": "",
    "hpu/sub/a.py": """
        def f():
            from hpu.sub import b  # a function-level import counts

            return b.g()
    """,
    "hpu/sub/b.py": """
        from .c import h  # relative import

        STYLE = "style.txt"

        def g():
            return h()
    """,
    "hpu/sub/c.py": "def h():\n    return 1\n",
    "hpu/other.py": "X = 1\n",
    "hpu/jit.py": "from numba import njit\nfrom hpu.sub.c import h\n\n@njit(cache=True)\ndef k():\n    return 1\n",
    "hpu/data/style.txt": "lines.linewidth: 1\n",
    "script.py": "from hpu.sub.a import f\n",
}


def test_closure_follows_function_level_and_relative_imports_and_named_data(tmp_path):
    _package(tmp_path, FILES)
    index = CodeIndex(tmp_path / "hpu")
    assert index.modules_of_script(tmp_path / "script.py") == {
        "hpu", "hpu.sub", "hpu.sub.a", "hpu.sub.b", "hpu.sub.c", "data:data/style.txt",
    }  # fmt: skip


def test_fingerprint_changes_with_reached_code_only(tmp_path):
    _package(tmp_path, FILES)
    before = CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py")
    (tmp_path / "hpu/other.py").write_text("X = 2\n")  # not reached
    assert CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py") == before
    (tmp_path / "hpu/sub/c.py").write_text("def h():\n    return 2\n")  # reached through a, b
    after_code = CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py")
    assert after_code != before
    (tmp_path / "hpu/data/style.txt").write_text("lines.linewidth: 2\n")
    assert CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py") not in (before, after_code)


def test_fingerprint_is_independent_of_location_and_listing_order(tmp_path):
    one = _package(tmp_path / "one", FILES)
    # the same files created in the opposite order, in another directory
    two = _package(tmp_path / "two", dict(reversed(list(FILES.items()))))
    a = CodeIndex(one / "hpu").of_script(one / "script.py")
    b = CodeIndex(two / "hpu").of_script(two / "script.py")
    assert a == b


def test_numba_cache_is_keyed_by_the_callees(tmp_path):
    """cache=True sees only the defining file; the cache directory changes with its callees too."""
    _package(tmp_path, FILES)
    first = numba_cache_dir(CodeIndex(tmp_path / "hpu"), tmp_path / "cache")
    (tmp_path / "hpu/sub/c.py").write_text("def h():\n    return 3\n")
    second = numba_cache_dir(CodeIndex(tmp_path / "hpu"), tmp_path / "cache")
    assert first.parent == second.parent == tmp_path / "cache" and first != second


def test_imported_names_of_a_real_script():
    names = imported_names("from hpu.crosscheck import auto07p\nimport hpu.io as io\n")
    assert {"hpu.crosscheck", "hpu.crosscheck.auto07p", "hpu.io"} <= names


def test_the_governor_reaches_the_integrating_scripts_not_the_schematics():
    """On the real package: the transient scripts reach hpu.model.governor; the TikZ compile does not."""
    from pathlib import Path

    scripts = Path(__file__).resolve().parents[1] / "workflow" / "scripts"
    index = CodeIndex()
    assert "hpu.model.governor" in index.modules_of_script(scripts / "scenario.py")
    assert "hpu.model.governor" not in index.modules_of_script(scripts / "compile_schematic.py")


def test_imports_cache_is_shared_by_two_trees(tmp_path, monkeypatch):
    """Two checkouts with different code, parsed in turn, find each other's modules in the one cache: the second
    tree's index does not evict the first's (else every `snakemake -n` of either parses hpu again)."""
    import hpu.fingerprint as fp

    cache = tmp_path / "imports.json"
    _package(tmp_path / "a", FILES)
    _package(tmp_path / "b", FILES | {"hpu/sub/c.py": "from hpu import other\n\ndef h():\n    return other.X\n"})
    first = CodeIndex(tmp_path / "a" / "hpu", imports_cache=cache).of_modules(["hpu.sub.a"])
    CodeIndex(tmp_path / "b" / "hpu", imports_cache=cache).of_modules(["hpu.sub.a"])

    def parse(*args, **kwargs):
        raise AssertionError("a module was parsed again: its imports were not in the cache")

    monkeypatch.setattr(fp, "imported_names", parse)
    assert CodeIndex(tmp_path / "a" / "hpu", imports_cache=cache).of_modules(["hpu.sub.a"]) == first


def test_imports_cache_follows_an_edited_module(tmp_path):
    """The cached import graph (keyed by each module's source hash) sees a new import at once."""
    _package(tmp_path, FILES)
    cache = tmp_path / "imports.json"
    assert "hpu.other" not in CodeIndex(tmp_path / "hpu", imports_cache=cache).modules_of_script(tmp_path / "script.py")
    assert cache.exists()
    (tmp_path / "hpu/sub/c.py").write_text("from hpu import other\n\ndef h():\n    return other.X\n")
    cached = CodeIndex(tmp_path / "hpu", imports_cache=cache).modules_of_script(tmp_path / "script.py")
    assert cached == CodeIndex(tmp_path / "hpu").modules_of_script(tmp_path / "script.py")
    assert "hpu.other" in cached
    cache.write_text("{not json")  # a damaged cache is ignored
    assert CodeIndex(tmp_path / "hpu", imports_cache=cache).modules_of_script(tmp_path / "script.py") == cached


def test_script_fingerprint_includes_the_script_itself(tmp_path):
    """An edit of the script alone (say, with an old mtime) changes its fingerprint; its hpu code is the same."""
    _package(tmp_path, FILES)
    before = CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py")
    (tmp_path / "script.py").write_text(FILES["script.py"] + "print(f())\n")
    assert CodeIndex(tmp_path / "hpu").modules_of_script(tmp_path / "script.py") == {
        "hpu", "hpu.sub", "hpu.sub.a", "hpu.sub.b", "hpu.sub.c", "data:data/style.txt",
    }  # fmt: skip
    assert CodeIndex(tmp_path / "hpu").of_script(tmp_path / "script.py") != before


PARSE = """
import sys
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings

with SnakemakeApi(OutputSettings(quiet={"all"})) as api:
    wf = api.workflow(resource_settings=ResourceSettings(cores=1), snakefile=Path("Snakefile"),
                      config_settings=ConfigSettings(configfiles=[Path("tests/config.test.yaml")]))
    wf.list_rules()  # parses the Snakefile and every rule file, builds no DAG
print(sorted({m.split(".")[0] for m in sys.modules} & {"numba", "scipy", "matplotlib", "control"}))
print("jsonschema" in sys.modules)
"""


def test_parsing_the_snakefile_is_light_and_writes_nothing_into_the_tree(tmp_path):
    """Parsing the workflow imports no numba, SciPy, matplotlib or python-control (the rules' params come from
    the config and the model layer), and leaves no file of hpu in the tree (the import graph's cache is the user's)."""
    import subprocess
    import sys

    from .e2e import copy_repo, env_for

    work = copy_repo(tmp_path / "w")
    env = env_for(work) | {"XDG_CACHE_HOME": str(tmp_path / "cache")}
    proc = subprocess.run([sys.executable, "-c", PARSE], cwd=work, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-2:] == ["[]", "True"], proc.stdout  # the config validated, once
    assert not (work / ".snakemake" / "hpu-imports.json").exists()
    assert (tmp_path / "cache" / "hpu" / "imports.json").exists()
    assert len(list((tmp_path / "cache" / "hpu" / "valid-configs").glob("*.pickle"))) == 1
    again = subprocess.run([sys.executable, "-c", PARSE], cwd=work, env=env, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-3000:]
    assert again.stdout.strip().splitlines()[-2:] == ["[]", "False"], again.stdout  # read back: no jsonschema


DIGESTS = """
import sys
from hpu.config import load_config
from hpu.rule_params import attribution_digest, comparison_digest, parameters_digest

config = load_config()
parameters_digest(config, cases={"consistent": {"model.variant": "consistent"}})
attribution_digest(config), comparison_digest(config)
print(sorted({m.split(".")[0] for m in sys.modules} & {"numba", "scipy", "matplotlib", "control"}))
"""


def test_the_rules_digests_import_no_scipy():
    """The digests that Snakemake computes while it builds the DAG (every `snakemake -n`), a consistent case's
    among them, import no SciPy: they digest what the rated point is solved from, not its solution."""
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-c", DIGESTS], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-1] == "[]", proc.stdout
