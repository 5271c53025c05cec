"""The package's structure holds: no import cycles (function-level imports included),
imports only go down the layers of docs/DESIGN.md, no file over 400 lines, no function
over 60 lines; in the checkout, no code file of experiments/ or scripts/ over 400 lines.
``python -m koopsumo.devtools.architecture`` prints the same findings."""

from __future__ import annotations

from pathlib import Path

import koopsumo
from koopsumo.devtools.architecture import check, cycles, import_graph

ROOT = Path(koopsumo.__file__).resolve().parent


def test_no_findings() -> None:
    found = check(ROOT)
    assert not found, "\n".join(map(str, found))


def test_the_checker_sees_a_cycle_hidden_in_a_function(tmp_path: Path) -> None:
    pkg = tmp_path / "koopsumo"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("import koopsumo.b\n")
    (pkg / "b.py").write_text("def f():\n    from koopsumo import a\n    return a\n")
    assert cycles(import_graph(pkg)) == [["koopsumo.a", "koopsumo.b"]]


def test_the_checker_sees_an_upward_import_and_a_long_function(tmp_path: Path) -> None:
    pkg = tmp_path / "koopsumo"
    (pkg / "data").mkdir(parents=True)
    (pkg / "sim").mkdir()
    for p in (pkg, pkg / "data", pkg / "sim"):
        (p / "__init__.py").write_text("")
    (pkg / "sim" / "s.py").write_text("X = 1\n")
    body = "".join(f"    x{i} = {i}\n" for i in range(70))
    (pkg / "data" / "d.py").write_text(f"from ..sim import s\n\n\ndef long():\n{body}")
    kinds = sorted({f.kind for f in check(pkg)})
    assert kinds == ["function-size", "layer"]


def test_experiments_and_scripts_are_held_to_the_file_limit(tmp_path: Path) -> None:
    pkg = tmp_path / "koopsumo"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (tmp_path / "experiments" / "sub").mkdir(parents=True)
    (tmp_path / "experiments" / "sub" / "long.py").write_text("x = 1\n" * 401)
    (tmp_path / "experiments" / "ok.py").write_text("x = 1\n" * 400)
    (tmp_path / "scripts").mkdir()
    (tmp_path / "scripts" / "long.sh").write_text("true\n" * 401)
    (tmp_path / "scripts" / "data.csv").write_text("1\n" * 500)  # no code file
    assert check(pkg) == []  # not a checkout (no pyproject.toml): nothing beside the package
    (tmp_path / "pyproject.toml").write_text("")
    assert sorted(f.where for f in check(pkg)) == ["experiments/sub/long.py", "scripts/long.sh"]
