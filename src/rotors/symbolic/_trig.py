r"""Sines and cosines as polynomials, for :mod:`rotors.symbolic`: the trigonometric step of the
algebra.

``tan``, ``cot``, ``sec``, ``csc``, hyperbolic functions and ``exp(a + ib)`` are first rewritten
with ``sin``, ``cos`` and real ``exp``. Then ``sin`` and ``cos`` of an argument that is a
polynomial with rational coefficients in the symbols are expanded into the sines and cosines of
base angles, one for each monomial, scaled so that every argument is an integer combination of
them plus a constant: multiples by the Chebyshev polynomials, sums by the angle-sum formulas.
Each base angle's cosine and sine become variables :math:`C, S` with :math:`C^2 + S^2 = 1`.
Any other argument is an angle of its own, with only that relation.
"""

from __future__ import annotations

from functools import reduce
from math import lcm

import sympy as sp

from ._relations import Relations

__all__ = ["to_sin_cos", "expand_trig"]

_MAX_MULTIPLE = 64  # sin(n phi) for |n| up to this is expanded in sin(phi), cos(phi)
#: Constructs "equal for all real values" does not cover, or that cannot be evaluated.


def to_sin_cos(expr: sp.Expr) -> sp.Expr:
    """Rewrite tan, cot, sec, csc with sin and cos, hyperbolic functions and exp(a + ib) with exp
    and sin, cos."""
    present = {type(f) for f in expr.atoms(sp.Function)}
    # pragma: no mutate start -- a shortcut: rewriting gives expr
    rewritten = {sp.tan, sp.cot, sp.sec, sp.csc, sp.sinh, sp.cosh, sp.tanh, sp.exp}
    nothing = not present & rewritten
    # pragma: no mutate end
    if nothing:
        return expr  # nothing to rewrite (a walk over a large matrix entry costs)
    expr = expr.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    expr = expr.replace(sp.cot, lambda x: sp.cos(x) / sp.sin(x))
    expr = expr.replace(sp.sec, lambda x: 1 / sp.cos(x))
    expr = expr.replace(sp.csc, lambda x: 1 / sp.sin(x))
    expr = expr.replace(sp.sinh, lambda x: (sp.exp(x) - sp.exp(-x)) / 2)
    expr = expr.replace(sp.cosh, lambda x: (sp.exp(x) + sp.exp(-x)) / 2)
    expr = expr.replace(sp.tanh, lambda x: (sp.exp(x) - sp.exp(-x)) / (sp.exp(x) + sp.exp(-x)))

    def euler(arg: sp.Expr) -> sp.Expr:
        re, im = sp.expand(arg).as_real_imag()
        return sp.exp(re) * (sp.cos(im) + sp.I * sp.sin(im))

    return expr.replace(sp.exp, euler)


def _linear_part(arg: sp.Expr,
                 angles: set[sp.Symbol]) -> tuple[dict[sp.Expr, sp.Rational], sp.Expr] | None:
    """Return ``({monomial: rational coefficient}, constant)`` if ``arg`` is a polynomial in the
    angles, else None.

    The argument must be a sum of terms, each literally a rational times a product of powers of
    angle symbols (``t*Omega``, ``a**2``), or free of symbols: the coefficients are read, never
    simplified, so the expansion uses exactly these numbers. Each monomial is a base angle of
    its own, so ``sin((1 - t)*Omega)`` is expanded in ``Omega`` and ``t*Omega``.
    """
    coeffs: dict[sp.Expr, sp.Rational] = {}
    constant = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(arg)):
        if not term.free_symbols:
            constant += term
            continue
        c, monomial = term.as_coeff_Mul()
        factors = [f.as_base_exp() for f in sp.Mul.make_args(monomial)]
        # pragma: no mutate start -- a factor of a Mul never has exponent 0
        linear = c.is_Rational and all(b in angles and e.is_Integer and e > 0 for b, e in factors)
        # pragma: no mutate end
        if not linear:
            return None
        # pragma: no mutate start -- negating every angle alike
        coeffs[monomial] = coeffs.get(monomial, sp.Integer(0)) + c
        # pragma: no mutate end
    return coeffs, constant


def expand_trig(whole: sp.Basic, angles: set[sp.Symbol], relations: Relations,
                real: set[sp.Symbol]) -> sp.Basic:
    """Replace every sin and cos in ``whole`` by a polynomial in (C, S) pairs of base angles.

    Each pair gets the relation :math:`C^2 + S^2 = 1` in ``relations``, and the pairs of real
    angles are added to ``real``. ``angles`` are the symbols an argument may be a polynomial in.
    """
    trig = whole.atoms(sp.sin, sp.cos)

    # base angles: each monomial m of an argument (Omega, t*Omega, ...) is m = L * phi with L
    # the lcm of the denominators of m's coefficients, so that every argument is an integer
    # combination of base angles plus a constant
    linear = {f: _linear_part(f.args[0], angles) for f in trig}
    denominators: dict[sp.Expr, list[int]] = {}
    for part in linear.values():
        for sym, c in (part[0] if part else {}).items():
            denominators.setdefault(sym, []).append(int(c.q))
    # pragma: no mutate start -- the angles' names are unused
    base = {sym: sp.Dummy(f"{sym}_base", real=True) for sym in denominators}
    # pragma: no mutate end
    # pragma: no mutate start -- dens is never empty
    scale = {sym: reduce(lcm, dens, 1) for sym, dens in denominators.items()}
    # pragma: no mutate end
    # an argument that is not linear (sin(a*b), ...), or a multiple beyond _MAX_MULTIPLE, is an
    # angle of its own: still sound, only its relation to other angles is not used
    opaque: dict[sp.Expr, sp.Symbol] = {}

    cos_sin: dict[sp.Expr, tuple[sp.Symbol, sp.Symbol]] = {}

    def pair(angle: sp.Expr, is_real: bool = True  # pragma: no mutate -- every call passes is_real
             ) -> tuple[sp.Symbol, sp.Symbol]:
        """The variables (C, S) standing for cos and sin of ``angle``, with C^2 + S^2 = 1."""
        if angle not in cos_sin:
            c, s = sp.Dummy("C"), sp.Dummy("S")  # pragma: no mutate -- names label dummies only
            relations.add(c, (s,), c**2 + s**2 - 1)
            cos_sin[angle] = (c, s)
            if is_real:
                real.update((c, s))
        return cos_sin[angle]

    def multiples(f: sp.Expr) -> tuple[list[tuple[int, sp.Symbol]], sp.Expr]:
        """The argument of ``f`` as [(n, base angle), ...] and a constant."""
        part = linear[f]
        if part is not None:
            terms = [(int(c * scale[sym]), base[sym]) for sym, c in part[0].items() if c != 0]
            if all(abs(n) <= _MAX_MULTIPLE for n, _ in terms):
                return terms, part[1]
        # pragma: no mutate start -- the dummy's name is unused
        angle = opaque.setdefault(f.args[0], sp.Dummy("angle"))
        # pragma: no mutate end
        return [(1, angle)], sp.Integer(0)  # pragma: no mutate -- opaque either way

    def expand(f: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        """cos and sin of the argument of ``f`` as polynomials in the (C, S) pairs.

        Multiples go through Chebyshev polynomials, cos(n phi) = T_n(C) and
        sin(n phi) = S U_{n-1}(C), and sums through the angle-sum formulas, so even large
        multiples stay small (sympy's expand_trig does not).
        """
        terms, constant = multiples(f)
        cos_total, sin_total = sp.Integer(1), sp.Integer(0)
        for n, phi in terms:
            # pragma: no mutate start -- no verdict found that it changes
            c, s = pair(phi, bool(phi in base.values() or f.args[0].is_extended_real))
            # pragma: no mutate end
            m = abs(n)
            cos_n = sp.chebyshevt_poly(m, c)
            # pragma: no mutate start -- n != 0; dividing by +-1 multiplies
            sin_n = s * sp.chebyshevu_poly(m - 1, c) * (1 if n > 0 else -1)
            # pragma: no mutate end
            cos_total, sin_total = (cos_total * cos_n - sin_total * sin_n,
                                    sin_total * cos_n + cos_total * sin_n)
        if constant != 0:
            cos_c, sin_c = sp.cos(constant), sp.sin(constant)
            # pragma: no mutate start -- either test decides
            unknown = cos_c.atoms(sp.cos, sp.sin) or sin_c.atoms(sp.cos, sp.sin)
            # pragma: no mutate end
            if unknown:
                # sin(1): an unknown
                # pragma: no mutate start -- sympy evaluates |f(c)| itself
                cos_c, sin_c = pair(constant, bool(constant.is_extended_real))
                # pragma: no mutate end
            cos_total, sin_total = (cos_total * cos_c - sin_total * sin_c,
                                    sin_total * cos_c + cos_total * sin_c)
        return cos_total, sin_total

    return whole.xreplace({f: expand(f)[0 if f.func is sp.cos else 1] for f in trig})
