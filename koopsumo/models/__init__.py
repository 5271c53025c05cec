"""AdapKoopnet, its variants and baselines: specs and encoder layout (no torch), the
torch modules and training (torch), export, and the runtime loader (numpy only).

:func:`koopsumo.models.loader.load_model` gives the controller plain numpy A, B, C and
an encoder without importing torch; :func:`koopsumo.models.lookup.resolve_model` finds
a model folder by name or path.
"""

from __future__ import annotations
