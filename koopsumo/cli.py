"""The ``koopsumo`` console script: one command, one subcommand per job.

    koopsumo run scenario.yaml [--out DIR] [--set KEY=VALUE ...]
    koopsumo sweep sweep.yaml [--workers N]
    koopsumo train config.yaml
    koopsumo evaluate --data ... --models ...
    koopsumo generate generator.yaml
    koopsumo report RUN... [--baseline RUN]
    koopsumo --version

Each subcommand is the same program as ``python -m koopsumo.<name>`` and takes the same
arguments (``koopsumo run --help``). Exit status: 0 done, 1 run ended early (partial
outputs), 2 bad input (one line on stderr, nothing written).
"""

from __future__ import annotations

import importlib
import sys

from koopsumo import __version__
from koopsumo.threads import pin_threads

#: subcommand -> (module with ``main(argv) -> int``, one-line help)
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "run": ("koopsumo.run", "run one scenario (SUMO co-simulation)"),
    "sweep": ("koopsumo.sweep", "run a sweep of scenarios, resumable"),
    "train": ("koopsumo.train", "train a model from a training YAML"),
    "evaluate": ("koopsumo.evaluate", "prediction accuracy of models (paper Table 2)"),
    "generate": ("koopsumo.generate", "generate car-following training data with SUMO"),
    "report": ("koopsumo.report", "HTML comparison report of runs or a sweep"),
}


def usage() -> str:
    width = max(map(len, SUBCOMMANDS))
    rows = "\n".join(f"  {name:<{width}}  {text}" for name, (_, text) in SUBCOMMANDS.items())
    return (
        f"usage: koopsumo [--version] <command> [args]\n\ncommands:\n{rows}\n\n"
        "'koopsumo <command> --help' shows the command's options."
    )


def main(argv: list[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in ("-h", "--help"):
        print(usage())
        return 0 if args else 2
    if args[0] in ("-V", "--version"):
        print(f"koopsumo {__version__}")
        return 0
    name, rest = args[0], args[1:]
    if name not in SUBCOMMANDS:
        print(f"error: unknown command {name!r}; allowed: {', '.join(SUBCOMMANDS)}", file=sys.stderr)
        return 2
    pin_threads()
    module = importlib.import_module(SUBCOMMANDS[name][0])
    sys.argv[0] = f"koopsumo {name}"
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
