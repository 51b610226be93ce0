"""dustysph: a verification suite for Monaghan (1997), J. Comput. Phys. 138, 801.

Two-fluid (gas + dust) SPH with implicit pairwise drag.
"""

__version__ = "0.1.0"
