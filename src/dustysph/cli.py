"""The ``dustysph`` command line.

    dustysph run CASE.yaml --out DIR [--set KEY=VALUE ...] [--allow-outside-project]
                 [--max-particles N] [--max-steps N] [--max-rows N] [--no-progress]
    dustysph check CASE.yaml [--set KEY=VALUE ...] [--max-...]
    dustysph schema [--markdown]

Exit status: 0 success, 2 bad input (one line on stderr starting ``error:``
and naming the key, nothing written), 3 the run diverged (outputs written,
``diverged: true`` in summary.json), 130 interrupted.

Every input is checked before anything is computed or written: the case
(``config.load_case``), the resource limits (``config.Limits``: flags, else
the DUSTYSPH_MAX_* environment variables, else the defaults) and the output
directory (``io.check_out_dir``: inside the working directory unless
``--allow-outside-project``, never a system directory).
"""

from __future__ import annotations

import argparse
import importlib.util
import sys

from .config import CaseError, Limits, load_case

EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, no usage dump
        print(f"error: {' '.join(str(message).split())}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def _limits(args) -> Limits:
    return Limits.from_env(particles=args.max_particles, steps=args.max_steps, rows=args.max_rows)


def _cmd_run(args) -> int:
    from .io import check_out_dir
    from .runner import invalidate, prepare, simulate, write_outputs

    limits = _limits(args)
    out = check_out_dir(args.out, allow_outside=args.allow_outside_project)
    case = load_case(args.case, args.set or [], limits=limits)
    setup = prepare(case, limits)
    invalidate(out)  # only now that the input is known to be good
    _, result = simulate(case, setup, progress=None if not args.no_progress else False)
    write_outputs(out, case, setup, result)
    print(f"dustysph: {case.scene.NAME}: {result.frames[-1][0]} of {setup.steps} steps "
          f"in {result.wall_time:.3g} s -> {out}", file=sys.stderr)
    if result.diverged:
        print(f"diverged: {result.reason}", file=sys.stderr)
        return EXIT_DIVERGED
    return 0


def _cmd_check(args) -> int:
    from .runner import prepare

    limits = _limits(args)
    case = load_case(args.case, args.set or [], limits=limits)
    setup = prepare(case, limits)
    print(f"ok: {args.case}: scene {case.scene.NAME}, {setup.state.gas.n} gas + {setup.state.dust.n} dust "
          f"particles, {setup.steps} steps of dt = {setup.dt:.6g}, case sha256 {case.hash[:16]}")
    return 0


def _cmd_schema(args) -> int:
    from .docs import case_reference_markdown, full_schema_json

    print(case_reference_markdown() if args.markdown else full_schema_json(), end="")
    return 0


def _add_case_arguments(p) -> None:
    p.add_argument("case", help="case YAML file")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a case key by its dotted path")
    for name, flag in Limits.FLAGS.items():
        p.add_argument(flag, type=int, default=None, metavar="N", dest=f"max_{name}",
                       help=f"refuse a case needing more {name} than N "
                            f"(default: ${Limits.ENV[name]}, else {getattr(Limits, name)})")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="dustysph", description="Two-fluid SPH with implicit pairwise drag (Monaghan 1997).")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    r = sub.add_parser("run", help="run one case")
    _add_case_arguments(r)
    r.add_argument("--out", required=True, help="output directory (inside the working directory)")
    r.add_argument("--allow-outside-project", action="store_true",
                   help="allow --out outside the working directory (system directories stay refused)")
    r.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    r.set_defaults(func=_cmd_run)

    c = sub.add_parser("check", help="validate a case (and its --set overrides and limits) without running it")
    _add_case_arguments(c)
    c.set_defaults(func=_cmd_check)

    s = sub.add_parser("schema", help="print the case schema (JSON) or its reference (--markdown)")
    s.add_argument("--markdown", action="store_true")
    s.set_defaults(func=_cmd_schema)

    # Hook: `dustysph bench` lives in dustysph/bench.py, which adds its own
    # subparser through bench.add_parser(sub).  Absent module: no subcommand.
    if importlib.util.find_spec(f"{__package__}.bench") is not None:
        from . import bench

        bench.add_parser(sub)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except CaseError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
