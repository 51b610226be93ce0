"""The ``dustysph`` command line.

    dustysph run CASE.yaml --out DIR [--set KEY=VALUE ...]
    dustysph schema [--markdown]

Exit status: 0 success, 2 bad input (one line on stderr starting ``error:``,
nothing written), 3 the run diverged (outputs written, ``diverged: true``).
"""

from __future__ import annotations

import argparse
import sys

from .config import CaseError, load_case

EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, no usage dump
        print(f"error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def _cmd_run(args) -> int:
    from .runner import simulate, write_outputs

    case = load_case(args.case, args.set or [])
    setup = case.scene.build(case)
    _, result = simulate(case, setup, progress=None if not args.no_progress else False)
    write_outputs(args.out, case, setup, result)
    if result.diverged:
        print(f"diverged: {result.reason}", file=sys.stderr)
        return EXIT_DIVERGED
    return 0


def _cmd_schema(args) -> int:
    from .docs import case_reference_markdown, full_schema_json

    print(case_reference_markdown() if args.markdown else full_schema_json(), end="")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="dustysph", description="Two-fluid SPH with implicit pairwise drag (Monaghan 1997).")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="run one case")
    r.add_argument("case", help="case YAML file")
    r.add_argument("--out", required=True, help="output directory")
    r.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a case key by its dotted path")
    r.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    r.set_defaults(func=_cmd_run)
    s = sub.add_parser("schema", help="print the case schema (JSON) or its reference (--markdown)")
    s.add_argument("--markdown", action="store_true")
    s.set_defaults(func=_cmd_schema)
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
        return 130


if __name__ == "__main__":
    sys.exit(main())
