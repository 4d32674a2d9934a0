"""The grammar of text input, read without ever evaluating it as Python.

Text given to :meth:`TrigRing.parse`, :meth:`TrigRing.from_cs`, the half-tangent
reader, both command lines and the mechanisms' description files is read by
the tokenizer and recursive-descent parser below, which builds sympy
expressions node by node.  Nothing of the text reaches ``eval``, ``exec``,
``sympify`` or ``parse_expr``: a name is a name, never an attribute or a call
of Python.

Grammar (``expr`` is the start symbol)::

    expr    := product (("+" | "-") product)*
    product := unary (("*" | "/") unary)*
    unary   := ("+" | "-") unary | power
    power   := atom ["**" unary]            (right-associative, as in Python)
    atom    := NUMBER | NAME | NAME "(" expr ")" | "(" expr ")"
    NUMBER  := digits ["." digits] [("e" | "E") ["+" | "-"] digits]   (or ".5";
               digits may be grouped by single "_" as in Python: 1_000)
    NAME    := letter or "_", then letters, digits, "_"

``^`` means ``**`` only where the caller says so (the half-tangent text).
Nothing else is an operator: ``7//2``, ``x % 2``, ``a if b else c``,
``x.attr`` and ``f(a, b)`` are refused with a message naming the place.

Every bound of :class:`~trigfactor.core.limits.SizeLimits` that text can reach
is checked here before sympy sees the piece: the length of the text, the
nesting depth, the size of a power of a constant (``9**9**9``) and the
exponent of a non-constant (``cos(x)**1000000000``).

Examples
--------
>>> import sympy
>>> x = sympy.Symbol("x")
>>> parse_text("cos(x)**2 + 1/2", names={"x": x}, functions=TRIG_FUNCTIONS)
cos(x)**2 + 1/2
>>> parse_text("__import__('os')", names={"x": x})
Traceback (most recent call last):
...
trigfactor.errors.TrigParseError: cannot read "__import__('os')": unexpected character "'" at position 11
>>> parse_text("cos(x) + 7//2", names={"x": x}, functions=TRIG_FUNCTIONS)
Traceback (most recent call last):
...
trigfactor.errors.TrigParseError: cannot read 'cos(x) + 7//2': '//' is not an operator of the grammar (+ - * / ** and parentheses) at position 10
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

import sympy

from trigfactor.core.limits import DEFAULT_LIMITS, number_digits, short_text
from trigfactor.errors import SizeLimitError, TrigParseError

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping

    from trigfactor.core.limits import SizeLimits

__all__ = ["parse_text", "decimal_value", "excerpt", "TRIG_FUNCTIONS"]

_TOKEN = re.compile(r"""
    (?P<ws>\s+)
  | (?P<num>(?:\d(?:_?\d)*(?:\.(?:\d(?:_?\d)*)?)?|\.\d(?:_?\d)*)(?:[eE][+-]?\d(?:_?\d)*)?)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>\*\*|//|<=|>=|==|!=|[-+*/^(),<>=%@&|~.!\[\]{}:;])
""", re.X)

_COMPARISONS = ("<", ">", "<=", ">=", "==", "!=")
_ALLOWED = frozenset(("+", "-", "*", "/", "**", "(", ")", ","))
_ALLOWED_CARET = _ALLOWED | {"^"}

#: Functions of the trig grammar: cos and sin build elements; sqrt and abs are
#: read only to be refused with the walker's message ("exponent 1/2", "Abs").
TRIG_FUNCTIONS = {"cos": sympy.cos, "sin": sympy.sin, "sqrt": sympy.sqrt, "abs": sympy.Abs}

_SHOW = 120


def excerpt(text, pos=None, width=_SHOW):
    """``repr`` of ``text``, cut around position ``pos`` when it is longer than ``width``.

    Examples
    --------
    >>> excerpt("ab" * 500, 500, width=20)
    "...'abababababababababab'...(1000 characters)"
    >>> excerpt("ab" * 500, width=20)
    "'ababababab'...(1000 characters)...'ababababab'"
    """
    if len(text) <= width:
        return repr(text)
    if pos is None:
        return f"{text[:width // 2]!r}...({len(text)} characters)...{text[-(width // 2):]!r}"
    lo = max(0, pos - width // 2)
    hi = min(len(text), pos + width // 2)
    head = "..." if lo else ""
    tail = "..." if hi < len(text) else ""
    return f"{head}{text[lo:hi]!r}{tail}({len(text)} characters)"


class _Parser:
    """One text, read once; see :func:`parse_text`."""

    def __init__(self, text, names, functions, floats, caret, limits, unknown_names):
        self.text = text
        self.names = names
        self.functions = functions
        self.floats = floats
        self.caret = caret
        self.limits = limits
        self.unknown_names = unknown_names
        self.depth = 0
        self.tokens = self._tokenize(text)
        self._check_operators()
        self.i = 0
        # cos(x) met again is not built again (sympy's function construction is slow)
        self.calls = {}

    # -- errors -----------------------------------------------------------------------------
    def fail(self, problem, pos):
        raise TrigParseError(f"cannot read {excerpt(self.text, pos)}: {problem} at position {pos}",
                             self.text if len(self.text) <= _SHOW else self.text[max(0, pos - 40):pos + 40])

    # -- tokens -----------------------------------------------------------------------------
    def _tokenize(self, text):
        out = []
        pos, n = 0, len(text)
        match = _TOKEN.match
        while pos < n:
            m = match(text, pos)
            if m is None:
                self.fail(f"unexpected character {text[pos]!r}", pos)
            kind = m.lastgroup
            if kind != "ws":
                out.append((kind, m.group(), pos))
            pos = m.end()
        out.append(("end", "", n))
        return out

    def _check_operators(self):
        """Refuse an operator outside the grammar before building anything (a long text
        with a stray ``@`` at its end fails at once)."""
        allowed = _ALLOWED_CARET if self.caret else _ALLOWED
        for kind, val, pos in self.tokens:
            if kind == "op" and val not in allowed:
                if val in _COMPARISONS:
                    self.fail(f"{val!r}: a comparison is not an expression", pos)
                if val == "=":
                    self.fail("'=': an equation is not an expression (write lhs - rhs)", pos)
                self._bad_operator(val, pos)

    def peek(self):
        return self.tokens[self.i]

    def take(self):
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def expect(self, value):
        kind, val, pos = self.take()
        if val != value or kind != "op":
            self.fail(f"expected {value!r}, found {self._describe(kind, val)}", pos)

    @staticmethod
    def _describe(kind, val):
        return "the end of the input" if kind == "end" else repr(val)

    def nest(self, pos):
        self.depth += 1
        if self.depth > self.limits.max_depth:
            raise SizeLimitError(
                f"cannot read {excerpt(self.text, pos)}: nesting deeper than the limit "
                f"max_depth = {self.limits.max_depth} (see SizeLimits) at position {pos}", pos)

    # -- grammar ----------------------------------------------------------------------------
    def parse(self):
        e = self.expr()
        kind, val, pos = self.peek()
        if kind != "end":
            if val in _COMPARISONS:
                self.fail(f"{val!r}: a comparison is not an expression", pos)
            if val == "=":
                self.fail("'=': an equation is not an expression (write lhs - rhs)", pos)
            if kind == "op" and val not in ("(", ")", ","):
                self._bad_operator(val, pos)
            self.fail(f"unexpected {self._describe(kind, val)}", pos)
        return e

    def _bad_operator(self, val, pos):
        hint = "; write ** for powers" if val == "^" else ""
        self.fail(f"{val!r} is not an operator of the grammar (+ - * / ** and parentheses){hint}",
                  pos)

    def expr(self):
        terms = [self.product()]
        while True:
            kind, val, _ = self.peek()
            if kind != "op" or val not in ("+", "-"):
                break
            self.i += 1
            t = self.product()
            terms.append(t if val == "+" else -t)
        return terms[0] if len(terms) == 1 else sympy.Add(*terms)

    def product(self):
        factors = [self.unary()]
        digits = number_digits(factors[0]) if factors[0].is_Rational else 0
        while True:
            kind, val, pos = self.peek()
            if kind != "op" or val not in ("*", "/"):
                break
            self.i += 1
            f = self.unary()
            if val == "/":
                if f.is_zero is True and f.is_number:
                    self.fail("division by zero", pos)
                f = sympy.Pow(f, -1)
            if f.is_Rational:
                # a product of many large constants, each within the limit
                digits += number_digits(f)
                if digits > self.limits.max_digits:
                    raise SizeLimitError(
                        f"cannot read {excerpt(self.text, pos)}: a product of numbers of about "
                        f"{digits} digits, above the limit max_digits = {self.limits.max_digits} "
                        "(see SizeLimits)", pos)
            factors.append(f)
        return factors[0] if len(factors) == 1 else sympy.Mul(*factors)

    def unary(self):
        kind, val, pos = self.peek()
        if kind == "op" and val in ("+", "-"):
            self.i += 1
            self.nest(pos)
            e = self.unary()
            self.depth -= 1
            return -e if val == "-" else e
        return self.power()

    def power(self):
        base = self.atom()
        kind, val, pos = self.peek()
        if kind == "op" and (val == "**" or (val == "^" and self.caret)):
            self.i += 1
            self.nest(pos)
            exp = self.unary()
            self.depth -= 1
            return self._pow(base, exp, pos)
        return base

    def _pow(self, base, exp, pos):
        lim = self.limits
        if exp.is_Rational and not exp.is_Integer:
            if abs(int(exp.p)) > lim.max_exponent:
                raise lim.exceeded("max_exponent", abs(int(exp.p)), f"{_short(base)}**({exp})")
        if exp.is_Integer:
            n = abs(int(exp))
            if base.is_Rational:
                digits = n * number_digits(base)
                if digits > lim.max_digits:
                    raise SizeLimitError(
                        f"{_short(base)}**{_short(exp)}: a number of about {digits} digits, above "
                        f"the limit max_digits = {lim.max_digits} (see SizeLimits)", pos)
                if base == 0 and exp < 0:
                    self.fail("division by zero", pos)
            elif n > lim.max_exponent:
                raise SizeLimitError(
                    f"{_short(base)}**{_short(exp)}: the exponent {n} is above the limit "
                    f"max_exponent = {lim.max_exponent} (see SizeLimits)", pos)
        return sympy.Pow(base, exp)

    def atom(self):
        kind, val, pos = self.take()
        if kind == "num":
            return self._number(val, pos)
        if kind == "name":
            nxt = self.peek()
            if nxt[0] == "op" and nxt[1] == "(":
                return self._call(val, pos)
            if val in self.functions:
                self.fail(f"{val} needs an argument in parentheses", pos)
            hit = self.names.get(val)
            if hit is not None:
                return hit
            if self.unknown_names is None:
                return sympy.Symbol(val)
            self.fail(self.unknown_names(val), pos)
        if kind == "op" and val == "(":
            self.nest(pos)
            e = self.expr()
            self.expect(")")
            self.depth -= 1
            return e
        if kind == "op" and val not in ("(", ")", ",", "+", "-", "*", "/", "**", "^"):
            self._bad_operator(val, pos)
        self.fail(f"expected a number, a name or '(', found {self._describe(kind, val)}", pos)

    def _call(self, name, pos):
        self.take()                                   # "("
        self.nest(pos)
        args = [self.expr()]
        while self.peek()[1] == "," and self.peek()[0] == "op":
            self.take()
            args.append(self.expr())
        self.expect(")")
        self.depth -= 1
        key = (name, tuple(args))
        hit = self.calls.get(key)
        if hit is not None:
            return hit
        func = self.functions.get(name)
        if func is None:
            if not self.functions:
                self.fail(f"{name}(...): no functions are allowed here", pos)
            call = sympy.Function(name)(*args)
            raise TrigParseError(
                f"{_short(call)} is not a polynomial in cos/sin: the function {name} is not "
                "supported", _short(call))
        if len(args) != 1:
            self.fail(f"{name} takes one argument, not {len(args)}", pos)
        hit = self.calls[key] = func(args[0])
        return hit

    def _number(self, val, pos):
        nxt = self.peek()
        if nxt[0] == "name" and nxt[2] == pos + len(val):
            self.fail(f"malformed number {val + nxt[1]!r}", pos)
        val = val.replace("_", "")                    # 1_000, as Python writes it
        if "." in val or "e" in val or "E" in val:
            return self.floats(val, pos)
        if len(val) > self.limits.max_digits:
            raise SizeLimitError(f"a number of {len(val)} digits is above the limit max_digits = "
                                 f"{self.limits.max_digits} (see SizeLimits)", val[:40])
        return sympy.Integer(_big_int(val))


def _big_int(digits):
    """``int(digits)`` also beyond Python's 4300-digit conversion limit (through flint)."""
    if len(digits) < 4000:
        return int(digits)
    import flint
    return int(flint.fmpz(digits))


def _short(e, width=_SHOW):
    return short_text(e, width)


def decimal_value(text: str, limits: SizeLimits = DEFAULT_LIMITS) -> sympy.Rational:
    """Exact rational value of a decimal literal (``"0.1"`` -> 1/10), bounded by ``max_digits``.

    Examples
    --------
    >>> decimal_value("2.5e-3")
    1/400
    >>> decimal_value("1e999999999")
    Traceback (most recent call last):
    ...
    trigfactor.errors.SizeLimitError: 1e999999999: its exact value has about 1000000000 digits, above the limit max_digits = 100000 (see SizeLimits)
    """
    mant, _, exp = text.lower().partition("e")
    e = int(exp) if exp else 0
    whole, _, frac = mant.partition(".")
    digits = len(whole) + len(frac) + abs(e)
    if digits > limits.max_digits:
        raise SizeLimitError(f"{text}: its exact value has about {digits} digits, above the limit "
                             f"max_digits = {limits.max_digits} (see SizeLimits)", text)
    num = _big_int((whole + frac).lstrip("0") or "0")
    e -= len(frac)
    return sympy.Rational(num * 10 ** e) if e >= 0 else sympy.Rational(num, 10 ** -e)


def parse_text(text: str, *, names: Mapping[str, Any],
               functions: Mapping[str, Callable[..., Any]] | None = None,
               floats: Callable[[str, int], Any] | None = None, caret: bool = False,
               limits: SizeLimits = DEFAULT_LIMITS,
               unknown_names: Callable[[str], str] | None = None) -> sympy.Expr:
    """A sympy expression from ``text`` by the grammar of this module.

    Parameters
    ----------
    text : str
    names : dict
        ``{name: sympy object}`` for the names the text may use.
    functions : dict, optional
        ``{name: callable}`` for the function calls allowed; any other call is
        refused (with the trig walker's message when ``functions`` is not empty).
        Default: no calls at all.
    floats : callable, optional
        ``floats(literal_text, position)`` -> sympy object for a float literal;
        default: its exact decimal value.
    caret : bool
        Read ``^`` as ``**`` (the half-tangent text).
    limits : SizeLimits
    unknown_names : callable, optional
        ``unknown_names(name)`` -> message for a name not in ``names``; default:
        such a name becomes a plain ``Symbol`` (its caller reports it).

    Raises
    ------
    TrigParseError
        For anything outside the grammar, naming the place.
    SizeLimitError
        Past one of ``limits``.
    """
    if len(text) > limits.max_text:
        raise SizeLimitError(f"a text of {len(text)} characters is above the limit max_text = "
                             f"{limits.max_text} (see SizeLimits)", text[:40])
    if floats is None:
        def floats(val, pos):
            return decimal_value(val, limits)
    return _Parser(text, names, functions or {}, floats, caret, limits, unknown_names).parse()
