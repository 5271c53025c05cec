#!/usr/bin/env bash
# Lint, format and type checks (issue #18); each must report zero findings.
# Needs the dev extra: .venv/bin/python -m pip install -e ".[dev]"
set -euo pipefail
cd "$(dirname "$0")/.."
.venv/bin/ruff check koopsumo tests experiments scripts
.venv/bin/ruff format --check koopsumo tests experiments
.venv/bin/mypy
