"""Writing results: atomic files, the particle table, the run summary, provenance.

Every output is written to a temporary file in its own directory and then
renamed into place, so an interrupted run never leaves a file that looks
finished.  Numbers are written with 17 significant digits, so the same state
always gives the same bytes.
"""

from __future__ import annotations

import io as _io
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import __version__

PARTICLE_COLUMNS = ("step", "t", "phase", "id", "m", "x", "v", "rhohat", "theta")


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


def canonical_json(obj) -> str:
    return json.dumps(obj, indent=2, sort_keys=True, allow_nan=True) + "\n"


def _fmt(a: np.ndarray) -> list[str]:
    return [format(float(x), ".17g") for x in a]


def particle_rows(frames) -> str:
    """The particle table as CSV text: one row per particle per output frame."""
    out = _io.StringIO()
    out.write(",".join(PARTICLE_COLUMNS) + "\n")
    for step, t, state in frames:
        ts = format(float(t), ".17g")
        for name, p in (("gas", state.gas), ("dust", state.dust)):
            cols = [_fmt(p.m), _fmt(p.x[:, 0]), _fmt(p.v[:, 0]), _fmt(p.rhohat), _fmt(p.theta)]
            for i in range(p.n):
                out.write(f"{step},{ts},{name},{i},{cols[0][i]},{cols[1][i]},{cols[2][i]},{cols[3][i]},{cols[4][i]}\n")
    return out.getvalue()


def git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=10)
        if sha.returncode != 0:
            return "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return sha.stdout.strip() + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance() -> dict:
    import scipy

    info = {
        "dustysph": __version__,
        "git_commit": git_commit(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "platform": platform.platform(),
    }
    try:
        import numba

        info["numba"] = numba.__version__
    except ImportError:
        info["numba"] = None
    return info


def read_particles(path: str | Path):
    """The particle table as a pandas DataFrame."""
    import pandas as pd

    return pd.read_csv(path)


def eprint(msg: str) -> None:
    print(msg, file=sys.stderr)
