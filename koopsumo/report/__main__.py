"""``python -m koopsumo.report``."""

import sys

from koopsumo.report.cli import main

sys.exit(main())
