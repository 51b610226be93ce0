"""Writing results: atomic files, the particle table, the run summary, provenance.

Every output is written to a temporary file in its own directory and then
renamed into place, so an interrupted run never leaves a file that looks
finished.  Numbers are written with 17 significant digits, so the same state
always gives the same bytes.
"""

from __future__ import annotations

import importlib.metadata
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


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()  # what open() would give; mkstemp alone gives 0600


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to a temporary file beside ``path``, fsync it, rename it into place.

    A reader (or a rerun) sees either the old file, or no file, or the whole
    new one; a kill leaves at most a ``.NAME.*.tmp`` file, which no rule takes
    for a result.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), _FILE_MODE)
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
    _fsync_dir(path.parent)


def _fsync_dir(directory: Path) -> None:
    """Make the rename itself durable (where the platform allows)."""
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def remove_stale_temporaries(directory: str | Path, names) -> None:
    """Delete temporary files that an interrupted ``atomic_write_bytes`` of ``names`` left in ``directory``."""
    directory = Path(directory)
    if not directory.is_dir():
        return
    for name in names:
        for tmp in directory.glob(f".{name}.*.tmp"):
            try:
                tmp.unlink()
            except FileNotFoundError:
                pass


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


def _version(dist: str):
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        return None


def provenance() -> dict:
    """What produced a result: the code (version, git commit, '-dirty' if the
    tracked files differ from it), the interpreter, the numerical libraries and
    the YAML/schema readers, and the platform."""
    import scipy

    info = {
        "dustysph": __version__,
        "git_commit": git_commit(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "pyyaml": _version("PyYAML"),
        "jsonschema": _version("jsonschema"),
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


# -- where a run may write --------------------------------------------------------------

# Never written into, whatever the flags: the system's own directories.
SYSTEM_DIRS = tuple(Path(p) for p in ("/bin", "/boot", "/dev", "/etc", "/lib", "/lib32", "/lib64", "/libx32",
                                      "/proc", "/run", "/sbin", "/sys", "/usr", "/var"))
ALLOWED_UNDER_SYSTEM = (Path("/var/tmp"),)


def _inside(path: Path, root: Path) -> bool:
    return path == root or root in path.parents


def check_out_dir(out: str | Path, allow_outside: bool = False, project: str | Path | None = None) -> Path:
    """The resolved output directory of a run, or CaseError('--out', ...).

    Policy: a run writes only inside the project, which is the working
    directory it is started from (``project``), in a subdirectory of it
    (never the project directory itself).  ``allow_outside`` (the CLI flag
    ``--allow-outside-project``) lifts that, but a system directory
    (``SYSTEM_DIRS``) or the filesystem root is refused whatever the flags.
    Symbolic links are resolved first, so a link cannot smuggle a path out.
    The directory must not be an existing non-directory, and its nearest
    existing ancestor must be writable; nothing is created here.
    """
    from .config import CaseError

    text = str(out)
    if not text.strip():
        raise CaseError("--out", "is empty")
    if "\x00" in text:
        raise CaseError("--out", "contains a NUL byte")
    project = Path(project if project is not None else os.getcwd()).resolve()
    try:
        target = (project / Path(out).expanduser()).resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise CaseError("--out", f"cannot be resolved: {exc}") from None
    if target == Path(target.anchor):
        raise CaseError("--out", "refusing to write into the filesystem root")
    for sysdir in SYSTEM_DIRS:
        if _inside(target, sysdir) and not any(_inside(target, ok) for ok in ALLOWED_UNDER_SYSTEM):
            raise CaseError("--out", f"refusing to write into the system directory {sysdir} ({target})")
    if not allow_outside:
        if target == project:
            raise CaseError("--out", f"must be a subdirectory of the project {project}, not the project itself")
        if not _inside(target, project):
            raise CaseError("--out", f"{target} is outside the project {project}; "
                                     "pass --allow-outside-project to write there")
    if target.exists() and not target.is_dir():
        raise CaseError("--out", f"{target} exists and is not a directory")
    parent = target
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise CaseError("--out", f"{parent} is not a directory")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise CaseError("--out", f"{parent} is not writable")
    return target
