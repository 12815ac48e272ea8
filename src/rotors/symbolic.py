r"""Machine-checked identities: :func:`is_identity` decides the book's theorems.

Every theorem in the book is followed by a cell that asserts it with :func:`is_identity`. The
checker must never accept a false identity, so it answers ``True`` only when two independent
tests agree, and a ``True`` always rests on exact algebra, never on sampling alone:

1. **Exactly, by algebra.** Trigonometric functions of symbolic angles are expanded into sines
   and cosines of a few base angles, each ``cos`` and ``sin`` becomes a variable :math:`C, S`
   with :math:`C^2 + S^2 = 1`, the imaginary unit becomes a variable with :math:`i^2 = -1`, and
   each unit vector :math:`(k_1, \dots, k_n)` gets :math:`k_1^2 + \dots + k_n^2 = 1` (which also
   reduces square roots such as :math:`\sqrt{\mathbf{k}\cdot\mathbf{k}}` to 1). The numerator of
   the difference of the two sides is then a polynomial, reduced modulo these relations. Their
   leading terms :math:`C^2, i^2, k_1^2` are pairwise coprime, so the relations already form a
   Gröbner basis: the remainder is a normal form, zero exactly when the difference vanishes for
   all real values satisfying the constraints.
2. **Numerically, at random points** that satisfy the constraints, evaluated with 60 digits by
   mpmath: an independent check that catches a false identity even if step 1 had a bug. Where
   the two sides cancel beyond those digits, as in :math:`(x + 10^{30})^2 - 10^{60}`, and the
   algebra proves the identity, the points are evaluated again with 400 digits.

The decision is complete for polynomials in the symbols, ``i``, and ``sin``/``cos``/``tan``/
``exp(i·)`` of rational combinations of the angles. Other functions (``exp`` of a real
argument, ``sqrt`` of a non-constant, ``Abs``, ...) are treated as independent unknowns: a
``True`` is still a proof, while a ``False`` may then mean "not provable this way". A numerical
constant that sympy cannot show to be zero counts as nonzero, for the same reason.
"""

from __future__ import annotations

import random
from collections.abc import Iterable
from functools import reduce
from math import lcm

import mpmath
import sympy as sp
from sympy.algebras.quaternion import Quaternion
from sympy.core.function import AppliedUndef

__all__ = ["is_identity", "vector", "quaternion"]

_DIGITS = 60  # working precision of the numerical check; differences below 10**-(_DIGITS - 20) pass
_MORE_DIGITS = 400  # the second look, for identities with heavy cancellation
_MAX_MULTIPLE = 64  # sin(n phi) for |n| up to this is expanded in sin(phi), cos(phi)
#: Constructs "equal for all real values" does not cover, or that cannot be evaluated.
_UNSUPPORTED = (sp.Derivative, sp.Integral, sp.Subs, sp.Sum, sp.Product, sp.Limit, sp.Order,
                sp.polys.rootoftools.RootOf, sp.RootSum)
_SAMPLES = 3
#: Assumptions a symbol may carry: none, or "real". Others (positive, integer, ...) let sympy
#: simplify while an expression is built, which "for all real values" would not allow.
_ALLOWED_ASSUMPTIONS = (sp.Symbol("x").assumptions0, sp.Symbol("x", real=True).assumptions0)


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
    """Return one side of an identity as a sympy Matrix (a scalar becomes 1x1), or raise ValueError."""
    if isinstance(side, Quaternion):
        matrix = sp.Matrix([side.a, side.b, side.c, side.d])
    elif isinstance(side, sp.MatrixBase):
        matrix = sp.Matrix(side)
    else:
        try:
            expr = sp.sympify(side, strict=True)
        except (sp.SympifyError, TypeError) as exc:
            raise ValueError(f"{name} is not a sympy expression, matrix or quaternion: {side!r}") from exc
        if not isinstance(expr, sp.Expr):
            raise ValueError(f"{name} is not a sympy expression, matrix or quaternion: {side!r}")
        matrix = sp.Matrix([[expr]])
    for entry in matrix:
        _check_supported(entry, name)
    # a float stands for its exact binary value, so that no digit of it is lost to rounding
    return matrix.xreplace({f: sp.Rational(f) for f in matrix.atoms(sp.Float)})


def _check_supported(expr: sp.Expr, name: str) -> None:
    """Raise ValueError for what "equal for all real values" cannot mean or the checker cannot read."""
    if not isinstance(expr, sp.Expr):
        raise ValueError(f"{name} has an entry that is not an expression: {expr!r}")
    if expr.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
        raise ValueError(f"{name} contains an undefined or infinite value: {expr}")
    if expr.has(sp.Piecewise) or expr.atoms(sp.core.relational.Relational, sp.logic.boolalg.BooleanFunction):
        raise ValueError(f"{name} contains a condition (Piecewise or a relation), which is not supported")
    unsupported = expr.atoms(*_UNSUPPORTED)
    if unsupported:
        raise ValueError(f"{name} contains {sorted(type(e).__name__ for e in unsupported)}: evaluate it first (doit())")
    unknown = expr.atoms(AppliedUndef)
    if unknown:
        raise ValueError(f"{name} contains undefined functions {sorted(map(str, unknown))}")
    for sym in expr.free_symbols:
        if sym.assumptions0 not in _ALLOWED_ASSUMPTIONS:
            raise ValueError(f"symbol {sym} carries assumptions beyond 'real'; declare it real=True only")


def _unit_components(vectors: Iterable[object]) -> list[tuple[sp.Symbol, ...]]:
    """Return the symbols of each unit vector (a column matrix or a Quaternion of distinct symbols)."""
    result = []
    for vec in vectors:
        if isinstance(vec, Quaternion):
            entries = (vec.a, vec.b, vec.c, vec.d)
        elif isinstance(vec, sp.MatrixBase):
            entries = tuple(vec)
        else:
            entries = ()
        if len(entries) < 2 or not all(isinstance(e, sp.Symbol) for e in entries) or len(set(entries)) != len(entries):
            raise ValueError(f"unit vectors must be sympy matrices or quaternions of distinct symbols (3-component vectors, say), got {vec!r}")
        result.append(entries)
    seen = [s for comps in result for s in comps]
    if len(seen) != len(set(seen)):
        raise ValueError("a symbol appears in more than one unit vector")
    return result


def is_identity(lhs: object, rhs: object, *, unit: Iterable[object] = ()) -> bool:
    r"""Decide whether ``lhs == rhs`` for all real values of their symbols.

    Parameters
    ----------
    lhs, rhs : sympy expression, Matrix or Quaternion
        Both sides, of the same kind and shape (a quaternion compares as its four components).
        Every symbol is taken to range over the reals (declare symbols ``real=True`` or with no
        assumptions); ``sympy.I`` is the imaginary unit.
    unit : iterable of sympy column matrices or Quaternions of symbols
        Vectors constrained to unit length, :math:`k_x^2 + k_y^2 + k_z^2 = 1` for a 3-vector
        (or the four components of a unit quaternion).

    Returns
    -------
    bool
        ``True`` if the identity holds wherever both sides are defined (an exact proof);
        ``False`` if it fails somewhere, or if it involves functions the algebra treats as
        unknowns and cannot be shown.

    Raises
    ------
    ValueError
        If the sides have different shapes, are not sympy expressions, contain conditions,
        undefined functions, infinities or NaN, symbols with assumptions other than real, or a
        unit vector is not made of distinct symbols.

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
    real = {s: sp.Dummy(s.name, real=True) for s in (left.free_symbols | right.free_symbols)}  # pragma: no mutate -- a name only labels a dummy
    # (symbols only a unit vector mentions appear in no side: their name and assumptions are unused)
    real.update({s: sp.Dummy(s.name, real=True) for comps in units for s in comps if s not in real})  # pragma: no mutate -- see above
    left, right = left.xreplace(real), right.xreplace(real)
    units = [tuple(real[s] for s in comps) for comps in units]
    pairs = list(zip(left, right))
    if _numerically_equal(pairs, units) or _numerically_equal(pairs, units, digits=_MORE_DIGITS):
        # (the second look: a true identity whose terms cancel beyond 40 digits)
        return _algebraically_zero_all(pairs, units)
    return False


def _algebraically_zero_all(pairs: list[tuple[sp.Expr, sp.Expr]], units: list[tuple[sp.Symbol, ...]]) -> bool:
    return all(_algebraically_zero(a - b, units) for a, b in pairs)


# --- step 1: exact decision ------------------------------------------------------------------


class _Relations:
    """Polynomial relations ``leading**2 + ... = 0`` in fresh or given variables, with their order."""

    def __init__(self) -> None:
        self.polys: list[sp.Expr] = []
        self.leading: list[sp.Symbol] = []
        self.trailing: list[sp.Symbol] = []

    def add(self, leading: sp.Symbol, trailing: tuple[sp.Symbol, ...], poly: sp.Expr) -> None:
        self.polys.append(poly)
        self.leading.append(leading)
        self.trailing.extend(trailing)

    def unit(self, comps: tuple[sp.Symbol, ...]) -> None:
        # (any component may lead: the leading terms stay squares of distinct variables, coprime)
        self.add(comps[0], comps[1:], sum(c**2 for c in comps) - 1)  # pragma: no mutate -- see above

    def gens(self, expr: sp.Expr) -> list[sp.Expr]:
        """Generators for lex order: leading variables first, so each relation's leading term is a square."""
        others = list(sp.Poly(expr).gens) if expr.free_symbols else []
        return list(dict.fromkeys(self.leading + self.trailing + others))

    def remainder(self, expr: sp.Expr) -> sp.Expr:
        if not self.polys or not expr.free_symbols:  # pragma: no mutate -- a shortcut: reducing anyway gives expr
            return expr
        # (lex is the default order; any order of the variables keeps the leading terms coprime squares)
        _, rem = sp.reduced(expr, self.polys, *self.gens(expr), order="lex")  # pragma: no mutate -- see above
        return rem


def _to_sin_cos(expr: sp.Expr) -> sp.Expr:
    """Rewrite tan, cot, sec, csc with sin and cos, hyperbolic functions and exp(a + ib) with exp and sin, cos."""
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


def _reduce_radicands(expr: sp.Expr, units: list[tuple[sp.Symbol, ...]]) -> sp.Expr:
    """Reduce the base of every fractional power modulo the unit-length relations.

    So :math:`\\sqrt{k_x^2 + k_y^2 + k_z^2}` becomes 1 for a unit :math:`\\mathbf{k}`, as in sympy's
    own ``Quaternion.from_axis_angle``, which normalises its axis.
    """
    if not units:
        return expr
    relations = _Relations()
    for comps in units:
        relations.unit(comps)
    unit_symbols = {s for comps in units for s in comps}

    def reduce_base(power: sp.Pow) -> sp.Expr:
        # (reducing any base modulo the relations is sound; the condition only spares work)
        if power.exp.is_Rational and not power.exp.is_Integer and power.base.free_symbols & unit_symbols:  # pragma: no mutate -- see above
            return sp.Pow(relations.remainder(sp.expand(power.base)), power.exp)
        return power

    return expr.replace(lambda e: isinstance(e, sp.Pow), reduce_base)


def _linear_part(arg: sp.Expr, angles: set[sp.Symbol]) -> tuple[dict[sp.Symbol, sp.Rational], sp.Expr] | None:
    """Return ``({angle: rational coefficient}, constant)`` if ``arg`` is such a combination, else None.

    Each term must be literally a rational times one angle symbol, or free of symbols: the
    coefficients are read, never simplified, so the expansion uses exactly these numbers.
    """
    coeffs: dict[sp.Symbol, sp.Rational] = {}
    constant = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(arg)):
        if not term.free_symbols:
            constant += term
            continue
        c, sym = term.as_coeff_Mul()
        if not (c.is_Rational and sym in angles):
            return None
        # (after expand each angle has one term; negating all coefficients negates all angles alike)
        coeffs[sym] = coeffs.get(sym, sp.Integer(0)) + c  # pragma: no mutate -- see above
    return coeffs, constant


def _algebraically_zero(diff: sp.Expr, units: list[tuple[sp.Symbol, ...]]) -> bool:
    """Decide whether ``diff`` vanishes under the trig, i and unit-vector relations."""
    try:
        return _normal_form(diff, units) == 0
    except (sp.PolynomialError, sp.polys.polyerrors.GeneratorsError):
        return False  # an expression the polynomial algebra cannot represent: not proved


def _normal_form(diff: sp.Expr, units: list[tuple[sp.Symbol, ...]]) -> sp.Expr:
    """Return the remainder of the numerator of ``diff`` modulo all relations (0 iff an identity)."""
    diff = _to_sin_cos(_reduce_radicands(sp.sympify(diff), units))
    unit_symbols = {s for comps in units for s in comps}
    angles = diff.free_symbols - unit_symbols
    trig = diff.atoms(sp.sin, sp.cos)

    # base angles: theta = L * phi with L the lcm of the denominators of theta's coefficients,
    # so that every argument is an integer combination of base angles plus a constant
    linear = {f: _linear_part(f.args[0], angles) for f in trig}
    denominators: dict[sp.Symbol, list[int]] = {}
    for part in linear.values():
        for sym, c in (part[0] if part else {}).items():
            denominators.setdefault(sym, []).append(int(c.q))
    # (the base angles only stand for variables of polynomials: their names and assumptions are unused)
    base = {sym: sp.Dummy(f"{sym.name}_base", real=True) for sym in denominators}  # pragma: no mutate -- see above
    scale = {sym: reduce(lcm, dens, 1) for sym, dens in denominators.items()}
    # (outside sin and cos an angle is a variable like any other: any invertible renaming decides alike)
    rescale = {sym: scale[sym] * base[sym] for sym in base}  # pragma: no mutate -- see above
    # an argument that is not linear (sin(a*b), ...), or a multiple beyond _MAX_MULTIPLE, is an
    # angle of its own: still sound, only its relation to other angles is not used
    opaque: dict[sp.Expr, sp.Symbol] = {}

    relations = _Relations()
    cos_sin: dict[sp.Expr, tuple[sp.Symbol, sp.Symbol]] = {}

    def pair(angle: sp.Expr) -> tuple[sp.Symbol, sp.Symbol]:
        """The variables (C, S) standing for cos and sin of ``angle``, with C^2 + S^2 = 1."""
        if angle not in cos_sin:
            c, s = sp.Dummy("C"), sp.Dummy("S")  # pragma: no mutate -- names label dummies only
            relations.add(c, (s,), c**2 + s**2 - 1)
            cos_sin[angle] = (c, s)
        return cos_sin[angle]

    def multiples(f: sp.Expr) -> tuple[list[tuple[int, sp.Symbol]], sp.Expr]:
        """The argument of ``f`` as [(n, base angle), ...] and a constant."""
        part = linear[f]
        if part is not None:
            terms = [(int(c * scale[sym]), base[sym]) for sym, c in part[0].items() if c != 0]
            if all(abs(n) <= _MAX_MULTIPLE for n, _ in terms):
                return terms, part[1]
        angle = opaque.setdefault(f.args[0], sp.Dummy("angle", real=True))
        return [(1, angle)], sp.Integer(0)

    def expand(f: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        """cos and sin of the argument of ``f`` as polynomials in the (C, S) pairs.

        Multiples go through Chebyshev polynomials, cos(n phi) = T_n(C) and
        sin(n phi) = S U_{n-1}(C), and sums through the angle-sum formulas, so even large
        multiples stay small (sympy's expand_trig does not).
        """
        terms, constant = multiples(f)
        cos_total, sin_total = sp.Integer(1), sp.Integer(0)
        for n, phi in terms:
            c, s = pair(phi)
            m = abs(n)
            cos_n = sp.chebyshevt_poly(m, c)
            sin_n = s * sp.chebyshevu_poly(m - 1, c) * (1 if n > 0 else -1)
            cos_total, sin_total = cos_total * cos_n - sin_total * sin_n, sin_total * cos_n + cos_total * sin_n
        if constant != 0:
            cos_c, sin_c = sp.cos(constant), sp.sin(constant)
            # (sympy evaluates cos and sin of a constant together or not at all: either test decides)
            if cos_c.atoms(sp.cos, sp.sin) or sin_c.atoms(sp.cos, sp.sin):  # pragma: no mutate -- see above
                cos_c, sin_c = pair(constant)  # sin(1), cos(1): unknowns with their own relation
            cos_total, sin_total = cos_total * cos_c - sin_total * sin_c, sin_total * cos_c + cos_total * sin_c
        return cos_total, sin_total

    expr = diff.xreplace({f: expand(f)[0 if f.func is sp.cos else 1] for f in trig})
    expr = expr.xreplace(rescale)

    imaginary = sp.Dummy("i")  # pragma: no mutate -- a name labels a dummy only
    relations.add(imaginary, (), imaginary**2 + 1)
    expr = expr.xreplace({sp.I: imaginary})
    for comps in units:
        relations.unit(comps)

    numerator, _ = sp.fraction(sp.together(sp.expand(expr)))
    numerator = sp.expand(numerator)
    if not numerator.free_symbols:
        return sp.Integer(0) if _constant_is_zero(numerator) else numerator
    remainder = relations.remainder(numerator)
    if remainder == 0:
        return remainder
    coefficients = sp.Poly(remainder, *relations.gens(remainder)).coeffs()
    return sp.Integer(0) if all(_constant_is_zero(c) for c in coefficients) else remainder


def _constant_is_zero(value: sp.Expr) -> bool:
    """Decide whether a number such as ``sqrt(3)/2 - cos(pi/6)`` is zero; undecidable counts as nonzero."""
    value = sp.simplify(value)
    return bool(value.is_zero)


# --- step 2: numerical evaluation ------------------------------------------------------------


def _numerically_equal(
    pairs: list[tuple[sp.Expr, sp.Expr]], units: list[tuple[sp.Symbol, ...]], digits: int = _DIGITS
) -> bool:
    """Compare both sides at random real points (unit vectors on the sphere), to ``digits - 20`` digits."""
    unit_symbols = [s for comps in units for s in comps]
    free = set().union(*(a.free_symbols | b.free_symbols for a, b in pairs))
    plain = sorted(free - set(unit_symbols), key=str)
    symbols = plain + unit_symbols
    rng = random.Random(20180126)  # pragma: no mutate -- any seed: fixed for reproducible runs
    flat = [side for pair in pairs for side in pair]
    with mpmath.workdps(digits):
        tolerance = mpmath.mpf(10) ** (20 - digits)
        try:
            func = sp.lambdify(symbols, flat, modules="mpmath", cse=True)  # pragma: no mutate -- cse only saves time
        except Exception as exc:  # a construct that has no numerical meaning to mpmath
            raise ValueError(f"the identity cannot be evaluated numerically: {exc}") from exc
        for _ in range(_SAMPLES):
            values = {s: mpmath.mpf(rng.uniform(-2.0, 2.0)) for s in plain}  # pragma: no mutate -- any range of points
            for comps in units:
                raw = [mpmath.mpf(rng.gauss(0.0, 1.0)) for _ in comps]  # pragma: no mutate -- any spread: normalised next
                length = mpmath.sqrt(sum(x * x for x in raw))
                values.update({s: x / length for s, x in zip(comps, raw)})
            try:
                results = func(*(values[s] for s in symbols))
            except (ZeroDivisionError, ValueError):
                continue  # a pole of either side: this point says nothing
            except (NameError, TypeError, AttributeError) as exc:
                raise ValueError(f"the identity cannot be evaluated numerically: {exc}") from exc
            for a, b in zip(results[::2], results[1::2]):
                if abs(a - b) > tolerance * (1 + max(abs(a), abs(b))):
                    return False
    return True
