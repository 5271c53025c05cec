"""Build hook: ship the trained models and the example scenarios as package data.

The models live in the project's top-level ``trained_models/`` folder; the wheel holds
them under ``koopsumo/trained_models/<name>/`` (card.json and model.safetensors of
every model folder not starting with "_"), where :mod:`koopsumo.models.lookup` finds
them through importlib.resources. Editable installs read the project folder directly.
The example scenarios (``sumo_scenarios/``: YAML, traces, networks) go to
``koopsumo/scenarios/`` likewise (:mod:`koopsumo.config.shipped`).
Everything else is declared in pyproject.toml.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

MODEL_FILES = ("card.json", "model.safetensors")


class BuildPyWithModels(build_py):
    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return
        src = Path(__file__).resolve().parent / "trained_models"
        dst = Path(self.build_lib) / "koopsumo" / "trained_models"
        for folder in sorted(src.iterdir()) if src.is_dir() else []:
            if folder.name.startswith(("_", ".")) or not all((folder / f).is_file() for f in MODEL_FILES):
                continue
            (dst / folder.name).mkdir(parents=True, exist_ok=True)
            for f in MODEL_FILES:
                shutil.copyfile(folder / f, dst / folder.name / f)
        scen = Path(__file__).resolve().parent / "sumo_scenarios"
        if scen.is_dir():
            shutil.copytree(scen, Path(self.build_lib) / "koopsumo" / "scenarios", dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("__pycache__", ".*"))


setup(cmdclass={"build_py": BuildPyWithModels})
