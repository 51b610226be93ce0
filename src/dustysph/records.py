"""What the workflow's steps read and write: metrics, tables, JSON, each recorded for the chain.

Every file a step writes through :func:`write_metrics`, :func:`write_csv`,
:func:`write_json` or :func:`write_bytes`, and every file it reads through
:func:`read_json`, :func:`read_bytes`, :func:`read_summary` or
:func:`read_particles`, is recorded with its SHA-256; :func:`seal` then writes
the step's sidecar ``results/digests/<name>.json`` (``dustysph.chain``),
which the claims and report steps verify.

Metrics files hold flat JSON objects.  A value that could not be measured
cleanly is ``null``, with its reason as a string under ``<name>__unmeasured``
(:func:`unmeasured`); never NaN or Infinity.  Each study declares the names it
writes (``metric_names(decl)`` of its module); :func:`write_metrics` refuses
a file whose names differ from the declaration, so a renamed metric fails the
study that renamed it.

Both the studies (``dustysph.studies``) and the plotting modules
(``dustysph.plots``) use this module; it runs no simulation.
"""

from __future__ import annotations

import io
import itertools
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import yaml

from . import chain, paths
from .io import atomic_write_bytes
from .paths import PAPER_DATA

UNMEASURED = "__unmeasured"

# What this process read and wrote: {path: sha256}, recorded for the study's sidecar.
_READ: dict[Path, str] = {}
_WROTE: dict[Path, str] = {}


def paper(topic: str) -> dict:
    """The paper's reported numbers for a topic (src/dustysph/data/paper_<topic>.yaml)."""
    return yaml.safe_load((PAPER_DATA / f"paper_{topic}.yaml").read_text())


def _clean(x):
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, np.ndarray):
        return _clean(x.tolist())
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x


def write_bytes(path, data: bytes) -> None:
    """Write ``data`` atomically and record its digest for the study's sidecar."""
    atomic_write_bytes(path, data)
    _WROTE[Path(path).resolve()] = chain.sha256_bytes(data)


def write_json(path, obj) -> None:
    """Strict JSON (NaN or Infinity raise ValueError), sorted keys, written atomically."""
    write_bytes(path, (json.dumps(_clean(obj), indent=2, sort_keys=True, allow_nan=False) + "\n").encode("utf-8"))


def write_csv(path, frame) -> None:
    write_bytes(path, frame.to_csv(index=False, float_format="%.6g", lineterminator="\n").encode("utf-8"))


# ---------------------------------------------------------------- measurements that refuse

def unmeasured(metrics: dict, name: str, reason: str) -> None:
    """Record that ``name`` could not be measured cleanly: ``null`` and ``<name>__unmeasured``."""
    metrics[name] = None
    metrics[name + UNMEASURED] = reason


def _finite(x) -> bool:
    if isinstance(x, (list, tuple)):
        return all(_finite(v) for v in x)
    return not (isinstance(x, float) and not math.isfinite(x))


# ---------------------------------------------------------------- declared metrics

def declare(*patterns: str, **sets) -> set[str]:
    """Metric names from patterns: ``declare("K{K}_lambda_max", K=[10, 1000])``.

    Each pattern is expanded over the product of the sets its placeholders name.
    """
    names = set()
    for pattern in patterns:
        keys = [k for k in sets if "{" + k + "}" in pattern]
        for combo in itertools.product(*(sets[k] for k in keys)):
            names.add(pattern.format(**dict(zip(keys, combo))))
    return names


def finite(metrics: dict) -> dict:
    """The metrics as JSON holds them: a non-finite number becomes ``null`` with a reason
    (``__unmeasured``) unless the study gave one, a list's non-finite entries ``null``."""
    m = dict(_clean(metrics))
    for key, value in list(m.items()):
        if not key.endswith(UNMEASURED) and not _finite(value):
            if isinstance(value, list):
                m[key] = [v if _finite(v) else None for v in value]
                m.setdefault(key + UNMEASURED, "some entries are not finite numbers (null)")
            else:
                m[key] = None
                m.setdefault(key + UNMEASURED, f"the computation gave {value!r}, not a finite number")
    return m


def write_metrics(out, stem: str, metrics: dict, declared: set[str]) -> None:
    """``<out>/metrics/<stem>.json``, after checking it against the study's declaration.

    A non-finite number becomes ``null`` with a reason (``__unmeasured``) unless the study
    gave one; every ``null`` must carry a reason; the names written must be exactly
    ``declared``.
    """
    m = finite(metrics)
    names = {k for k in m if not k.endswith(UNMEASURED)}
    reasons = {k[: -len(UNMEASURED)] for k in m if k.endswith(UNMEASURED)}
    missing, extra = sorted(set(declared) - names), sorted(names - set(declared))
    if missing or extra:
        raise RuntimeError(f"metrics '{stem}': written names differ from the declaration "
                           f"(missing {missing[:5]}, undeclared {extra[:5]})")
    nulls = {k for k, v in m.items() if v is None}
    if nulls - reasons or reasons - names:
        raise RuntimeError(f"metrics '{stem}': a null needs a reason and a reason a name "
                           f"({sorted(nulls - reasons)[:5]}, {sorted(reasons - names)[:5]})")
    write_json(paths.metrics_file(stem, out), m)


# ---------------------------------------------------------------- run outputs and digests

def read_summary(run_dir) -> dict:
    """A run's summary.json (recorded as read)."""
    path = Path(run_dir) / "summary.json"
    data = path.read_bytes()
    _READ[path.resolve()] = chain.sha256_bytes(data)
    return json.loads(data)


def read_bytes(path) -> bytes:
    """A file another step of the workflow wrote (recorded as read)."""
    path = Path(path)
    data = path.read_bytes()
    _READ[path.resolve()] = chain.sha256_bytes(data)
    return data


def read_json(path) -> dict:
    """A JSON file another step of the workflow wrote (recorded as read)."""
    return json.loads(read_bytes(path))


def read_particles(run_dir):
    """A run's particles.csv as a DataFrame, after checking it against its summary's particles_sha256.

    A truncated or edited file raises ``chain.ChainError`` naming it (one line).
    """
    import pandas as pd

    run_dir = Path(run_dir)
    chain.check_run(run_dir)
    read_summary(run_dir)
    path = run_dir / "particles.csv"
    data = path.read_bytes()
    _READ[path.resolve()] = chain.sha256_bytes(data)
    return pd.read_csv(io.BytesIO(data))


def seal(out, name: str, code: list[str] | None = None) -> Path:
    """Write the sidecar ``<out>/digests/<name>.json`` of everything this process read and wrote under
    ``out``, and of the code it ran (``code``: repository-relative files, ``dustysph.codebase``)."""
    root = Path(out).resolve()

    def rel(d):
        return {p.relative_to(root).as_posix(): h for p, h in d.items() if p.is_relative_to(root)}

    return chain.write_sidecar(Path(out), name, rel(_READ), rel(_WROTE), code,
                               sources(out) if _TRACING else None)


# Every project file a step opens for reading, found by an audit hook (``sys.addaudithook``): the case
# files, declarations and data it reads without going through this module are recorded too, so the
# sidecar names every file the step's result rests on (and a test can check each is an input of its rule).
_OPENED: set[Path] = set()
_TRACING = False


def _trace_opens(event: str, args) -> None:
    if not _TRACING or event != "open":
        return
    path, mode, flags = (tuple(args) + (None, None))[:3]
    if isinstance(path, int) or path is None:
        return
    if isinstance(mode, str) and any(c in mode for c in "wax+"):
        return
    if mode is None and isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT):
        return
    try:
        _OPENED.add(Path(os.fsdecode(path)).absolute())
    except (TypeError, ValueError):
        pass


def start_tracing() -> None:
    """Record every file this process opens for reading from now on (once per process)."""
    global _TRACING
    if not _TRACING:
        sys.addaudithook(_trace_opens)
        _TRACING = True


def _opened_files() -> list[Path]:
    """The files this process opened for reading (``_OPENED``, sorted), each by its real path: ``Path.resolve``
    of each, with each directory resolved once for every file opened in it (a step opens a few thousand
    files, its imports and numba's cache among them, in a few dozen directories), then the file itself
    where it is a link."""
    dirs: dict[Path, Path] = {}
    files = []
    for p in sorted(_OPENED):
        try:
            parent = dirs.get(p.parent)
            if parent is None:
                parent = dirs[p.parent] = p.parent.resolve()
            real = parent / p.name
            if real.is_symlink():
                real = real.resolve()
        except OSError:
            continue
        if real.is_file():
            files.append(real)
    return files


def sources(out) -> dict[str, str]:
    """{repository-relative file: SHA-256} of the project files this process opened for reading, outside
    the results folder ``out`` and the package's code (which ``seal`` records as ``code``)."""
    root, results = paths.ROOT.resolve(), Path(out).resolve()
    found = {}
    for real in _opened_files():
        if not real.is_relative_to(root) or real.is_relative_to(results):
            continue
        rel = real.relative_to(root)
        if rel.parts[0] in (".snakemake", ".git") or "__pycache__" in rel.parts or real.suffix in (".py", ".pyc"):
            continue
        if any(part.endswith((".egg-info", ".dist-info")) for part in rel.parts):
            continue  # the installed package's metadata (numba reads its entry points when it compiles)
        found[rel.as_posix()] = chain.sha256_file(real)
    return found


def _results_reads(out) -> None:
    """Files of the results folder this process opened without ``read_*`` (a plain ``pd.read_csv``):
    recorded as read, like the others, unless it wrote them itself."""
    results = Path(out).resolve()
    for real in _opened_files():
        if real.is_relative_to(results) and real not in _WROTE and real not in _READ:
            if real.relative_to(results).parts[0] != chain.DIGESTS:
                _READ[real] = chain.sha256_file(real)


def study_main(name: str, out, action, code: list[str] | None = None) -> int:
    """Run ``action()`` and seal the study; a broken link becomes one ``error:`` line, exit 2.

    At the end the step prints what it cost (:func:`usage_line`) to stderr, the last line of its log.
    """
    start_tracing()
    try:
        action()
    except chain.ChainError as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    _results_reads(out)
    seal(out, name, code)
    print(usage_line(name), file=sys.stderr)
    return 0


def _seconds_since_start() -> float:
    """How long this process has run, from /proc (its start in clock ticks after boot, and the uptime,
    both to 1/100 s); where /proc is missing, since this module was imported."""
    try:
        with open("/proc/self/stat") as f:
            ticks = float(f.read().rsplit(")", 1)[1].split()[19])  # field 22, counted from field 3
        with open("/proc/uptime") as f:
            uptime = float(f.read().split()[0])
        return uptime - ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return time.time() - _IMPORTED


_IMPORTED = time.time()


def usage_line(name: str) -> str:
    """``usage: <name>: wall W s, cpu C s, peak rss R MB`` of this process (and the children it waited
    for) since it started: the record of a workflow step's cost (the measurements also have Snakemake's
    ``benchmark:`` file)."""
    import resource

    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime
    wall = _seconds_since_start()
    rss_mb = max(own.ru_maxrss, children.ru_maxrss) / 1024.0  # kB on Linux
    return f"usage: {name}: wall {wall:.2f} s, cpu {cpu:.2f} s, peak rss {rss_mb:.0f} MB"
