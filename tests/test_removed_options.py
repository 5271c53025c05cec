"""Options removed with the online adaptation (issue 28 item 3) are refused with one line
that says so, in a scenario run and in the controller's settings."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from koopsumo.control.adapkooppc.settings import parse_params
from koopsumo.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("params", [{"adapt": True}, {"adapt": False}, {"adapt_every": 10, "horizon": 10}])
def test_old_adapt_keys_are_refused_as_removed(params: dict) -> None:
    with pytest.raises(ConfigError, match=r"^controller\.params\.adapt(_every)?: removed .*allowed: leave it out$"):
        parse_params(params)
    parse_params({"horizon": 10})  # the rest still parses


def test_run_with_the_old_key_exits_2_with_one_line(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "koopsumo.run",
            "small",
            "--set",
            "controller.type=adapkooppc",
            "--set",
            "controller.params.adapt=true",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        timeout=300,
    )
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: controller.params.adapt: removed")
    assert not out.exists()
