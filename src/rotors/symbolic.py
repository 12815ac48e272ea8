r"""Machine-checked identities: :func:`is_identity` decides the book's theorems.

Every theorem in the book is followed by a cell that asserts it with :func:`is_identity`. The
checker must never accept a false identity, so it decides in two independent ways and answers
``True`` only when both agree:

1. **Exactly, by algebra.** Trigonometric functions of symbolic angles are expanded into sines
   and cosines of a few base angles, each ``cos`` and ``sin`` becomes a variable :math:`C, S`
   with :math:`C^2 + S^2 = 1`, the imaginary unit becomes a variable with :math:`i^2 = -1`, and
   each unit vector :math:`(k_x, k_y, k_z)` gets :math:`k_x^2 + k_y^2 + k_z^2 = 1`. The difference
   of the two sides (its numerator, over a common denominator) is then a polynomial, and it is
   reduced modulo these relations. Their leading terms :math:`C^2, i^2, k_x^2` are pairwise
   coprime, so the relations already form a Gröbner basis: the remainder is a normal form, and
   it is zero exactly when the identity holds for all real values.
2. **Numerically, at random points** that satisfy the constraints, evaluated with 60 digits by
   mpmath: a false identity is almost surely caught here even if it slipped through step 1.

Functions the algebra does not know (``exp`` of a real argument, ``sqrt`` of a symbol, ...) are
treated as independent unknowns: a ``True`` is still a proof, a ``False`` may then be a missed
true identity.
"""

from __future__ import annotations

import random
from collections.abc import Iterable
from functools import reduce
from math import lcm

import mpmath
import sympy as sp
from sympy.algebras.quaternion import Quaternion

__all__ = ["is_identity", "vector", "quaternion"]

_DIGITS = 60
_TOLERANCE = mpmath.mpf(10) ** -40
_SAMPLES = 3


def vector(name: str) -> sp.Matrix:
    r"""Return a column of three real symbols ``name_x, name_y, name_z``.

    Examples
    --------
    >>> from rotors import symbolic
    >>> symbolic.vector("k").T
    Matrix([[k_x, k_y, k_z]])
    """
    return sp.Matrix(sp.symbols(f"{name}_x {name}_y {name}_z", real=True))


def quaternion(scalar: sp.Expr, vec: sp.Matrix) -> Quaternion:
    r"""Return the sympy quaternion :math:`[s, \mathbf{u}] = s + u_x i + u_y j + u_z k`.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotors import symbolic
    >>> symbolic.quaternion(0, sp.Matrix([1, 0, 0])) * symbolic.quaternion(0, sp.Matrix([0, 1, 0]))
    0 + 0*i + 0*j + 1*k
    """
    x, y, z = list(vec)
    return Quaternion(scalar, x, y, z)


def _as_matrix(side: object, name: str) -> sp.Matrix:
    """Return one side of an identity as a sympy Matrix (a scalar becomes 1x1)."""
    if isinstance(side, Quaternion):
        return sp.Matrix([side.a, side.b, side.c, side.d])
    if isinstance(side, sp.MatrixBase):
        return sp.Matrix(side)
    try:
        return sp.Matrix([[sp.sympify(side)]])
    except (sp.SympifyError, TypeError) as exc:
        raise ValueError(f"{name} is not a sympy expression, matrix or quaternion: {side!r}") from exc


def _unit_components(vectors: Iterable[object]) -> list[tuple[sp.Symbol, ...]]:
    """Return the symbols of each unit vector, checking that each is three distinct symbols."""
    result = []
    for vec in vectors:
        entries = tuple(vec) if isinstance(vec, sp.MatrixBase) else ()
        if len(entries) != 3 or not all(isinstance(e, sp.Symbol) for e in entries) or len(set(entries)) != 3:
            raise ValueError(f"unit vectors must be 3-component sympy matrices of distinct symbols, got {vec!r}")
        result.append(entries)
    seen = [s for comps in result for s in comps]
    if len(seen) != len(set(seen)):
        raise ValueError("a symbol appears in more than one unit vector")
    return result


def is_identity(lhs: object, rhs: object, *, unit: Iterable[sp.Matrix] = ()) -> bool:
    r"""Decide whether ``lhs == rhs`` for all real values of their symbols.

    Parameters
    ----------
    lhs, rhs : sympy expression, Matrix or Quaternion
        Both sides, of the same kind and shape (a quaternion compares as its four components).
        Every symbol is taken to range over the reals; ``sympy.I`` is the imaginary unit.
    unit : iterable of sympy 3x1 matrices of symbols
        Vectors constrained to unit length, :math:`k_x^2 + k_y^2 + k_z^2 = 1`.

    Returns
    -------
    bool
        ``True`` if the identity holds wherever both sides are defined, ``False`` if it fails
        somewhere (or, for functions the algebra treats as unknowns, if it cannot be shown).

    Raises
    ------
    ValueError
        If the sides have different shapes or a unit vector is not three distinct symbols.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotors import symbolic
    >>> a, b = sp.symbols("a b", real=True)
    >>> symbolic.is_identity(sp.sin(a + b), sp.sin(a) * sp.cos(b) + sp.cos(a) * sp.sin(b))
    True
    >>> symbolic.is_identity(sp.sin(a + b), sp.sin(a) * sp.cos(b) - sp.cos(a) * sp.sin(b))
    False
    >>> k = symbolic.vector("k")
    >>> symbolic.is_identity(k.dot(k), 1)
    False
    >>> symbolic.is_identity(k.dot(k), 1, unit=[k])
    True
    """
    left, right = _as_matrix(lhs, "lhs"), _as_matrix(rhs, "rhs")
    if left.shape != right.shape:
        raise ValueError(f"the two sides have different shapes: {left.shape} and {right.shape}")
    units = _unit_components(unit)
    real = {s: sp.Dummy(s.name, real=True) for s in (left.free_symbols | right.free_symbols)}
    real.update({s: sp.Dummy(s.name, real=True) for comps in units for s in comps if s not in real})
    left, right = left.xreplace(real), right.xreplace(real)
    units = [tuple(real[s] for s in comps) for comps in units]
    pairs = list(zip(left, right))
    return _numerically_equal(pairs, units) and all(_algebraically_zero(a - b, units) for a, b in pairs)


# --- step 1: exact decision ------------------------------------------------------------------


def _to_sin_cos(expr: sp.Expr) -> sp.Expr:
    """Rewrite tan, cot, sec, csc and exponentials of imaginary arguments with sin and cos."""
    expr = expr.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    expr = expr.replace(sp.cot, lambda x: sp.cos(x) / sp.sin(x))
    expr = expr.replace(sp.sec, lambda x: 1 / sp.cos(x))
    expr = expr.replace(sp.csc, lambda x: 1 / sp.sin(x))

    def euler(arg: sp.Expr) -> sp.Expr:
        re, im = sp.expand(arg).as_real_imag()
        return sp.exp(re) * (sp.cos(im) + sp.I * sp.sin(im))

    return expr.replace(sp.exp, euler)


def _linear_part(arg: sp.Expr, angles: set[sp.Symbol]) -> dict[sp.Symbol, sp.Rational] | None:
    """Return {symbol: rational coefficient} if ``arg`` is linear in ``angles`` plus a constant."""
    arg = sp.expand(arg)
    coeffs: dict[sp.Symbol, sp.Rational] = {}
    for term in sp.Add.make_args(arg):
        free = term.free_symbols
        if not free:
            continue
        if len(free) != 1 or not free <= angles:
            return None
        (sym,) = free
        c = sp.simplify(term / sym)
        if not c.is_Rational:
            return None
        coeffs[sym] = coeffs.get(sym, sp.Integer(0)) + c
    return coeffs


def _algebraically_zero(diff: sp.Expr, units: list[tuple[sp.Symbol, ...]]) -> bool:
    """Decide whether ``diff`` vanishes under the trig, i and unit-vector relations."""
    diff = _to_sin_cos(sp.sympify(diff))
    unit_symbols = {s for comps in units for s in comps}
    angles = diff.free_symbols - unit_symbols
    trig = diff.atoms(sp.sin, sp.cos)

    # base angles: theta = L * phi with L the lcm of the denominators of theta's coefficients
    linear = {f: _linear_part(f.args[0], angles) for f in trig}
    denominators: dict[sp.Symbol, list[int]] = {}
    for coeffs in linear.values():
        for sym, c in (coeffs or {}).items():
            denominators.setdefault(sym, []).append(int(c.q))
    base = {sym: sp.Dummy(f"{sym.name}_base", real=True) for sym in denominators}
    scale = {sym: reduce(lcm, dens, 1) for sym, dens in denominators.items()}
    rescale = {sym: scale[sym] * base[sym] for sym in base}

    relations: list[sp.Expr] = []
    leading: list[sp.Symbol] = []
    trailing: list[sp.Symbol] = []
    replace: dict[sp.Expr, sp.Expr] = {}

    def sin_cos_pair(angle: sp.Expr) -> tuple[sp.Symbol, sp.Symbol]:
        c, s = sp.Dummy("C"), sp.Dummy("S")
        relations.append(c**2 + s**2 - 1)
        leading.append(c)
        trailing.append(s)
        replace[sp.cos(angle)] = c
        replace[sp.sin(angle)] = s
        return c, s

    for phi in base.values():
        sin_cos_pair(phi)
    opaque = {}
    for f in trig:
        if linear[f] is None and f.args[0] not in opaque:
            opaque[f.args[0]] = sp.Dummy("angle")
            sin_cos_pair(opaque[f.args[0]])

    expr = diff.xreplace({f: f.func(opaque[f.args[0]]) for f in trig if linear[f] is None})
    expr = sp.expand_trig(expr.xreplace(rescale))
    expr = expr.xreplace(replace)
    if expr.atoms(sp.sin, sp.cos) - {a for a in expr.atoms(sp.sin, sp.cos) if not a.free_symbols}:
        return False  # a trigonometric function the expansion did not reach: cannot prove it

    unit_i = sp.Dummy("i")
    relations.append(unit_i**2 + 1)
    leading.append(unit_i)
    expr = expr.xreplace({sp.I: unit_i})
    for kx, ky, kz in units:
        relations.append(kx**2 + ky**2 + kz**2 - 1)
        leading.append(kx)
        trailing.extend([ky, kz])

    numerator, _ = sp.fraction(sp.together(sp.expand(expr)))
    numerator = sp.expand(numerator)
    if numerator == 0:
        return True
    if not numerator.free_symbols:
        return _constant_is_zero(numerator)
    # generators: the relations' leading variables first (so lex order picks C, i, k_x as the
    # leading terms), then their other variables, then every other symbol or unknown function
    gens = list(dict.fromkeys(leading + trailing + list(sp.Poly(numerator).gens)))
    _, remainder = sp.reduced(numerator, relations, *gens, order="lex")
    if remainder == 0:
        return True
    remainder_poly = sp.Poly(remainder, *gens)
    return all(_constant_is_zero(c) for c in remainder_poly.coeffs())


def _constant_is_zero(value: sp.Expr) -> bool:
    """Decide whether a coefficient of the normal form (a number such as sqrt(3)/2 - cos(pi/6)) is 0."""
    value = sp.simplify(value)
    if value.is_zero is not None:
        return bool(value.is_zero)
    return abs(sp.N(value, _DIGITS)) < _TOLERANCE  # sympy cannot tell: 60 digits decide


# --- step 2: numerical evaluation ------------------------------------------------------------


def _numerically_equal(pairs: list[tuple[sp.Expr, sp.Expr]], units: list[tuple[sp.Symbol, ...]]) -> bool:
    """Compare both sides at random real points (unit vectors on the sphere), with 60 digits."""
    unit_symbols = [s for comps in units for s in comps]
    free = set().union(*(a.free_symbols | b.free_symbols for a, b in pairs))
    plain = sorted(free - set(unit_symbols), key=str)
    symbols = plain + unit_symbols
    rng = random.Random(20180126)
    with mpmath.workdps(_DIGITS):
        funcs = [sp.lambdify(symbols, [a, b], modules="mpmath") for a, b in pairs]
        for _ in range(_SAMPLES):
            values = {s: mpmath.mpf(rng.uniform(-2.0, 2.0)) for s in plain}
            for comps in units:
                raw = [mpmath.mpf(rng.gauss(0.0, 1.0)) for _ in comps]
                length = mpmath.sqrt(sum(x * x for x in raw))
                values.update({s: x / length for s, x in zip(comps, raw)})
            args = [values[s] for s in symbols]
            for func in funcs:
                try:
                    a, b = func(*args)
                except (ZeroDivisionError, ValueError):
                    continue  # a pole of either side: this point says nothing
                scale = 1 + max(abs(a), abs(b))
                if abs(a - b) > _TOLERANCE * scale:
                    return False
    return True
