r"""Roots and absolute values as new variables with polynomial relations, for
:mod:`rotors.symbolic`.

A fractional power :math:`B^{p/q}` of a non-constant :math:`B = N/D` becomes :math:`r^p` with a new
variable :math:`r` and the relation :math:`r^q D - N = 0`; an absolute value :math:`|e|` of a real
:math:`e = N/D` becomes a new variable :math:`A` with :math:`A^2 D^2 - N^2 = 0`. Both relations
hold for the principal value at every point where the expression is defined, so every identity
proved with them is true; what they do not carry is the sign (:math:`r \ge 0`, :math:`A \ge 0`),
so identities that need it are proved only through the caller's ``nonnegative`` expressions: if
:math:`B \equiv c M^q` with a number :math:`c > 0` (or :math:`e \equiv c M`) modulo the
relations for a declared :math:`M \ge 0`, the power is :math:`c^{p/q} M^p` (the absolute value
:math:`|c| M`), and a declared factor of a radicand is split off, :math:`(M z)^{p/q} = M^{p/q}
z^{p/q}`; :math:`|ab| = |a||b|` always. A radicand that reduces to a
constant is evaluated exactly, which is how :math:`\sqrt{s^2 + x^2 + y^2 + z^2}` becomes 1 for a
unit quaternion.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

import sympy as sp

from ._relations import Relations


class Radicals:
    """Replace roots and absolute values, innermost first, by variables recorded in ``relations``.

    Parameters
    ----------
    relations
        The checker's ``_Relations``; a new variable's relation is added in front of the lex
        order, so its leading term is a power of the new variable.
    is_zero
        Decides (soundly) whether an expression in the variables vanishes modulo the relations.
    remainder
        The remainder of a polynomial modulo the relations (the canonical form used as a key).
    real
        Variables known to take real values.
    """

    def __init__(
        self,
        relations: Relations,
        is_zero: Callable[[sp.Expr], bool],
        remainder: Callable[[sp.Expr], sp.Expr],
        real: Iterable[sp.Symbol],
    ) -> None:
        self.relations = relations
        self.is_zero = is_zero
        self.remainder = remainder
        self.real = set(real)
        self.nonnegative: list[sp.Expr] = []
        self._roots: dict[tuple[sp.Expr, sp.Expr, int], sp.Symbol] = {}
        self._absolutes: dict[tuple[sp.Expr, sp.Expr], sp.Symbol] = {}
        self._memo: dict[sp.Expr, sp.Expr] = {}

    def declare_nonnegative(self, expr: sp.Expr) -> None:
        """Record an expression (in the variables, already eliminated) assumed to be ``>= 0``."""
        self.nonnegative.append(expr)

    def eliminate(self, expr: sp.Expr) -> sp.Expr:
        """``expr`` with every non-constant fractional power and absolute value replaced."""
        if expr in self._memo:
            return self._memo[expr]
        if not expr.args or not expr.free_symbols:  # pragma: no mutate -- constants come back equal
            result = expr
        else:
            args = [self.eliminate(a) for a in expr.args]
            if isinstance(expr, sp.Abs):  # |ab| = |a||b| for all complex a, b
                result = sp.Mul(*(self._absolute(f) for f in sp.Mul.make_args(args[0])))
            elif expr.is_Pow and expr.exp.is_Rational and not expr.exp.is_Integer:
                result = self._split_root(args[0], expr.exp)
            elif args != list(expr.args):
                result = expr.func(*args)
            else:
                result = expr
        self._memo[expr] = result
        return result

    def _parts(self, expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        numerator, denominator = sp.fraction(sp.together(expr))
        return self.remainder(sp.expand(numerator)), self.remainder(sp.expand(denominator))

    def _split_root(self, base: sp.Expr, exponent: sp.Rational) -> sp.Expr:
        """``(M z)**e = M**e z**e`` for each factor ``M`` declared nonnegative (principal
        powers)."""
        kept: list[sp.Expr] = []
        split: list[sp.Expr] = []
        for factor in sp.Mul.make_args(base):
            known = factor.free_symbols and any(self.is_zero(factor - m) for m in self.nonnegative)
            (split if known else kept).append(factor)
        return sp.Mul(*(self._root(f, exponent) for f in split),
                      self._root(sp.Mul(*kept), exponent))

    def _root(self, base: sp.Expr, exponent: sp.Rational) -> sp.Expr:
        p, q = int(exponent.p), int(exponent.q)
        numerator, denominator = self._parts(base)
        if denominator == 0:  # undefined wherever the relations hold: leave it opaque
            return sp.Pow(base, exponent)
        if not (numerator.free_symbols or denominator.free_symbols):
            return sp.Pow(numerator / denominator, exponent)  # a constant, evaluated exactly
        # B = c M**q with c > 0, M >= 0: the principal root is c**(1/q) M
        for m in self.nonnegative:
            c = self._ratio(numerator, denominator, m**q)
            if c is not None and c.is_positive:
                return c**exponent * m**p
        key = (numerator, denominator, q)
        if key not in self._roots:
            r = sp.Dummy("r")  # pragma: no mutate -- a Dummy's name is unused
            # pragma: no mutate start -- front only orders the variables
            self.relations.add(r, (), sp.expand(r**q * denominator - numerator), front=True)
            # pragma: no mutate end
            self._roots[key] = r
        return self._roots[key] ** p

    def _absolute(self, arg: sp.Expr) -> sp.Expr:
        numerator, denominator = self._parts(arg)
        if denominator == 0:
            return sp.Abs(arg)
        # zero wherever it is defined, as |ZERO (1 + 1/x)| with ZERO = sin^2 + cos^2 - 1
        if numerator == 0:
            return sp.Integer(0)
        if not (numerator.free_symbols or denominator.free_symbols):
            return sp.Abs(numerator / denominator)
        for m in self.nonnegative:  # e = c M with M >= 0: |e| = |c| M
            c = self._ratio(numerator, denominator, m)
            if c is not None and c.is_extended_real:
                return sp.Abs(c) * m
        if not self._is_real(numerator) or not self._is_real(denominator):
            return sp.Abs(arg)  # |z| of a complex z is not sqrt(z**2): an unknown of its own
        for key in ((numerator, denominator), (sp.expand(-numerator), denominator)):
            if key in self._absolutes:
                return self._absolutes[key]
        a = sp.Dummy("A")  # pragma: no mutate -- a Dummy's name is unused
        # pragma: no mutate start -- front: see _root
        self.relations.add(a, (), sp.expand(a**2 * denominator**2 - numerator**2), front=True)
        # pragma: no mutate end
        self.real.add(a)
        self._absolutes[(numerator, denominator)] = a
        return a

    def _ratio(self, numerator: sp.Expr, denominator: sp.Expr, target: sp.Expr) -> sp.Expr | None:
        """The constant ``c`` with ``numerator/denominator = c * target`` modulo the relations, or
        None.

        Remainders are linear, so if the two are proportional so are their reduced forms; a
        ratio that cancels to a number is exact, whatever the forms.
        """
        target_numerator, target_denominator = self._parts(target)
        if target_numerator == 0 or numerator == 0:  # pragma: no mutate -- 1/0 is refused anyway
            return None
        ratio = sp.cancel(sp.expand(numerator * target_denominator)
                          / sp.expand(denominator * target_numerator))
        return None if ratio.free_symbols else ratio  # pragma: no mutate -- a sound rewrite too

    def _is_real(self, poly: sp.Expr) -> bool:
        """True if ``poly`` is a polynomial with rational coefficients in variables known to be
        real."""
        symbols = sorted(poly.free_symbols, key=str)
        if not symbols:
            return bool(poly.is_Rational)
        if not poly.free_symbols <= self.real:
            return False
        try:
            return sp.Poly(poly, *symbols).domain in (sp.ZZ, sp.QQ)
        except sp.PolynomialError:
            return False
