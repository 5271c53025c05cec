"""``python -m koopsumo.generate generator.yaml``: car-following training data from SUMO.

The same program as ``koopsumo generate``; see :mod:`koopsumo.sim.generator` for the
generator YAML.
"""

from __future__ import annotations

import sys

from koopsumo.sim.generator import main

__all__ = ["main"]

if __name__ == "__main__":
    sys.exit(main())
