"""The ``dustysph`` command line.

    dustysph run CASE.yaml --out DIR [--set KEY=VALUE ...] [--max-particles N] [--max-steps N]
                 [--max-rows N] [--max-seconds N] [--max-memory MB] [--references] [--no-progress]
    dustysph check CASE.yaml [--set KEY=VALUE ...] [--max-...] [--references]
    dustysph glass CASE.yaml --out FILE.glass [--set KEY=VALUE ...]
    dustysph plot RUN_DIR [--out FILE.svg|FILE.png] [--field NAME] [--frame K]
    dustysph schema [--markdown]
    dustysph verdicts results/claims.csv [--report FILE ...]
    dustysph --version

Exit status: 0 success, 2 bad input (one line on stderr starting ``error:``
and naming the key, nothing written), 3 the run diverged or reached an
unphysical state (outputs written, ``diverged: true`` in summary.json),
130 interrupted (SIGINT), 143 terminated (SIGTERM); an interrupted run
leaves neither its own outputs nor the previous ones.

Every input is checked before anything is computed or written: the case
(``config.load_case``), the resource limits (``config.Limits``: flags, else
the DUSTYSPH_MAX_* environment variables, else the defaults), the setup
(``runner.check_setup``, which ``check`` runs too) and the output directory
(``io.check_out_dir``: any directory the user can write to except the
system directories; at most ``io.MAX_NEW_DIRS`` missing levels are created).
The output directory is then opened once and locked (``io.OutputDir``): a
second run into the same directory at the same time is refused.  What can
only fail when writing (a full disk) exits 2 with one line, and leaves no
half-written outputs.

A scene's exact references that cost more than the run itself (the frozen exact solution of the SPH
drag system: a dense eigendecomposition or expm_multiply of every unknown) are computed only with
``--references``; without it summary.json says they were skipped, and why, in one line
(``references``), and the run's line on stderr repeats it.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import signal
import sys

from . import __version__
from .arguments import EXIT_BAD_INPUT, Parser
from .case import CaseError
from .config import Limits, load_case

EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130
EXIT_TERMINATED = 128 + signal.SIGTERM


class Terminated(BaseException):
    """SIGTERM arrived; raised from the signal handler so that every cleanup runs."""


def _on_sigterm(signum, frame):
    raise Terminated


def _limits(args) -> Limits:
    return Limits.from_env(**{name: getattr(args, f"max_{name}") for name in Limits.FLAGS})


def _check_free_space(out, case, setup) -> None:
    from .io import free_bytes
    from .runner import BYTES_PER_ROW_AT_LEAST

    from .memory import frame_bytes

    rows = (setup.state.gas.n + setup.state.dust.n) * (setup.steps // case["output.every"] + 2)
    # particles.csv, and beside it until it is written the frames' scratch file (runner.SpilledFrames, at most)
    need, free = rows * BYTES_PER_ROW_AT_LEAST + frame_bytes(rows, setup.model.dim), free_bytes(out)
    if free is not None and need > free:
        raise CaseError("--out", f"particles.csv (and the frames kept on disk until it is written) needs at least "
                                 f"{need / 1e6:.3g} MB, but only {free / 1e6:.3g} MB are free on the filesystem of {out}")


def _cmd_run(args) -> int:
    from .io import OutputDir, OutputInUse, check_out_dir
    from .runner import OUTPUTS, SpilledFrames, invalidate, prepare, simulate, write_outputs

    limits = _limits(args)
    out = check_out_dir(args.out, names=OUTPUTS)
    case = load_case(args.case, args.set or [], limits=limits)
    setup = prepare(case, limits, args.references)
    _check_free_space(out, case, setup)
    try:
        od = OutputDir.open(out)
    except OSError as exc:
        raise CaseError("--out", f"cannot open {out}: {exc.strerror or exc}") from None
    with od:
        try:
            od.lock()
        except OutputInUse:
            raise CaseError("--out", f"{out} is in use by another dustysph run; wait for it to finish "
                                     "or choose another --out") from None
        invalidate(od)  # only now that the input is known to be good, and the directory is ours
        try:
            scratch = od.scratch("particles.csv")  # the output frames, on disk until they are written (SpilledFrames)
        except OSError as exc:
            raise CaseError("--out", f"cannot write in {out}: {exc.strerror or exc}") from None
        try:
            _, result = simulate(case, setup, progress=None if not args.no_progress else False,
                                 frames=SpilledFrames(scratch))
            summ = write_outputs(od, case, setup, result, args.references)
        except OSError as exc:
            name = exc.filename or "the outputs"
            raise CaseError("--out", f"cannot write {name} in {out}: {exc.strerror or exc}; nothing was kept") \
                from None
        finally:
            os.close(scratch)
    if summ["references"].startswith("skipped"):
        print(f"references {summ['references']}", file=sys.stderr)
    print(f"dustysph: {case.scene.NAME}: {result.frames[-1].step} of {setup.steps} steps "
          f"in {result.wall_time:.3g} s -> {out}", file=sys.stderr)
    if result.diverged:
        print(f"diverged: {result.reason}", file=sys.stderr)
        return EXIT_DIVERGED
    return 0


def _cmd_check(args) -> int:
    from .memory import megabytes
    from .runner import build, check_setup, count_pairs, estimate_bytes

    limits = _limits(args)
    case = load_case(args.case, args.set or [], limits=limits)
    setup = build(case)
    seconds = check_setup(case, setup, limits, args.references)
    peak, _ = estimate_bytes(case, setup, count_pairs(setup), args.references)
    print(f"ok: {args.case}: scene {case.scene.NAME}, {setup.state.gas.n} gas + {setup.state.dust.n} dust "
          f"particles, {setup.steps} steps of dt = {setup.dt:.6g}, about {seconds:.2g} s of computing and "
          f"{megabytes(peak)} of memory, case sha256 {case.hash[:16]}")
    return 0


def _cmd_glass(args) -> int:
    """Relax the glass a case asks for (layout.kind glass) and write it to --out (``glass.write_glass``)."""
    from pathlib import Path

    from . import glass

    out = Path(args.out)
    if out.suffix != ".glass":
        raise CaseError("--out", f"a glass file's name ends in .glass, got {out}")
    if not out.parent.is_dir():
        raise CaseError("--out", f"no such directory: {out.parent}")
    case = load_case(args.case, [*(args.set or []), "layout.glass_file="])  # made here, not read
    if case["layout.kind"] != "glass":
        raise CaseError("layout.kind", "dustysph glass makes the glass of a case with layout.kind glass "
                                       "(add --set layout.kind=glass --set layout.interleave=coincident)")
    try:
        g = glass.relax(case["gas.n"], case["kernel.h_factor"], case["layout.seed"], case["domain.dim"])
    except (ValueError, RuntimeError) as exc:
        raise CaseError("kernel.h_factor", str(exc)) from None
    try:
        glass.write_glass(out, g)
    except OSError as exc:
        raise CaseError("--out", f"cannot write {out}: {exc.strerror or exc}; nothing was kept") from None
    m = g.meta
    print(f"dustysph: glass of {m['n']}^{m['dim']} at h/dx = {m['h_over_dx']:g} (seed {m['seed']}): "
          f"{m['iterations']} iterations, density uniform to {100 * m['density_rms']:.2g} % rms -> {out}",
          file=sys.stderr)
    return 0


def _read_particles(run_dir):
    """A run's particles.csv as a DataFrame, or a CaseError naming what is wrong with it."""
    from pathlib import Path

    import pandas as pd

    from .io import particle_columns

    run = Path(run_dir)
    if not run.is_dir():
        raise CaseError("RUN_DIR", f"no such directory: {run}")
    path = run / "particles.csv"
    if not path.is_file():
        raise CaseError("RUN_DIR", f"{run} holds no particles.csv (written by dustysph run CASE --out {run})")
    try:
        frame = pd.read_csv(path)
    except (OSError, ValueError) as exc:  # pandas' ParserError and EmptyDataError are ValueErrors
        raise CaseError("RUN_DIR", f"cannot read {path}: {' '.join(str(exc).split())}") from None
    dim = 3 if "z" in frame.columns else 2 if "y" in frame.columns else 1
    missing = [c for c in particle_columns(dim) if c not in frame.columns]
    if missing or not len(frame):
        raise CaseError("RUN_DIR", f"{path} is not a dustysph particles.csv: "
                                   + (f"no column {missing[0]}" if missing else "no rows"))
    return frame


def _cmd_plot(args) -> int:
    """Draw a run's particles (``plots.particles``): 1D profiles, 2D/3D scatter renders."""
    from pathlib import Path

    from .io import atomic_write_bytes

    frame = _read_particles(args.run_dir)
    from .plots import particles, style

    out = Path(args.out) if args.out else Path(args.run_dir) / "particles.svg"
    if out.suffix not in (".svg", ".png"):
        raise CaseError("--out", f"a picture's name ends in .svg or .png, got {out}")
    if not out.parent.is_dir():
        raise CaseError("--out", f"no such directory: {out.parent}")
    dim = particles.dim_of(frame)
    fields = particles.field_names(frame)
    field = args.field or ("rhohat" if dim == 1 else "speed")
    if field not in fields:
        raise CaseError("--field", f"unknown field {field!r}; this run has {', '.join(fields)}")
    n = len(particles.frame_steps(frame))
    if args.frame is not None and not -n <= args.frame < n:
        raise CaseError("--frame", f"{args.frame} is out of range: the run has {n} frames, 0 to {n - 1} "
                                   "(or -1 for the last)")
    index = None if args.frame is None else args.frame % n
    title = Path(args.run_dir).resolve().name
    if dim == 1:
        fig = particles.profile_figure(frame, field, None if index is None else [index], title=title)
    else:
        fig = particles.scatter_figure(frame, field, n - 1 if index is None else index, title=title)
    data = style.figure_bytes(fig, out.suffix)
    try:
        atomic_write_bytes(out, data)
    except OSError as exc:
        raise CaseError("--out", f"cannot write {out}: {exc.strerror or exc}; nothing was kept") from None
    print(f"dustysph: {dim}D, {n} frames, {field} -> {out}", file=sys.stderr)
    return 0


def _cmd_schema(args) -> int:
    from .docs import case_reference_markdown, full_schema_json

    print(case_reference_markdown() if args.markdown else full_schema_json(), end="")
    return 0


def _cmd_verdicts(args) -> int:
    from pathlib import Path

    from . import verdicts

    try:
        rows = verdicts.read(args.claims)
    except ValueError as exc:
        raise CaseError("claims", str(exc)) from None
    print("\n".join(verdicts.summary(rows)))
    made = [r for r in args.report if Path(r).is_file()]
    print(f"the report: {' or '.join(made)}" if made else f"no report built yet ({' or '.join(args.report)})")
    return 0


def _add_case_arguments(p) -> None:
    p.add_argument("case", help="case YAML file (its name must end in .yaml or .yml)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a case key by its dotted path; VALUE is read as YAML 1.2 (default: none)")
    p.add_argument("--references", action="store_true",
                   help="also compute the scene's exact references that cost more than the run itself (the frozen "
                        "exact solution of the SPH drag system of single_dust, two_streams and dustybox: a dense "
                        "eigendecomposition or expm_multiply of every unknown), and count them in the time and "
                        "memory estimates (default: skipped, and summary.json's 'references' says so)")
    for name, flag in Limits.FLAGS.items():
        default = getattr(Limits, name)
        if name in Limits.DEFAULT_TEXT:
            default = f"{Limits.DEFAULT_TEXT[name]}, here {default}".replace("%", "%%")  # (argparse formats help with %)
        p.add_argument(flag, type=int, default=None, metavar="N", dest=f"max_{name}",
                       help=f"refuse a case needing more {Limits.WHAT[name]} than N "
                            f"(default: ${Limits.ENV[name]}, else {default})")


def build_parser() -> argparse.ArgumentParser:
    from .io import MAX_NEW_DIRS

    p = Parser(prog="dustysph", description="Two-fluid SPH with implicit pairwise drag (Monaghan 1997).")
    p.add_argument("--version", action="version", version=f"dustysph {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)

    r = sub.add_parser("run", help="run one case")
    _add_case_arguments(r)
    r.add_argument("--out", required=True,
                   help="output directory: any directory you can write to, except the system directories; "
                        f"up to {MAX_NEW_DIRS} missing levels are created (required)")
    r.add_argument("--allow-outside-project", action="store_true",
                   help="no effect, kept so that old scripts still run: --out may be outside the working "
                        "directory without it")
    r.add_argument("--no-progress", action="store_true",
                   help="never show a progress bar (default: a bar on a terminal, for runs of 50 steps or more)")
    r.set_defaults(func=_cmd_run)

    c = sub.add_parser("check", help="validate a case (its --set overrides, the setup and the limits) without "
                                     "running it")
    _add_case_arguments(c)
    c.set_defaults(func=_cmd_check)

    g = sub.add_parser("glass", help="relax the glass of a case with layout.kind glass and write it "
                                     "(to pass back as layout.glass_file)")
    g.add_argument("case", help="case YAML file (its name must end in .yaml or .yml)")
    g.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a case key by its dotted path, as for run (default: none)")
    g.add_argument("--out", required=True, help="the glass file to write, FILE.glass (required)")
    g.set_defaults(func=_cmd_glass)

    pl = sub.add_parser("plot", help="draw a run's particles.csv: v and a field against x (1D), the particles "
                                     "coloured by a field (2D; a slice through the middle in 3D)")
    pl.add_argument("run_dir", metavar="RUN_DIR", help="a run's output directory (dustysph run CASE --out RUN_DIR)")
    pl.add_argument("--out", help="the picture to write, .svg or .png (default: RUN_DIR/particles.svg)")
    pl.add_argument("--field", help="what colours the particles (2D, 3D) or is drawn beside v (1D): speed (|v|), "
                                    "v or vx/vy/vz, rhohat, theta, m (default: speed in 2D and 3D, rhohat in 1D)")
    pl.add_argument("--frame", type=int, metavar="K",
                    help="the output frame to draw, 0 the first, -1 the last (default: the last in 2D and 3D, "
                         "up to four from first to last in 1D)")
    pl.set_defaults(func=_cmd_plot)

    s = sub.add_parser("schema", help="print the case schema (JSON) or its reference (--markdown)")
    s.add_argument("--markdown", action="store_true",
                   help="print the Markdown reference of cases/README.md (default: the JSON schema)")
    s.set_defaults(func=_cmd_schema)

    v = sub.add_parser("verdicts", help="print the verdicts of a claims.csv, one line per section, and "
                                        "where the report is")
    v.add_argument("claims", help="the claims step's verdicts file (results/claims.csv)")
    v.add_argument("--report", action="append", default=None, metavar="FILE",
                   help="the report to point to (default: report/dustysph.html and report/dustysph.pdf)")
    v.set_defaults(func=_cmd_verdicts)

    from . import ahead_build

    ahead_build.add_parser(sub)

    # Hook: `dustysph bench` lives in dustysph/bench.py, which adds its own
    # subparser through bench.add_parser(sub).  Absent module: no subcommand.
    if importlib.util.find_spec(f"{__package__}.bench") is not None:
        from . import bench

        bench.add_parser(sub)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if getattr(args, "command", None) == "verdicts" and args.report is None:
        args.report = ["report/dustysph.html", "report/dustysph.pdf"]
    try:
        previous = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not the main thread (an embedding program): its own handlers stay
        previous = None
    try:
        return args.func(args)
    except CaseError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Terminated:
        print("error: terminated (SIGTERM); nothing was kept", file=sys.stderr)
        return EXIT_TERMINATED
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
