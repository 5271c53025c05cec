"""Every SUMO loop on the runtime: only the step loop and the sessions step SUMO.

A module of the package outside :data:`ALLOWED` that calls SUMO's step is a loop of
its own (issue 26): it should be a controller/recorder pair on
:func:`koopsumo.runtime.loop.run_loop` (see :mod:`koopsumo.runtime.collect`). Found in
the code (docstrings and comments do not count):

- ``simulationStep`` anywhere (libsumo / TraCI: ``traci.simulationStep()``, an import
  of it, a reference to it);
- a ``.step()`` call without arguments (a session's or a traffic source's step), unless
  its receiver is named as a torch optimiser or learning-rate scheduler is (``opt``,
  ``optimizer``, ``sched``, ``scheduler``, ``*_opt``, ...). Calls with arguments
  (matplotlib's ``ax.step(t, y)``) are no SUMO step.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

#: files (relative to the package's parent) and folders that may step SUMO
ALLOWED = ("koopsumo/runtime/", "koopsumo/sim/session.py", "koopsumo/sim/external.py")
#: receivers of ``.step()`` that are torch's, not SUMO's
TORCH_STEPPERS = re.compile(
    r"^(opt|optim|optimi[sz]er|sched|scheduler|lr_scheduler)$|_(opt|optimi[sz]er|sched|scheduler)$"
)


def _receiver(node: ast.expr) -> str:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        return node.attr
    return ""


def sumo_steps(tree: ast.AST) -> list[tuple[int, str]]:
    """(line, what) of every SUMO step in ``tree`` (see the module docstring)."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr == "simulationStep":
            out.append((node.lineno, "simulationStep"))
        elif isinstance(node, ast.Name) and node.id == "simulationStep":
            out.append((node.lineno, "simulationStep"))
        elif isinstance(node, ast.ImportFrom) and any(a.name == "simulationStep" for a in node.names):
            out.append((node.lineno, "import of simulationStep"))
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr == "step"
            and not node.args
            and not node.keywords
            and not TORCH_STEPPERS.search(_receiver(node.func.value))
        ):
            out.append((node.lineno, f"{ast.unparse(node.func)}()"))
    return sorted(out)


def step_findings(root: Path) -> list[tuple[str, str]]:
    """(where, what) for each SUMO step in a module of ``root`` outside :data:`ALLOWED`."""
    out = []
    for p in sorted(root.rglob("*.py")):
        rel = p.relative_to(root.parent).as_posix()
        if any(rel == a or (a.endswith("/") and rel.startswith(a)) for a in ALLOWED):
            continue
        for line, what in sumo_steps(ast.parse(p.read_text(), filename=str(p))):
            out.append((f"{rel}:{line}", f"steps SUMO ({what}) outside the runtime's step loop"))
    return out
