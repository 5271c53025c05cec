"""The package's structure holds: no import cycles (function-level imports included),
imports only go down the layers of docs/DESIGN.md, no file over 400 lines, no function
over 60 lines; in the checkout, no code file of experiments/ or scripts/ over 400 lines;
no module outside the runtime and the sessions steps SUMO (issue 26).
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


def test_the_checker_sees_a_sumo_step_outside_the_runtime_but_not_torchs(tmp_path: Path) -> None:
    pkg = tmp_path / "koopsumo"
    for sub in ("sim", "runtime", "models"):
        (pkg / sub).mkdir(parents=True)
        (pkg / sub / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text('"""Call ``traci.simulationStep()`` in your loop."""\n')  # a docstring: no step
    (pkg / "sim" / "session.py").write_text("def step(traci):\n    traci.simulationStep()\n")  # allowed
    (pkg / "runtime" / "loop.py").write_text("def run(source):\n    source.step()\n")  # allowed
    (pkg / "models" / "fit.py").write_text(
        "def fit(opt, sched, model_opt, ax, t, y):\n"
        "    opt.step()\n    sched.step()\n    model_opt.step()\n    ax.step(t, y, where='post')\n"
    )
    (pkg / "sim" / "gen.py").write_text(
        "from libsumo import simulationStep\n\n\ndef run(sim, traci, self):\n"
        "    sim.step()\n    traci.simulationStep()\n    self.session.step()\n"
    )
    found = [f for f in check(pkg) if f.kind == "sumo-step"]
    assert [f.where for f in found] == [f"koopsumo/sim/gen.py:{n}" for n in (1, 5, 6, 7)]
