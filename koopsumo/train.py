"""``python -m koopsumo.train config.yaml [--resume] [--set key=value ...]``.

Trains one model (see :mod:`koopsumo.models.config` for the YAML) and exports it to
``<out_dir>/<name>`` (safetensors + card.json). Errors: one line, exit status 2.
An existing model folder or checkpoints of the same name are replaced only with
``--overwrite``, and only koopsumo's files in them (:mod:`koopsumo.writes`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from koopsumo.config.dotted import parse_assignment
from koopsumo.errors import exit_on_bad_input
from koopsumo.writes import adopt_legacy, check_folder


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
    ap.add_argument(
        "--overwrite",
        action="store_true",
        help="replace koopsumo's earlier model and checkpoints of this name (never other files)",
    )
    args = ap.parse_args(argv)
    from koopsumo.models.config import load_run_config
    from koopsumo.models.training import train

    overrides = {}
    for item in args.set:
        parts, value = parse_assignment(item, "--set")
        overrides[".".join(parts)] = value
    cfg = load_run_config(args.config, overrides)
    check_train_folders(cfg, args.overwrite, args.resume)
    train(cfg, resume=args.resume)
    return 0


def check_train_folders(cfg, overwrite: bool, resume: bool) -> None:
    """The write rule (:mod:`koopsumo.writes`) for the model folder ``out_dir/name``
    and the checkpoints ``work_dir``: new, empty or koopsumo's; replaced only with
    ``--overwrite`` (``--resume`` goes on in the checkpoints' folder). A model folder
    from before manifests (only card.json and the weights) counts as koopsumo's."""
    from koopsumo.models.loader import CARD_FILE, WEIGHTS_FILE

    model_dir, work = Path(cfg.out_dir) / cfg.name, Path(cfg.work_dir)
    adopt_legacy(model_dir, (CARD_FILE, WEIGHTS_FILE), CARD_FILE)
    adopt_legacy(work, ("last.pt", "best.pt"))
    check_folder(model_dir, overwrite, "model folder")
    check_folder(work, overwrite, "training work_dir", resume=resume)


if __name__ == "__main__":
    sys.exit(main())
