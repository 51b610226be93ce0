"""Shared plumbing of the studies: in-process runs and atomic outputs."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import yaml

from ..config import apply_override, read_case_file, validate
from ..io import atomic_write_bytes, atomic_write_text
from ..layout import PAPER_DATA
from ..runner import simulate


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


def write_json(path, obj) -> None:
    atomic_write_text(path, json.dumps(_clean(obj), indent=2, sort_keys=True) + "\n")


def write_csv(path, frame) -> None:
    atomic_write_text(path, frame.to_csv(index=False, float_format="%.6g", lineterminator="\n"))


def save_figure(fig, path) -> None:
    """PNG bytes written atomically; matplotlib's PNG carries no timestamp."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120, metadata={"Software": None})
    atomic_write_bytes(path, buf.getvalue())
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
