"""``python -m koopsumo`` is the ``koopsumo`` console script."""

import sys

from koopsumo.cli import main

sys.exit(main())
