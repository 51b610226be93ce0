"""The old name of ``dustysph.paths`` (kept while other branches still import it; to be removed)."""

from .paths import *  # noqa: F401,F403
from .paths import parse_variant, set_args, variant_name  # noqa: F401
