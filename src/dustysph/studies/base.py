"""Shared plumbing of the studies: in-process runs, atomic outputs, declared metrics, digests.

Every file a study writes through :func:`write_metrics`, :func:`write_csv`
or :func:`save_figure`, and every run output it reads through
:func:`read_summary` or :func:`read_particles`, is recorded with its
SHA-256; :func:`seal` then writes the study's sidecar
``results/digests/<name>.json`` (``dustysph.chain``), which the claims and
report steps verify.

Metrics files hold flat JSON objects.  A value that could not be measured
cleanly is ``null``, with its reason as a string under ``<name>__unmeasured``
(:func:`unmeasured`); never NaN or Infinity.  Each study declares the names it
writes (``declared_metrics(config)`` in its module); :func:`write_metrics`
refuses a file whose names differ from the declaration, so a renamed metric
fails the study that renamed it, and ``tests/test_declared_metrics.py``
resolves every claim and every number in the report's text against the
declarations without running anything.
"""

from __future__ import annotations

import io
import itertools
import json
import math
from pathlib import Path

import numpy as np
import yaml

from .. import chain
from ..config import apply_override, read_case_file, validate
from ..io import atomic_write_bytes
from ..layout import PAPER_DATA
from ..runner import simulate

UNMEASURED = "__unmeasured"

# What this process read and wrote: {path: sha256}, recorded for the study's sidecar.
_READ: dict[Path, str] = {}
_WROTE: dict[Path, str] = {}


def load(case_path, overrides: dict | None = None):
    """A validated case with ``--set``-style overrides given as a dict."""
    doc = read_case_file(case_path)
    for key, value in (overrides or {}).items():
        apply_override(doc, f"{key}={value}")
    return validate(doc, source=str(case_path))


def run(case_path, overrides: dict | None = None):
    """Run a case in memory: (case, setup, result)."""
    case = load(case_path, overrides)
    setup, result = simulate(case, progress=False)
    return case, setup, result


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


def _write(path, data: bytes) -> None:
    atomic_write_bytes(path, data)
    _WROTE[Path(path).resolve()] = chain.sha256_bytes(data)


def write_json(path, obj) -> None:
    """Strict JSON (NaN or Infinity raise ValueError), sorted keys, written atomically."""
    _write(path, (json.dumps(_clean(obj), indent=2, sort_keys=True, allow_nan=False) + "\n").encode("utf-8"))


def write_csv(path, frame) -> None:
    _write(path, frame.to_csv(index=False, float_format="%.6g", lineterminator="\n").encode("utf-8"))


def save_figure(fig, path) -> None:
    """PNG bytes written atomically; matplotlib's PNG carries no timestamp."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120, metadata={"Software": None})
    _write(path, buf.getvalue())
    import matplotlib.pyplot as plt

    plt.close(fig)


def mpl():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"figure.figsize": (6.4, 4.0), "axes.grid": True, "grid.alpha": 0.3,
                         "font.size": 9, "legend.fontsize": 8})
    return plt


def out_path(p) -> Path:
    p = Path(p)
    p.parent.mkdir(parents=True, exist_ok=True)
    return p


# ---------------------------------------------------------------- configuration

def load_config(value: str) -> dict:
    """A study's configuration: JSON text as the workflow passes it (``--config '{...}'``, from
    Snakemake's config), or the path of a YAML file (for a study run by hand)."""
    if value.lstrip().startswith("{"):
        return json.loads(value)
    return yaml.safe_load(Path(value).read_text(encoding="utf-8"))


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


def write_metrics(out, stem: str, metrics: dict, declared: set[str]) -> None:
    """``<out>/metrics/<stem>.json``, after checking it against the study's declaration.

    A non-finite number becomes ``null`` with a reason (``__unmeasured``) unless the study
    gave one; every ``null`` must carry a reason; the names written must be exactly
    ``declared``.
    """
    m = dict(_clean(metrics))
    for key, value in list(m.items()):
        if not key.endswith(UNMEASURED) and not _finite(value):
            if isinstance(value, list):
                m[key] = [v if _finite(v) else None for v in value]
                m.setdefault(key + UNMEASURED, "some entries are not finite numbers (null)")
            else:
                m[key] = None
                m.setdefault(key + UNMEASURED, f"the computation gave {value!r}, not a finite number")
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
    write_json(Path(out) / "metrics" / f"{stem}.json", m)


# ---------------------------------------------------------------- run outputs and digests

def read_summary(run_dir) -> dict:
    """A run's summary.json (recorded as read)."""
    path = Path(run_dir) / "summary.json"
    data = path.read_bytes()
    _READ[path.resolve()] = chain.sha256_bytes(data)
    return json.loads(data)


def read_json(path) -> dict:
    """A JSON file another step of the workflow wrote (recorded as read)."""
    path = Path(path)
    data = path.read_bytes()
    _READ[path.resolve()] = chain.sha256_bytes(data)
    return json.loads(data)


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


def seal(out, name: str) -> Path:
    """Write the sidecar ``<out>/digests/<name>.json`` of everything this process read and wrote under ``out``."""
    root = Path(out).resolve()

    def rel(d):
        return {p.relative_to(root).as_posix(): h for p, h in d.items() if p.is_relative_to(root)}

    return chain.write_sidecar(Path(out), name, rel(_READ), rel(_WROTE))


def study_main(name: str, out, action) -> int:
    """Run ``action()`` and seal the study; a broken link becomes one ``error:`` line, exit 2."""
    import sys

    try:
        action()
    except chain.ChainError as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    seal(out, name)
    return 0
