"""``python -m koopsumo.train config.yaml [--resume] [--set key=value ...]``.

Trains one model (see :mod:`koopsumo.models.config` for the YAML) and exports it to
``<out_dir>/<name>`` (safetensors + card.json). Errors: one line, exit status 2.
"""

from __future__ import annotations

import argparse
import sys

import yaml

from koopsumo.errors import KoopsumoError, exit_on_bad_input


@exit_on_bad_input
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.train", description=__doc__.splitlines()[0])
    ap.add_argument("config", help="training YAML")
    ap.add_argument("--resume", action="store_true", help="continue from work_dir/last.pt")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config value, e.g. training.epochs=1",
    )
    args = ap.parse_args(argv)
    from koopsumo.models.config import load_run_config
    from koopsumo.models.training import train

    overrides = {}
    for item in args.set:
        if "=" not in item:
            raise KoopsumoError(f"--set {item!r}: expected KEY=VALUE")
        k, v = item.split("=", 1)
        overrides[k] = yaml.safe_load(v)
    train(load_run_config(args.config, overrides), resume=args.resume)
    return 0


if __name__ == "__main__":
    sys.exit(main())
