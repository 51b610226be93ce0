"""Writing results: atomic files, the output directory of a run, the particle table,
strict JSON, provenance.

Every output is written to a temporary file in its own directory and then
renamed into place, so an interrupted run never leaves a file that looks
finished.  A run opens its output directory once (:class:`OutputDir`) and
does everything else relative to that file descriptor, following no link,
so a directory renamed or a link swapped in mid-run cannot redirect a write;
the directory is locked for the run, so two runs never share it.  Numbers
are written with 17 significant digits, so the same state always gives the
same bytes; JSON never holds NaN or Infinity (:func:`json_safe`).
"""

from __future__ import annotations

import errno
import fcntl
import importlib.metadata
import json
import math
import os
import platform
import secrets
import subprocess
import sys
from pathlib import Path

import numpy as np

from . import __version__, ahead
from .threads import blas_libraries, numpy_dispatch

PARTICLE_COLUMNS = ("step", "t", "phase", "id", "m", "x", "v", "rhohat", "theta")  # 1D
AXES = ("x", "y", "z")


def particle_columns(dim: int) -> tuple[str, ...]:
    """The columns of particles.csv: 1D keeps x, v; 2D and 3D have x, y[, z] and vx, vy[, vz]."""
    if dim == 1:
        return PARTICLE_COLUMNS
    return ("step", "t", "phase", "id", "m", *AXES[:dim], *(f"v{a}" for a in AXES[:dim]), "rhohat", "theta")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()  # what open() would give; mkstemp alone gives 0600


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _tmp_name(name: str) -> str:
    return f".{name}.{secrets.token_hex(6)}.tmp"


def _replace_atomically(dir_fd: int, name: str, data) -> None:
    """Write ``data`` to a new temporary file in the directory ``dir_fd``, fsync it, rename it to ``name``.

    ``data``: bytes, or an iterable of bytes written one after the other (a file formed as it is
    written, never whole in memory).  The temporary file is created exclusively (O_EXCL) and nothing
    follows a link (O_NOFOLLOW); on any failure, a signal included, it is removed.
    """
    tmp = _tmp_name(name)
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o600,
                     dir_fd=dir_fd)
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror, name) from None
    try:
        try:
            os.fchmod(fd, _FILE_MODE)
            for part in ((data,) if isinstance(data, (bytes, bytearray, memoryview)) else data):
                _write_all(fd, part)
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, name, src_dir_fd=dir_fd, dst_dir_fd=dir_fd)
    except BaseException as exc:
        try:
            os.unlink(tmp, dir_fd=dir_fd)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError):  # name the file being written, not its temporary
            raise OSError(exc.errno, exc.strerror, name) from None
        raise
    try:  # make the rename itself durable (where the platform allows)
        os.fsync(dir_fd)
    except OSError:
        pass


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to a temporary file beside ``path``, fsync it, rename it into place.

    A reader (or a rerun) sees either the old file, or no file, or the whole
    new one; a kill leaves at most a ``.NAME.*.tmp`` file, which no rule takes
    for a result.  For the studies' results (``results/metrics``, ...), whose
    folders the workflow names, missing parent folders are created; a run's
    outputs go through :class:`OutputDir` instead, which creates nothing
    after the run has started.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    dir_fd = os.open(path.parent, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    try:
        _replace_atomically(dir_fd, path.name, data)
    finally:
        os.close(dir_fd)


def atomic_write_text(path: str | Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


# -- the output directory of a run ------------------------------------------------------

# Missing directories of --out that a run creates (at its start, never later): enough for the project's own
# layout on a fresh clone, results/runs/<case>/<variant>, and for ../elsewhere/x; a deeper missing path is more
# likely a typo than a wish, and is refused with the advice to create the parent first.
MAX_NEW_DIRS = 4
_DIR_FLAGS = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC


class OutputInUse(OSError):
    """Another process holds the lock of an output directory."""


class OutputDir:
    """A run's output directory, opened once.

    :meth:`open` walks the (already resolved, ``check_out_dir``) absolute
    path from the root one component at a time with O_NOFOLLOW, creating at
    most ``max_new`` missing directories; a component that has become a
    link since it was checked stops it.  Every later operation (the lock,
    the atomic writes, removals, listing) is relative to the directory's
    file descriptor, so nothing written later can land anywhere else.
    :meth:`lock` takes an exclusive ``flock`` on the directory for the life of
    the process (released by the kernel even on SIGKILL).  Used as a context
    manager it closes itself, and when the block fails it removes again the
    directories it created, if they are still empty.
    """

    def __init__(self, path: Path, fd: int, created: list):
        self.path, self.fd, self._created = path, fd, created  # created: [(parent fd, name)], outermost first

    @classmethod
    def open(cls, path: str | Path, max_new: int = MAX_NEW_DIRS) -> "OutputDir":
        path = Path(path)
        if not path.is_absolute():
            path = Path.cwd() / path
        parts = path.parts[1:]
        fd = os.open(path.anchor, _DIR_FLAGS)
        created, parents = [], []
        try:
            for i, part in enumerate(parts):
                try:
                    nxt = os.open(part, _DIR_FLAGS, dir_fd=fd)
                except FileNotFoundError:
                    if len(created) >= max_new:
                        raise FileNotFoundError(errno.ENOENT, f"more than {max_new} missing directories "
                                                "(create the parent first)", str(path)) from None
                    os.mkdir(part, 0o777, dir_fd=fd)
                    created.append((fd, part))
                    nxt = os.open(part, _DIR_FLAGS, dir_fd=fd)
                parents.append(fd)
                fd = nxt
        except BaseException:
            os.close(fd)
            cls._undo(created)
            for p in parents:
                os.close(p)
            raise
        keep = {c[0] for c in created}
        for p in parents:
            if p not in keep:
                os.close(p)
        return cls(path, fd, created)

    @staticmethod
    def _undo(created) -> None:
        for parent, name in reversed(created):
            try:
                os.rmdir(name, dir_fd=parent)
            except OSError:  # not empty (someone else's files), or gone
                pass

    def lock(self) -> None:
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise OutputInUse(errno.EBUSY, "in use by another dustysph run", str(self.path)) from None

    def write_bytes(self, name: str, data) -> None:
        """Atomically replace ``name`` in this directory by ``data``, bytes or an iterable of bytes
        (see ``_replace_atomically``)."""
        _replace_atomically(self.fd, name, data)

    def scratch(self, name: str) -> int:
        """A file descriptor of a new, already unlinked file here (read and write): scratch space that
        vanishes when it is closed or the process ends, named while it is made as a temporary of ``name``
        (which ``remove_temporaries`` of ``name`` removes, should the process die in between)."""
        tmp = _tmp_name(name)
        fd = os.open(tmp, os.O_RDWR | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o600, dir_fd=self.fd)
        try:
            os.unlink(tmp, dir_fd=self.fd)
        except BaseException:
            os.close(fd)
            raise
        return fd

    def remove(self, name: str) -> None:
        try:
            os.unlink(name, dir_fd=self.fd)
        except FileNotFoundError:
            pass

    def names(self) -> list[str]:
        return sorted(os.listdir(self.fd))

    def remove_temporaries(self, names) -> None:
        """Delete the temporary files an interrupted write of ``names`` left here."""
        for entry in self.names():
            if entry.endswith(".tmp") and any(entry.startswith(f".{n}.") for n in names):
                self.remove(entry)

    def close(self, failed: bool = False) -> None:
        if self.fd < 0:
            return
        os.close(self.fd)
        self.fd = -1
        if failed:
            self._undo(self._created)
        for parent in {c[0] for c in self._created}:
            os.close(parent)
        self._created = []

    def __enter__(self) -> "OutputDir":
        return self

    def __exit__(self, kind, value, tb) -> None:
        self.close(failed=kind is not None)


# -- strict JSON ------------------------------------------------------------------------------


def _nonfinite(x) -> bool:
    return isinstance(x, float) and not math.isfinite(x)


def json_safe(obj):
    """``obj`` with every NaN or infinite float replaced by None (JSON null).

    The reason goes beside it, under ``<key>__unmeasured`` (the project's
    convention), unless the producer gave one: "not finite (nan)", or for a
    list the positions of the entries that were not finite.
    """
    if isinstance(obj, dict):
        out = {}
        for key, value in obj.items():
            clean = json_safe(value)
            out[key] = clean
            why = _why_not_finite(value)
            if why and f"{key}__unmeasured" not in obj:
                out[f"{key}__unmeasured"] = why
        return out
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    return None if _nonfinite(obj) else obj


def _why_not_finite(value) -> str:
    if _nonfinite(value):
        return f"not finite ({value})"
    if isinstance(value, (list, tuple)):
        bad = [i for i, v in enumerate(value) if _nonfinite(v)]
        if bad:
            shown = ", ".join(map(str, bad[:5])) + (", ..." if len(bad) > 5 else "")
            return f"{len(bad)} of {len(value)} entries not finite (at {shown}), written as null"
    return ""


def canonical_json(obj) -> str:
    """Sorted keys, two-space indent, strict: NaN and Infinity are refused (``json_safe`` first)."""
    return json.dumps(obj, indent=2, sort_keys=True, allow_nan=False) + "\n"


def _fmt(a: np.ndarray) -> list[str]:
    return [format(float(x), ".17g") for x in a]


from .memory import CSV_CHUNK_ROWS  # noqa: E402 (rows of particles.csv formed at a time: a few MB at any size)


def phase_blocks(n_gas: int, n_dust: int, species=None) -> list[tuple[str, str, slice]]:
    """(phase name, which Phase, slice) of every block of rows: ``gas`` and ``dust``, or with several dust
    species (``species`` [n_dust], each species' particles contiguous and in increasing order) ``dust1``,
    ``dust2``, ... (ids counted within each)."""
    if species is None:
        return [("gas", "gas", slice(0, n_gas)), ("dust", "dust", slice(0, n_dust))]
    bounds = np.flatnonzero(np.diff(species)) + 1
    starts, ends = np.concatenate([[0], bounds]), np.concatenate([bounds, [n_dust]])
    return [("gas", "gas", slice(0, n_gas))] + [(f"dust{int(species[a]) + 1}", "dust", slice(int(a), int(b)))
                                                 for a, b in zip(starts, ends)]


def particle_chunks(frames, species=None):
    """The particle table as CSV text, in pieces of at most CSV_CHUNK_ROWS rows (the header first): one row
    per particle per output frame.  Joined, :func:`particle_rows`; written one by one, never whole in memory.
    ``species``: the dust particles' species with several (``phase_blocks``)."""
    dim = frames[0].state.dim if frames else 1
    yield ",".join(particle_columns(dim)) + "\n"
    for step, t, state in frames:
        ts = format(float(t), ".17g")
        for name, which, block in phase_blocks(state.gas.n, state.dust.n, species):
            p = getattr(state, which)
            for lo in range(block.start, block.stop, CSV_CHUNK_ROWS):
                sl = slice(lo, min(lo + CSV_CHUNK_ROWS, block.stop))
                cols = [_fmt(p.m[sl]), *(_fmt(p.x[sl, a]) for a in range(dim)),
                        *(_fmt(p.v[sl, a]) for a in range(dim)), _fmt(p.rhohat[sl]), _fmt(p.theta[sl])]
                yield "".join([f"{step},{ts},{name},{lo - block.start + k}," + ",".join(row) + "\n"
                               for k, row in enumerate(zip(*cols))])  # (a list joined: StringIO holds 4 bytes a char)


def particle_rows(frames, species=None) -> str:
    """The particle table as CSV text: one row per particle per output frame (``particle_chunks`` joined)."""
    return "".join(particle_chunks(frames, species))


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
    tracked files differ from it), the interpreter, the numerical libraries (with the BLAS kernels
    and thread counts) and the YAML/schema readers, and the platform."""
    import scipy
    import scipy.linalg  # noqa: F401  (scipy's own BLAS loaded, so that the list below is the same whatever ran first)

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
    # the loops compiled ahead of time in use (dustysph.ahead), or why not; with numba only
    info["compiled_ahead"] = ahead.describe() if info["numba"] else None
    info["blas"] = blas_libraries()  # the kernels and thread counts the bytes depend on (dustysph.threads)
    info["numpy_dispatch"] = numpy_dispatch()  # [] : numpy's baseline loops, whatever the CPU (dustysph.threads)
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


def _name_max(directory: Path) -> int:
    try:
        return os.pathconf(directory, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def check_out_dir(out: str | Path, cwd: str | Path | None = None, names=()) -> Path:
    """The resolved output directory of a run, or CaseError('--out', ...).  Nothing is created here.

    Policy: a run may write into any directory the user can write to
    (relative paths are taken from the working directory ``cwd``), except
    the filesystem root and the system directories (``SYSTEM_DIRS``, but
    ``ALLOWED_UNDER_SYSTEM``).  Symbolic links are resolved first, so a link
    cannot smuggle a path into a system directory; the run then opens the
    resolved path once, with no link followed (``OutputDir``).  The
    directory may exist (its previous outputs are replaced) or be created,
    with at most ``MAX_NEW_DIRS`` missing levels, inside an existing writable
    directory.  Refused up front, so that no computation is wasted on them:
    names longer than the filesystem allows, a path that exists and is not a
    directory, and outputs (``names``) whose names are taken by directories.
    """
    from .case import CaseError

    text = str(out)
    if not text.strip():
        raise CaseError("--out", "is empty")
    if "\x00" in text:
        raise CaseError("--out", "contains a NUL byte")
    cwd = Path(cwd if cwd is not None else os.getcwd()).resolve()
    given = Path(out).expanduser()
    if len(os.fsencode(str(cwd / given))) >= os.pathconf("/", "PC_PATH_MAX"):
        raise CaseError("--out", f"the path is longer than the system allows ({len(str(cwd / given))} characters)")
    try:
        target = (cwd / given).resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise CaseError("--out", f"cannot be resolved: {exc}") from None
    if target == Path(target.anchor):
        raise CaseError("--out", "refusing to write into the filesystem root")
    for sysdir in SYSTEM_DIRS:
        if _inside(target, sysdir) and not any(_inside(target, ok) for ok in ALLOWED_UNDER_SYSTEM):
            raise CaseError("--out", f"refusing to write into the system directory {sysdir} ({target})")
    existing = target
    while not os.path.lexists(existing):
        existing = existing.parent
    if not existing.is_dir():
        what = "is not a directory" if existing == target else f"has {existing} in its path, which is not a directory"
        raise CaseError("--out", f"{target} {what}")
    missing = target.relative_to(existing).parts
    limit = _name_max(existing)
    for part in missing:
        if len(os.fsencode(part)) > limit:
            raise CaseError("--out", f"the name {part[:40]!r}... is {len(os.fsencode(part))} bytes long, "
                                     f"more than the {limit} the filesystem allows")
    if len(missing) > MAX_NEW_DIRS:
        raise CaseError("--out", f"{target} would need {len(missing)} new directories below {existing}; a run "
                                 f"creates at most {MAX_NEW_DIRS} (create the parent first, e.g. mkdir -p)")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise CaseError("--out", f"{existing} is not writable")
    for name in names if not missing else ():
        if (target / name).is_dir() and not (target / name).is_symlink():
            raise CaseError("--out", f"{target / name} is a directory, so the output {name} cannot be written")
    return target


def free_bytes(path: Path) -> int | None:
    """Bytes available to an unprivileged writer on the filesystem of ``path`` (or its nearest existing parent)."""
    while not path.exists() and path != path.parent:
        path = path.parent
    try:
        st = os.statvfs(path)
    except OSError:
        return None
    return st.f_bavail * st.f_frsize
