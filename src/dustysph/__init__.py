"""dustysph: a verification suite for Monaghan (1997), J. Comput. Phys. 138, 801.

Two-fluid (gas + dust) SPH with implicit pairwise drag.  Importing the package limits BLAS to one
thread (``threads``), so that results do not depend on the machine's thread count.
"""

from . import threads as _threads  # noqa: F401  (first: before anything is computed)

__version__ = "0.1.0"
