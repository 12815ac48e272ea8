r"""Polynomial relations and the reduction modulo them, for :mod:`rotors.symbolic`.

The checker turns an identity into a polynomial (the numerator of the difference of its sides)
in variables tied by relations such as :math:`C^2 + S^2 - 1 = 0`. The difference vanishes
wherever the relations hold if its remainder modulo a Gröbner basis of the relations is zero.
Arithmetic is done in sympy's sparse polynomial rings over QQ where the coefficients allow it,
which is far faster than expanding sympy expressions.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.polys.fields import FracField
from sympy.polys.orderings import lex
from sympy.polys.rings import PolyRing


class Relations:
    """Polynomial relations ``leading**n + ... = 0`` in fresh or given variables, with their order.

    The variables are ordered for lex order: the leading variable of each relation first (newer
    radicals before everything they are built from), then the rest. The relations the checker
    makes have pairwise coprime leading terms (:math:`C^2, i^2, k_1^2, r^2, ...`) and so form a
    Gröbner basis as they stand; when a relation breaks that (a radical with a denominator, a
    caller's constraint), :meth:`basis` computes a true Gröbner basis with ``sympy.groebner``.
    """

    def __init__(self) -> None:
        self.polys: list[sp.Expr] = []
        self.leading: list[sp.Symbol] = []
        self.trailing: list[sp.Symbol] = []
        self._basis: list[sp.Expr] | None = None  # pragma: no mutate -- reset before it is read
        self._own: list[sp.Expr] | None = None  # pragma: no mutate -- see above

    def add(self, leading: sp.Symbol, trailing: tuple[sp.Symbol, ...], poly: sp.Expr,
            *, front: bool = False  # pragma: no mutate -- the order only changes the cost
            ) -> None:
        self.polys.append(poly)
        if front:
            self.leading.insert(0, leading)  # pragma: no mutate -- the order only changes the cost
        else:
            self.leading.append(leading)
        self.trailing.extend(trailing)
        self._basis = self._own = None

    def unit(self, comps: tuple[sp.Symbol, ...]) -> None:
        # pragma: no mutate start -- any component may lead
        self.add(comps[0], comps[1:], sum(c**2 for c in comps) - 1)
        # pragma: no mutate end

    def constraint(self, poly: sp.Expr) -> None:
        """A caller's relation ``poly = 0``, with no designated leading variable (0 = 0 adds
        none)."""
        # x - x, or a numerator that expands to 0: true everywhere, not a contradiction
        if poly == 0:
            return
        self.polys.append(poly)
        self.trailing.extend(sorted(poly.free_symbols, key=str))
        self._basis = self._own = None

    def gens(self, expr: sp.Expr) -> list[sp.Expr]:
        """Generators for lex order: leading variables first, so each relation's leading term is a
        power.

        The relations' own variables come first, in the order their basis was computed in, so
        that the basis stays a Gröbner basis whatever else ``expr`` contains.
        """
        others = list(sp.Poly(expr).gens) if expr.free_symbols else []
        return list(dict.fromkeys(self.ordered() + others))

    def ordered(self, symbols: frozenset[sp.Symbol] | set[sp.Symbol] = frozenset()
                ) -> list[sp.Expr]:
        """The relations' variables in lex order, then ``symbols`` sorted by name."""
        if self._own is None:
            polys = sp.Add(*self.polys)
            own = list(sp.Poly(polys).gens) if polys.free_symbols else []
            self._own = list(dict.fromkeys(self.leading + self.trailing + own))
        return list(dict.fromkeys(self._own + sorted(symbols, key=str)))

    def basis(self) -> list[sp.Expr]:
        """The relations as a Gröbner basis for lex order in :meth:`gens`."""
        if self._basis is None:
            self._basis = list(_groebner(tuple(self.polys), tuple(self.ordered())))
            if any(not g.free_symbols for g in self._basis):  # 1 is in the ideal
                raise ValueError("the constraints contradict each other: "
                                 "no point satisfies them all")
        return self._basis

    def remainder(self, expr: sp.Expr) -> sp.Expr:
        if not self.polys or not expr.free_symbols:  # pragma: no mutate -- reducing gives expr too
            return expr
        basis = self.basis()
        gens = self.gens(expr)
        try:  # sparse polynomial arithmetic over QQ: much faster than sympy expressions
            ring = PolyRing(gens, sp.QQ, lex)  # pragma: no mutate -- lex is the default order
            return ring.from_expr(expr).rem([ring.from_expr(g) for g in basis]).as_expr()
        except (ValueError, sp.polys.polyerrors.CoercionFailed):  # irrational coefficients
            # pragma: no mutate start -- lex is the default order
            _, rem = sp.reduced(expr, basis, *gens, order="lex")
            # pragma: no mutate end
            return rem


def _groebner(polys: tuple[sp.Expr, ...], gens: tuple[sp.Expr, ...]) -> tuple[sp.Expr, ...]:
    """A Gröbner basis of ``polys``: themselves if their leading terms are pairwise coprime."""
    # pragma: no mutate start -- lex is the default order
    leads = [sp.Poly(p, *gens).monoms(order="lex")[0] for p in polys]
    # pragma: no mutate end
    if all(not any(x and y for x, y in zip(m, n)) for i,
           m in enumerate(leads) for n in leads[i + 1:]):
        return polys  # Buchberger's first criterion: every S-polynomial reduces to zero
    return tuple(sp.groebner(polys, *gens, order="lex").exprs)  # pragma: no mutate -- lex: default


# cached around the plain function (mutmut mutates only undecorated ones)
_groebner = lru_cache(maxsize=256)(_groebner)


def reduce_denominators(expr: sp.Expr, relations: Relations) -> sp.Expr:
    """Replace each polynomial denominator by its remainder modulo the relations.

    The two agree wherever the relations hold, and a denominator such as :math:`|pq|^2` that
    reduces to 1 for unit quaternions then costs nothing in the fraction arithmetic.
    """
    replacements = {}
    for power in expr.atoms(sp.Pow):  # pragma: no mutate -- only saves time
        # pragma: no mutate start -- only saves time
        inverse = power.exp.is_Integer and power.exp < 0 and power.base.free_symbols
        # pragma: no mutate end
        if inverse:
            base = poly_remainder(power.base, relations)  # pragma: no mutate -- only saves time
            if base is not None and base != 0:  # pragma: no mutate -- only saves time
                replacements[power] = base**power.exp
    # pragma: no mutate start -- xreplace({}) returns expr itself
    return expr.xreplace(replacements) if replacements else expr
    # pragma: no mutate end


def poly_remainder(poly: sp.Expr, relations: Relations) -> sp.Expr | None:
    """The remainder of the polynomial ``poly`` (rational coefficients), or None if it is not
    one."""
    gens = tuple(relations.ordered(poly.free_symbols))
    return _poly_remainder(poly, tuple(relations.basis()), gens)


def _poly_remainder(poly: sp.Expr, relations_basis: tuple[sp.Expr, ...],
                    gens: tuple[sp.Expr, ...]) -> sp.Expr | None:
    """(cached: the entries of a matrix share their denominators and, without angles, their
    relations)"""
    # pragma: no mutate start -- only saves time
    try:
        ring = PolyRing(gens, sp.QQ, lex)
        element = ring.from_expr(poly)
        basis = [ring.from_expr(g) for g in relations_basis]
    except (ValueError, sp.polys.polyerrors.CoercionFailed):
        return None
    return element.rem(basis).as_expr() if basis else element.as_expr()
    # pragma: no mutate end


# cached around the plain function (mutmut mutates only undecorated ones)
_poly_remainder = lru_cache(maxsize=1024)(_poly_remainder)


def reduced_numerator(expr: sp.Expr, relations: Relations) -> sp.Expr | None:
    """The remainder of the numerator of ``expr``, by sparse arithmetic over QQ; None if that cannot
    represent it.

    ``expr`` must be a rational function with rational coefficients of its free symbols (no
    ``exp(x)``, no ``sqrt(2)``); the fraction is put over one denominator and cancelled by
    sympy's polynomial field, without expanding sympy expressions, then the numerator is
    divided by the Gröbner basis of the relations.
    """
    gens = relations.ordered(expr.free_symbols)
    if not gens:
        return None
    relations_basis = relations.basis()
    try:
        field = FracField(gens, sp.QQ, lex)  # pragma: no mutate -- lex is the default order
        ring = field.ring
        try:  # a polynomial: no fractions, no gcd at every step
            numerator = ring.from_expr(expr)
        except ValueError:
            numerator = field.from_expr(expr).numer
        basis = [ring.from_expr(g) for g in relations_basis]
    except (ValueError, sp.polys.polyerrors.CoercionFailed):
        return None
    # pragma: no mutate start -- rem([]) returns the numerator itself
    return numerator.rem(basis).as_expr() if basis else numerator.as_expr()
    # pragma: no mutate end
