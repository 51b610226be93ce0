"""Inline maths in the report's texts: ``$...$`` holding a small LaTeX subset.

A text writes ``$t_\\mathrm{s}$``, ``$e^{-t/\\tau}$``, ``$\\hat\\rho_\\mathrm{d}$``; the HTML report shows it
as MathML (:func:`to_mathml`, by ``latex2mathml``), the PDF as Typst maths (:func:`to_typst`, written
here from the table :data:`COMMANDS`). A literal dollar in prose is ``\\$``. Both converters accept
only the commands of the table, so that a formula that renders in one renders in the other; anything
else is a :class:`MathError` naming the formula and the command.

The texts the code writes (a variation's label, where a verdict holds, a convergence order, a table's
cell) carry the same markup; where a text is read as plain text (a terminal, a CSV beside a figure,
a page title) :func:`plain` writes its formulas in Unicode (``$h/\\Delta x \\in \\{2\\}$`` -> "h/Δx ∈ {2}"),
and the report's tables measure a formula by that form (:func:`shown_length`). The figures set the
same formulas with matplotlib's mathtext, which knows every command of the table (``\\le`` and ``\\ge``
as ``\\leq`` and ``\\geq``: :func:`to_matplotlib`).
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
    "sum": "sum", "ldots": "...", "langle": "chevron.l", "rangle": "chevron.r",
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
            return self.group(self.sequence(closing=True), script)
        return self.text(self.atom())

    @staticmethod
    def group(inner: str, script: bool) -> str:
        """A braced argument's text: in parentheses where it is a script (Typst's ``x_(a b)``)."""
        return f"({inner})" if script else inner

    @staticmethod
    def text(atom) -> str:
        """An atom's text (:meth:`atom` gives it as it is)."""
        return atom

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


# ---------------------------------------------------------------- the same formulas as plain text

_GREEK_NAMES = ("alpha beta gamma delta zeta eta theta iota kappa lambda mu nu xi pi rho sigma tau chi psi omega "
                "Gamma Delta Theta Lambda Xi Pi Sigma Phi Psi Omega epsilon varepsilon phi varphi")
GREEK = dict(zip(_GREEK_NAMES.split(), "αβγδζηθικλμνξπρστχψωΓΔΘΛΞΠΣΦΨΩϵεϕφ", strict=True))
# LaTeX command -> Unicode. Relations and operators are spaced as LaTeX spaces them (_RELATIONS, _OPERATORS).
UNICODE = {
    **GREEK, "times": "×", "cdot": "·", "pm": "±", "approx": "≈", "sim": "∼", "propto": "∝", "le": "≤",
    "leq": "≤", "ge": "≥", "geq": "≥", "ne": "≠", "ll": "≪", "gg": "≫", "to": "→", "infty": "∞", "nabla": "∇",
    "in": "∈", "lesssim": "≲", "gtrsim": "≳", "sum": "∑", "ldots": "…", "langle": "⟨", "rangle": "⟩",
    **{f: f for f in ("coth", "arg", "exp", "ln", "log", "sin", "cos", "max", "min")},
    ",": "\u2009", ";": "\u2005", "quad": "\u2003", "{": "{", "}": "}", "%": "%", "$": "$",  # thin, 4-per-em, em space
}
_RELATIONS = set("=<>") | {"≈", "∼", "∝", "≤", "≥", "≠", "≪", "≫", "→", "∈", "≲", "≳"}
_OPERATORS = {"+", "−", "×", "·", "±"}
_FUNCTIONS = {"coth", "arg", "exp", "ln", "log", "sin", "cos", "max", "min"}
_COMBINING = {"hat": "\u0302", "bar": "\u0304", "tilde": "\u0303", "dot": "\u0307", "vec": "\u20d7"}
_SUPER = str.maketrans("0123456789+−=()ni", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ")
_SUB = str.maketrans("0123456789+−=()aehijklmnoprstuvxβγρφχ", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓᵦᵧᵨᵩᵪ")


def _script(text: str, table: dict, mark: str) -> str:
    """A sub- or superscript in Unicode where every character has one (tₛ, 10⁻⁴), else marked (θ_g, e^(−t/τ))."""
    if text and all(ord(c) in table for c in text):
        return text.translate(table)
    return mark + (text if len(text) == 1 or (mark == "_" and text.isalnum()) else f"({text})")


def _wrapped(text: str) -> str:
    """A fraction's part in parentheses unless it is one word: a/b, (a + b)/2."""
    return text if re.fullmatch(r"[\w.\u0300-\u036f]+", text) else f"({text})"


class _PlainParser(_Parser):
    """The formula's tokens (the parser of :func:`to_typst`) written as Unicode text."""

    def sequence(self, closing: bool) -> str:
        atoms = []  # (text, kind): kind "rel", "op", "fn", "open", ",", "frac" or "" (an operand)
        while True:
            self.skip_spaces()
            tok = self.peek()
            if tok is None or tok == ("char", "}"):
                if tok is None and closing:
                    self.fail("a '{' never closed")
                if tok is not None and not closing:
                    self.fail("a '}' never opened")
                self.i += tok is not None
                return self.joined(atoms)
            if tok[0] == "char" and tok[1] in "_^":
                if not atoms:
                    self.fail(f"'{tok[1]}' with nothing before it")
                self.i += 1
                arg = self.argument(script=True)
                text, kind = atoms[-1]
                atoms[-1] = (text + _script(arg, _SUB if tok[1] == "_" else _SUPER, tok[1]),
                             kind if kind in ("fn", "frac") else "")
                continue
            atoms.append(self.atom())

    @staticmethod
    def joined(atoms) -> str:
        """Relations spaced on both sides, binary operators too (a sign that opens a group is not binary),
        a comma followed by a space, a function name set off from an operand on either side, and a fraction
        from what it multiplies ("1/2 K", "(b/2) coth(b/2)")."""
        out = ""
        for i, (text, kind) in enumerate(atoms):
            before = atoms[i - 1][1] if i else "open"
            if kind == "rel" or (kind == "op" and before not in ("open", "rel", "op", ",")):
                out = out.rstrip(" ") + (" " if out else "") + text + " "
            elif (kind in ("", "frac") and before in ("fn", "frac")) or (kind == "fn" and before in ("", "frac")):
                out += " " + text
            else:
                out += text + (" " if kind == "," else "")
        return out.strip(" ")

    @staticmethod
    def group(inner: str, script: bool) -> str:
        return inner  # (a script's text is marked by _script, not by parentheses)

    @staticmethod
    def text(atom) -> str:
        return atom[0]  # (atom gives (text, kind))

    def atom(self):
        kind, value = self.peek()
        self.i += 1
        if kind == "num":
            return value, ""
        if kind == "char":
            if value == "{":
                return self.sequence(closing=True), ""
            if value.isalpha():
                return value, ""
            if value not in _CHAR:
                self.fail(f"the character '{value}' is not in the subset")
            text = {"-": "−", "'": "′"}.get(value, value)
            return text, ("rel" if text in _RELATIONS else "op" if text in _OPERATORS else "open" if text in "([" else
                          "," if text in ",;" else "")
        if value in UPRIGHT:
            return self.braced_text(value)[1:-1].replace('\\"', '"'), ""
        if value in ACCENTS:
            arg = self.argument()
            if value == "sqrt":
                return "√" + (arg if len(arg) == 1 else f"({arg})"), ""
            return (arg if len(arg) == 1 else f"({arg})") + _COMBINING[value], ""
        if value == "frac":
            top, bottom = self.argument(), self.argument()
            return f"{_wrapped(top)}/{_wrapped(bottom)}", "frac"
        text = UNICODE[value]
        return text, ("rel" if text in _RELATIONS else "op" if text in _OPERATORS else "fn" if value in _FUNCTIONS
                      else "")


def formula_plain(tex: str) -> str:
    """One formula as Unicode text: ``h/\\Delta x \\in \\{2\\}`` -> "h/Δx ∈ {2}", ``t_\\mathrm{s}`` -> "tₛ",
    ``e^{-t/\\tau}`` -> "e^(−t/τ)"; a :class:`MathError` outside the subset (checked by :func:`to_typst`)."""
    to_typst(tex)
    return _PlainParser(tex).sequence(closing=False)


def plain(text: str) -> str:
    """A text with its ``$...$`` formulas in Unicode (:func:`formula_plain`) and ``\\$`` as a dollar: how a
    text with maths reads where no maths is set (a terminal, a CSV, a page title)."""
    pieces = split_maths(text)
    return "".join(formula_plain(p) if i % 2 else p for i, p in enumerate(pieces))


def shown_length(text: str) -> int:
    """How many characters ``text`` takes as printed: its formulas as their Unicode form (a table's column
    is as wide as what it shows, not as its markup)."""
    return len(plain(text))


def has_maths(text: str) -> bool:
    """Whether ``text`` holds a ``$...$`` formula."""
    return len(split_maths(text)) > 1


def to_matplotlib(text: str) -> str:
    """A text with ``$...$`` formulas as matplotlib's mathtext takes it: every formula checked against the
    subset, ``\\le`` and ``\\ge`` (which mathtext lacks) as ``\\leq`` and ``\\geq``."""
    pieces = split_maths(text)
    for formula in pieces[1::2]:
        to_typst(formula)
    return _MATHS.sub(lambda m: "$" + re.sub(r"\\(le|ge)(?![A-Za-z])", r"\\\1q", m.group(1)) + "$", text)


def to_mathml(tex: str) -> str:
    """One formula as inline MathML (``<math ...>``); the same subset as :func:`to_typst` (checked
    by it first), converted by ``latex2mathml``. \\mathrm{...} is set as text, which MathML shows upright
    (latex2mathml's <mi> of one letter would be italic)."""
    to_typst(tex)
    from latex2mathml.converter import convert

    return convert(re.sub(r"\\mathrm(?![A-Za-z])", r"\\text", tex))
