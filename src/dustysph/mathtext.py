"""Inline maths in the report's texts: ``$...$`` holding a small LaTeX subset.

A text writes ``$t_\\mathrm{s}$``, ``$e^{-t/\\tau}$``, ``$\\hat\\rho_\\mathrm{d}$``; the HTML report shows it
as MathML (:func:`to_mathml`, by ``latex2mathml``), the PDF as Typst maths (:func:`to_typst`, written
here from the table :data:`COMMANDS`). A literal dollar in prose is ``\\$``. Both converters accept
only the commands of the table, so that a formula that renders in one renders in the other; anything
else is a :class:`MathError` naming the formula and the command.
"""

from __future__ import annotations

import re

# LaTeX command -> Typst maths. Symbols (a name Typst knows in maths).
SYMBOLS = {
    **{g: g for g in ("alpha", "beta", "gamma", "delta", "zeta", "eta", "theta", "iota", "kappa", "lambda",
                      "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "chi", "psi", "omega",
                      "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega")},
    "epsilon": "epsilon.alt", "varepsilon": "epsilon", "phi": "phi.alt", "varphi": "phi",
    "times": "times", "cdot": "dot.op", "pm": "plus.minus", "approx": "approx", "sim": "tilde.op",
    "propto": "prop", "le": "lt.eq", "leq": "lt.eq", "ge": "gt.eq", "geq": "gt.eq", "ne": "eq.not",
    "ll": "lt.double", "gg": "gt.double", "to": "arrow.r", "infty": "infinity", "nabla": "nabla",
    "in": "in", "lesssim": "lt.tilde", "gtrsim": "gt.tilde", "coth": "coth", "arg": "arg",
    "sum": "sum", "ldots": "...",
    "exp": "exp", "ln": "ln", "log": "log", "sin": "sin", "cos": "cos", "max": "max", "min": "min",
    ",": "thin", ";": "med", "quad": "quad",
    "{": "\\{", "}": "\\}", "%": "\\%", "$": "\\$",
}
# Commands with one argument: the Typst function that takes it.
ACCENTS = {"hat": "hat", "bar": "macron", "tilde": "tilde", "dot": "dot", "vec": "arrow", "sqrt": "sqrt"}
UPRIGHT = ("mathrm", "text")       # an argument of plain letters, set upright: t_\mathrm{s} -> t_"s"
COMMANDS = sorted([*SYMBOLS, *ACCENTS, *UPRIGHT, "frac"])

_TOKEN = re.compile(r"\\([A-Za-z]+|.)|(\d+(?:\.\d+)?)|(\s+)|(.)", re.S)
_MATHS = re.compile(r"(?<!\\)\$((?:[^$\\]|\\.)+?)\$")
# Single characters: literal in LaTeX maths; in Typst those that mean something are escaped
# (a / would be a fraction, parentheses group).
_CHAR = {"/": "\\/", "(": "\\(", ")": "\\)", "[": "\\[", "]": "\\]", "|": "|", "'": "'", "-": "-", "+": "+",
         "=": "=", "<": "<", ">": ">", ",": ",", ".": ".", ":": ":", "!": "!", "*": "\\*"}


class MathError(ValueError):
    """A formula outside the subset, with the formula and the reason."""


def split_maths(text: str) -> list[str]:
    """``text`` as [prose, maths, prose, ...]: odd pieces are the formulas inside ``$...$`` (an escaped
    ``\\$`` is no delimiter and reads as ``$`` in the prose). An unpaired ``$`` is an error."""
    pieces = _MATHS.split(text)
    for i in range(0, len(pieces), 2):
        if re.search(r"(?<!\\)\$", pieces[i]):
            raise MathError(f"an unpaired '$' in '{text}' (a literal dollar is written \\$)")
        pieces[i] = pieces[i].replace("\\$", "$")
    return pieces


def _tokens(tex: str) -> list[tuple[str, str]]:
    """(kind, value): ("cmd", name), ("num", digits), ("space", ""), ("char", c)."""
    out = []
    for m in _TOKEN.finditer(tex):
        cmd, number, space, char = m.groups()
        if cmd is not None:
            if cmd not in SYMBOLS and cmd not in ACCENTS and cmd not in UPRIGHT and cmd != "frac":
                raise MathError(f"unknown command \\{cmd} in '${tex}$' (known: "
                                + " ".join("\\" + c for c in COMMANDS) + ")")
            out.append(("cmd", cmd))
        elif number is not None:
            out.append(("num", number))
        elif space is not None:
            out.append(("space", ""))
        else:
            out.append(("char", char))
    return out


def _join(atoms: list[str]) -> str:
    """Atoms space-separated (``e^(i k x)``: three variables, not Typst's one name ``ikx``), except where
    Typst would set the space that LaTeX does not: beside an upright string (``"d"t``, where a space
    after ``"d"`` prints) and beside a bar (``m|v|``: spaced bars print as spaced relations), but two
    bars keep theirs (``||`` is Typst's double bar)."""
    out = ""
    for i, atom in enumerate(atoms):
        before = atoms[i - 1] if i else ""
        glued = atom.startswith('"') or before.startswith('"') or (atom == "|") != (before == "|")
        out += atom if not i or glued else " " + atom
    return out


class _Parser:
    """Recursive descent over the tokens of one formula, writing Typst maths."""

    def __init__(self, tex: str):
        self.tex, self.tokens, self.i = tex, _tokens(tex), 0

    def fail(self, why: str):
        raise MathError(f"{why} in '${self.tex}$'")

    def peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def skip_spaces(self):
        while self.peek() == ("space", ""):
            self.i += 1

    def sequence(self, closing: bool) -> str:
        """Atoms up to a closing brace (``closing``) or the end, with their scripts, space-separated."""
        atoms = []
        while True:
            self.skip_spaces()
            tok = self.peek()
            if tok is None:
                if closing:
                    self.fail("a '{' never closed")
                return _join(atoms)
            if tok == ("char", "}"):
                if not closing:
                    self.fail("a '}' never opened")
                self.i += 1
                return _join(atoms)
            if tok[0] == "char" and tok[1] in "_^":
                if not atoms:
                    self.fail(f"'{tok[1]}' with nothing before it")
                self.i += 1
                atoms[-1] += tok[1] + self.argument(script=True)
                continue
            atoms.append(self.atom())

    def argument(self, script: bool = False) -> str:
        """One argument: a braced group or a single atom; a script's group in parentheses."""
        self.skip_spaces()
        tok = self.peek()
        if tok is None:
            self.fail("an argument missing")
        if tok == ("char", "{"):
            self.i += 1
            inner = self.sequence(closing=True)
            return f"({inner})" if script else inner
        return self.atom()

    def braced_text(self, cmd: str) -> str:
        """The plain letters of \\mathrm{...} or \\text{...}, as a Typst string."""
        self.skip_spaces()
        if self.peek() != ("char", "{"):
            self.fail(f"\\{cmd} without {{...}}")
        start = self.i = self.i + 1
        while self.peek() not in (None, ("char", "}")):
            if self.peek()[0] == "cmd":
                self.fail(f"a command inside \\{cmd}{{...}}")
            self.i += 1
        if self.peek() is None:
            self.fail("a '{' never closed")
        text = "".join(" " if k == "space" else v for k, v in self.tokens[start:self.i])
        self.i += 1
        return '"' + text.replace('"', '\\"') + '"'

    def atom(self) -> str:
        kind, value = self.peek()
        self.i += 1
        if kind == "num":
            return value
        if kind == "char":
            if value == "{":
                return self.sequence(closing=True)
            if value.isalpha():
                return value
            if value in _CHAR:
                return _CHAR[value]
            self.fail(f"the character '{value}' is not in the subset")
        if value in UPRIGHT:
            return self.braced_text(value)
        if value in ACCENTS:
            return f"{ACCENTS[value]}({self.argument()})"
        if value == "frac":
            return f"({self.argument()})/({self.argument()})"
        return SYMBOLS[value]


def to_typst(tex: str) -> str:
    """One formula (the inside of ``$...$``) as Typst maths: ``t_\\mathrm{s}`` -> ``t_"s"``,
    ``e^{-t/\\tau}`` -> ``e^(- t \\/ tau)``; a :class:`MathError` outside the subset."""
    return _Parser(tex).sequence(closing=False)


def to_mathml(tex: str) -> str:
    """One formula as inline MathML (``<math ...>``); the same subset as :func:`to_typst` (checked
    by it first), converted by ``latex2mathml``. \\mathrm{...} is set as text, which MathML shows upright
    (latex2mathml's <mi> of one letter would be italic)."""
    to_typst(tex)
    from latex2mathml.converter import convert

    return convert(re.sub(r"\\mathrm(?![A-Za-z])", r"\\text", tex))
