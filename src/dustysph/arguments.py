"""The argument parser of the project's command lines (``dustysph``, ``python -m dustysph.bench``).

Bad input on a command line gets what bad input in a case gets: one line on stderr starting
``error:``, exit status 2 (:data:`EXIT_BAD_INPUT`), no usage dump; ``--help`` shows every option's
default.
"""

from __future__ import annotations

import argparse
import sys

EXIT_BAD_INPUT = 2


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows every option's default, except where there is none (None, False) or the help says it already."""

    def _get_help_string(self, action):
        text = action.help or ""
        if action.default in (None, False, argparse.SUPPRESS) or "default" in text:
            return text
        return super()._get_help_string(action)


class Parser(argparse.ArgumentParser):
    """``argparse.ArgumentParser`` with the project's error line and help (:class:`HelpFormatter`)."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)

    def _add_action(self, action):  # an option without help still shows its default
        if action.help is None and action.option_strings and action.default not in (None, False):
            action.help = "(default: %(default)s)"
        return super()._add_action(action)

    def error(self, message):  # one line, exit 2, no usage dump
        print(f"error: {' '.join(str(message).split())}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)
