"""imbbop: the ideal teammate and opponent models of Stone, Riley & Veloso (CMUnited-99), the
rcssserver-faithful simulator they run on, the paper's breakaway study and matches, and
Gymnasium-style environments for learning (imbbop.envs).

Everything in C++ is in the extension module imbbop._imbbop; its names are re-exported here.
"""
from ._imbbop import *  # noqa: F401,F403
from ._imbbop import __version__  # noqa: F401
