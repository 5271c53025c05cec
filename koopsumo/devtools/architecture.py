"""Structure checks for koopsumo's own source: import cycles, layers, file and function
size, and no SUMO step outside the runtime's step loop (:mod:`koopsumo.devtools.steps`).

``python -m koopsumo.devtools.architecture [--root DIR]`` prints every finding and exits 1
when there is one. In a source checkout the code files of experiments/ and scripts/ are
held to the file limit as well. The test suite runs the same checks (tests/test_architecture.py).

Every ``import`` / ``from ... import`` statement counts, also those inside functions or
under ``if TYPE_CHECKING:``, because a cycle hidden in a function is still a cycle: the
two modules cannot be understood, tested or moved apart. Relative imports are resolved.
"""

from __future__ import annotations

import argparse
import ast
import sys
from dataclasses import dataclass
from pathlib import Path

from koopsumo.devtools.steps import step_findings

#: the limits named by the architecture issue
MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 60

#: layers, bottom first; a module may import only from its own layer or below
LAYERS: tuple[tuple[str, ...], ...] = (
    (
        "koopsumo",
        "koopsumo.errors",
        "koopsumo.observation",
        "koopsumo.idm",
        "koopsumo.metric_registry",
        "koopsumo.threads",
        "koopsumo.procs",
        "koopsumo.writes",
    ),
    # pure functions of tables/files
    ("koopsumo.metrics", "koopsumo.flow_metrics", "koopsumo.netmetrics", "koopsumo.plots"),
    ("koopsumo.config",),
    ("koopsumo.data",),
    ("koopsumo.models",),
    ("koopsumo.predictor",),
    ("koopsumo.control",),
    ("koopsumo.sim",),
    # the programs that make data sets in SUMO keep their ``python -m koopsumo.sim.*``
    # names but run on the runtime's step loop (koopsumo.runtime.collect)
    ("koopsumo.runtime", "koopsumo.sim.generator", "koopsumo.sim.excitation"),
    ("koopsumo.api", "koopsumo.sweeps", "koopsumo.report"),
    (
        "koopsumo.run",
        "koopsumo.sweep",
        "koopsumo.train",
        "koopsumo.evaluate",
        "koopsumo.generate",
        "koopsumo.cli",
        "koopsumo.devtools",
        "koopsumo.__main__",
    ),
)


@dataclass(frozen=True)
class Finding:
    kind: str
    where: str
    what: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.where}: {self.what}"


def module_name(path: Path, root: Path) -> str:
    rel = path.relative_to(root.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _resolve(mod: str, is_pkg: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports_of(path: Path, mod: str, known: set[str]) -> set[str]:
    """koopsumo modules imported anywhere in ``path`` (resolved to known module names)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    is_pkg = path.name == "__init__.py"
    out: set[str] = set()
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(mod, is_pkg, node)
            names = [f"{base}.{a.name}" for a in node.names] + [base]
        for name in names:
            while name and name not in known:
                name = name.rpartition(".")[0]
            if name and name != mod and name.startswith("koopsumo"):
                out.add(name)
    return out


def import_graph(root: Path) -> dict[str, set[str]]:
    files = {module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    known = set(files)
    graph = {m: imports_of(p, m, known) for m, p in files.items()}
    # a package's __init__ is not a dependency of its submodules' own imports: drop
    # edges "pkg.sub -> pkg" (Python runs pkg/__init__ first anyway; that is no cycle)
    for m, deps in graph.items():
        graph[m] = {d for d in deps if not m.startswith(d + ".")}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = 0
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on.add(start)
        while work:
            v, it = work[-1]
            nxt = next(it, None)
            if nxt is not None:
                if nxt not in graph:
                    continue
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                elif nxt in on:
                    low[v] = min(low[v], index[nxt])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def layer_of(mod: str) -> int | None:
    best: tuple[int, int] | None = None
    for i, names in enumerate(LAYERS):
        for name in names:
            if mod == name or mod.startswith(name + "."):
                if name == "koopsumo" and mod != "koopsumo":
                    continue
                if best is None or len(name) > best[1]:
                    best = (i, len(name))
    return None if best is None else best[0]


def layer_findings(graph: dict[str, set[str]]) -> list[Finding]:
    out = []
    for mod, deps in sorted(graph.items()):
        lm = layer_of(mod)
        if lm is None:
            out.append(Finding("layer", mod, "module in no layer (add it to LAYERS)"))
            continue
        for d in sorted(deps):
            ld = layer_of(d)
            if ld is not None and ld > lm:
                out.append(Finding("layer", mod, f"imports {d} from a higher layer"))
    return out


def size_findings(root: Path) -> list[Finding]:
    out = []
    for p in sorted(root.rglob("*.py")):
        text = p.read_text()
        n = text.count("\n")
        rel = p.relative_to(root.parent)
        if n > MAX_FILE_LINES:
            out.append(Finding("file-size", str(rel), f"{n} lines > {MAX_FILE_LINES}"))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                if length > MAX_FUNCTION_LINES:
                    out.append(
                        Finding(
                            "function-size",
                            f"{rel}:{node.lineno} {node.name}",
                            f"{length} lines > {MAX_FUNCTION_LINES}",
                        )
                    )
    return out


#: folders beside the package, in a source checkout, whose code files are held to the
#: file limit too (not to the layers or the function limit: experiments are scripts)
BESIDE = ("experiments", "scripts")
CODE_SUFFIXES = (".py", ".sh")


def beside_findings(root: Path) -> list[Finding]:
    """Files over :data:`MAX_FILE_LINES` in the :data:`BESIDE` folders of the checkout
    that holds ``root`` (none outside a checkout: an installed package has no such folders)."""
    repo = root.parent
    if not (repo / "pyproject.toml").is_file():
        return []
    out = []
    for name in BESIDE:
        for p in sorted((repo / name).rglob("*")) if (repo / name).is_dir() else []:
            if p.suffix in CODE_SUFFIXES and p.is_file():
                n = p.read_text().count("\n")
                if n > MAX_FILE_LINES:
                    out.append(Finding("file-size", str(p.relative_to(repo)), f"{n} lines > {MAX_FILE_LINES}"))
    return out


def check(root: Path) -> list[Finding]:
    graph = import_graph(root)
    found = [Finding("cycle", " <-> ".join(c), "import cycle") for c in cycles(graph)]
    steps = [Finding("sumo-step", where, what) for where, what in step_findings(root)]
    return found + layer_findings(graph) + size_findings(root) + beside_findings(root) + steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m koopsumo.devtools.architecture", description="import cycles, layers, file and function size"
    )
    ap.add_argument("--root", default=str(Path(__file__).resolve().parents[1]), help="package folder")
    args = ap.parse_args(argv)
    found = check(Path(args.root))
    for f in found:
        print(f)
    print(f"{len(found)} findings")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
