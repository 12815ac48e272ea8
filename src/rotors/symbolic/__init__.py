r"""Machine-checked identities: :func:`is_identity` decides the book's theorems.

Every theorem in the book is followed by a cell that asserts it with :func:`is_identity`. The
checker must never accept a false identity, so a ``True`` always rests on exact algebra, never
on sampling alone. A call runs in three steps, in this order:

1. **Refusals.** Sides that are not expressions, or that contain conditions, infinities or
   undefined functions, raise ``ValueError``; so does a side with a denominator that is zero
   wherever the constraints hold, such as :math:`(1 - \cos^2 x - \sin^2 x)/(\sin^2 x + \cos^2 x -
   1)`. Such a side is defined nowhere, and "equal wherever both sides are defined" would be
   vacuous; for the same reason ``constraints`` that contradict each other are refused. Unevaluated
   ``Integral``, ``Sum``, ... are refused, and so is a ``Derivative`` unless ``differentiate=True``
   asks for it to be evaluated.
2. **Numerically, at a few fixed points.** Both sides are evaluated by mpmath with 60 digits
   at three pseudo-random points (a fixed seed, so every run sees the same points; unit
   vectors are placed on the sphere). If they differ there by more than about :math:`10^{-40}`
   (relative), the points are evaluated again with 400 digits, for identities whose terms
   cancel beyond 40 digits such as :math:`(x + 10^{30})^2 - 10^{60}`; a difference that
   remains means ``False`` at once, without the algebra. With ``nonnegative`` expressions,
   points where one of them is negative are skipped (a ``ValueError`` if 100 draws find none),
   and so are points where a side has a pole: more are drawn, and a side that is undefined at
   all of 100 draws (a denominator such as :math:`\sqrt{(x+1)^2} - |x+1|`, zero by sign
   rather than by algebra) is refused with a ``ValueError``. With ``constraints``, which random
   points do not satisfy, this step is skipped.
3. **Exactly, by algebra.** Each side is rewritten as a rational function of variables tied by
   polynomial relations, and the numerator of the difference is reduced modulo them:

   - ``sin`` and ``cos`` of an argument that is a polynomial with rational coefficients in the
     symbols (``t*Omega``, ``(1 - t)*Omega``, ``w*t/2``) are expanded by the angle-sum and
     Chebyshev formulas into sines and cosines of base angles, one for each monomial
     (``Omega`` and ``t*Omega`` for slerp), scaled so that every argument is an integer
     combination of them plus a constant; each base angle's ``cos`` and ``sin`` become
     variables :math:`C, S` with :math:`C^2 + S^2 = 1`. Any other argument (one with a unit
     vector's component, an irrational coefficient, a multiple beyond 64) is an angle of its
     own, with only :math:`C^2 + S^2 = 1`;
   - the imaginary unit becomes a variable with :math:`i^2 = -1`, each unit vector
     :math:`(k_1, \dots, k_n)` gets :math:`k_1^2 + \dots + k_n^2 = 1`;
   - a fractional power :math:`B^{p/q}` of a non-constant :math:`B = N/D` becomes :math:`r^p`
     with :math:`r^q D = N`, and :math:`|e|` of a real :math:`e = N/D` becomes :math:`A` with
     :math:`A^2 D^2 = N^2` (:math:`|ab| = |a||b|` first). These relations hold for the
     principal values, but they do not know the sign of :math:`r` or :math:`A`: a radicand or
     an argument that reduces to a constant is evaluated exactly (so
     :math:`\sqrt{s^2 + x^2 + y^2 + z^2}` is 1 for a unit quaternion), and one that reduces to
     :math:`c M^q` (:math:`c > 0`) or :math:`c M` for an expression :math:`M` the caller
     declares ``nonnegative`` is replaced by :math:`c^{1/q} M^p` or :math:`|c| M` (roots of
     declared factors are split off);
   - the caller's ``constraints`` are relations of their own.

   The relations the checker makes have pairwise coprime leading terms in lex order
   (:math:`C^2, i^2, k_1^2, r^q`, ...), so they already form a Gröbner basis; when one does not
   (a root with a non-constant denominator, a caller's constraint) a Gröbner basis is computed
   with ``sympy.groebner``. The remainder is then a normal form, zero exactly when the
   numerator is in the ideal of the relations. Only a zero remainder gives ``True``.
   Unevaluated derivatives are refused, or evaluated first with ``differentiate=True``.
4. **A real point, under constraints.** The ideal's points are complex, so constraints such as
   :math:`x^2 + 1 = 0` pass the algebra though no real point satisfies them. Before a ``True``
   under ``constraints`` is returned, a seeded Gauss-Newton search looks for a real point of
   the constraints, the unit vectors and the ``nonnegative`` expressions, accepted only if it
   rounds to an exact rational solution or Newton's method at 120 digits certifies a real
   solution next to it (full-rank rows; redundant rows decided by the algebra), and where both
   sides are defined; otherwise a ``ValueError`` (see ``rotors.symbolic._feasible``).

What the answers mean:

- ``True``: the two sides are equal at every real point where both are defined and the
  constraints hold (unit vectors, ``constraints``, and the ``nonnegative`` expressions
  :math:`\ge 0`). This is a proof, whatever the expressions.
- ``False`` is a decision (the identity fails somewhere) for polynomials and quotients of
  polynomials in the symbols, ``i``, and ``sin``/``cos`` of polynomial arguments with rational
  coefficients in the symbols that are not unit-vector components, plus constants such as
  :math:`\pi/6` whose sine and cosine sympy evaluates exactly; ``tan``, ``cot``, ``sec``,
  ``csc`` and ``exp(i·)`` are first rewritten into that form, and
  ``differentiate=True`` evaluates derivatives into it. Outside this class ``False`` only
  means "not proved": roots and absolute values (whose relations do not carry their sign, so
  :math:`\sqrt{1 - \sin^2 x}` against :math:`|\cos x|`, a true identity, gives ``False``
  unless ``nonnegative=[cos(x)]``), other functions (``exp`` of a real argument, hence ``sinh`` and
  ``cosh``, ...) treated as independent unknowns, sines of other arguments (``sin(1)``,
  ``sin(k_x)``), and any call with ``nonnegative`` or ``constraints`` (the ideal's points are
  complex, so :math:`x^2 = 1` is not proved from :math:`x^3 = 1`). A numerical constant that sympy
  cannot show to be zero counts as nonzero, for the same reason.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp
from sympy.algebras.quaternion import Quaternion

# One idea a module: reading the sides (_sides), the numerical step (_sampling), sines and
# cosines as polynomials (_trig), the relations and their normal form (_relations), roots and
# absolute values (_radicals). The exact decision that ties them together stays here. (Tests of
# the private steps import them from their own modules.)
from ._feasible import require_real_point as _require_real_point
from ._radicals import Radicals
from ._relations import Relations as _Relations
from ._relations import reduce_denominators as _reduce_denominators
from ._relations import reduced_numerator as _reduced_numerator
from ._sampling import _MORE_DIGITS, _numerically_equal
from ._sides import _as_matrix, _as_scalar, _differentiated, _unit_components
from ._trig import expand_trig
from ._trig import to_sin_cos as _to_sin_cos

__all__ = ["is_identity", "vector", "quaternion", "rodrigues"]

# the variable standing for sympy.I (the same in every call, so caches share)
_IMAGINARY = sp.Dummy("i")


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


def rodrigues(v: sp.Matrix, axis: sp.Matrix, angle: sp.Expr) -> sp.Matrix:
    r"""Return Rodrigues' formula for sympy column vectors, the closed form of chapter 2.

    .. math::

        \mathbf{v}' = \mathbf{v}\cos\theta + (\mathbf{u}\times\mathbf{v})\sin\theta
        + \mathbf{u}\,(\mathbf{u}\cdot\mathbf{v})(1 - \cos\theta)

    the rotation of :math:`\mathbf{v}` by :math:`\theta` about the unit axis :math:`\mathbf{u}`
    (``axis``, assumed of length 1: pass it in ``unit=`` to :func:`is_identity`).

    Examples
    --------
    >>> import sympy as sp
    >>> from rotors import symbolic
    >>> z, x = sp.Matrix([0, 0, 1]), sp.Matrix([1, 0, 0])
    >>> symbolic.rodrigues(x, z, sp.pi / 2).T   # a quarter turn about z takes x to y
    Matrix([[0, 1, 0]])
    """
    return (v * sp.cos(angle) + axis.cross(v) * sp.sin(angle)
            + axis * axis.dot(v) * (1 - sp.cos(angle)))


def is_identity(
    lhs: object,
    rhs: object,
    *,
    unit: Iterable[object] = (),
    nonnegative: Iterable[object] = (),
    constraints: Iterable[object] = (),
    differentiate: bool = False,
) -> bool:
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
    nonnegative : iterable of sympy expressions
        Expressions assumed :math:`\ge 0`, such as ``x`` or ``cos(theta/2)``. Under them
        :math:`\sqrt{c M^2} = \sqrt{c} M` and :math:`|c M| = |c| M` for each declared :math:`M`
        and number :math:`c` (also when the radicand or the argument equals :math:`c M^2` or
        :math:`c M` only modulo the other relations, as :math:`1 - \sin^2 x = \cos^2 x`), and
        :math:`\sqrt{M z} = \sqrt{M}\sqrt{z}`. ``True`` then means "equal wherever both sides
        are defined and these expressions are :math:`\ge 0`"; the sample points are drawn there.
    constraints : iterable of sympy expressions or ``Eq``
        Relations assumed to hold, each an expression equal to zero or ``Eq(a, b)``, such as
        ``Eq(p.dot(q), cos(Omega))``. ``True`` then means "equal at every real point where the
        constraints hold"; the numerical step is skipped (random points do not satisfy them)
        and a Gröbner basis of all relations is computed. A ``True`` also needs a real point
        where the constraints hold and both sides are defined, found by a numerical search;
        without one the claim would be vacuous, and a ``ValueError`` is raised.
    differentiate : bool
        Evaluate every ``Derivative`` in the sides first (sympy's ``doit``; a derivative of a
        Quaternion or Matrix entry by entry), so that ``Derivative(q, t)`` can be compared with
        :math:`\tfrac12 q\,\omega`. Without it an unevaluated derivative is refused, and so is a
        derivative with respect to a unit vector's component or a symbol of a constraint
        (derivatives are taken before the constraints are used).

    Returns
    -------
    bool
        ``True`` if the identity holds at every real point where both sides are defined and the
        constraints hold (an exact proof, for any expressions). ``False`` if it fails
        somewhere, which is decided for polynomials and quotients of polynomials in the
        symbols, ``i``, and sines and cosines of polynomial arguments with rational
        coefficients (``t*Omega``, ``(1 - t)*Omega``); outside that class (roots, absolute
        values, ``exp`` of a real argument, and any call with ``nonnegative`` or
        ``constraints``) ``False`` only means "not proved". The numerical check at three fixed
        pseudo-random points runs first, and a mismatch there returns ``False`` without the
        algebra (see the module documentation).

    Raises
    ------
    ValueError
        If the sides have different shapes, are not sympy expressions, contain conditions,
        undefined functions, infinities, NaN or unevaluated derivatives (without
        ``differentiate``), symbols with assumptions other than real, or a unit vector is not
        made of distinct symbols; if a side is undefined everywhere, because one of its
        denominators is zero for all values that satisfy the constraints; if an entry of
        ``nonnegative`` or ``constraints`` is not a scalar, the constraints contradict each
        other, or no sample point makes every ``nonnegative`` expression :math:`\ge 0`; if
        a side is undefined at every sample point drawn; if, under ``constraints``, no real
        point satisfying them (and the unit lengths and ``nonnegative``) is found, or a side
        is undefined at every such point found.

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
    >>> x = sp.Symbol("x", real=True)
    >>> symbolic.is_identity((1 - sp.cos(x)) / sp.sin(x), sp.sin(x) / (1 + sp.cos(x)))
    True
    >>> symbolic.is_identity(sp.sqrt(1 - sp.sin(x)**2), sp.Abs(sp.cos(x)))  # true, not proved
    False
    >>> symbolic.is_identity(sp.sqrt(1 - sp.sin(x)**2), sp.cos(x), nonnegative=[sp.cos(x)])
    True

    Sines of products (as in slerp), derivatives and constraints:

    >>> t, w = sp.symbols("t Omega", real=True)
    >>> difference_rule = sp.sin(w) * sp.cos(t * w) - sp.cos(w) * sp.sin(t * w)
    >>> symbolic.is_identity(sp.sin((1 - t) * w), difference_rule)
    True
    >>> symbolic.is_identity(sp.sin(t * w), difference_rule)
    False
    >>> symbolic.is_identity(sp.Derivative(sp.sin(t * w), t), w * sp.cos(t * w), differentiate=True)
    True
    >>> symbolic.is_identity(x**2, 1, constraints=[sp.Eq(x, -1)])
    True
    """
    units = _unit_components(unit)
    assumed = [_as_scalar(e, "nonnegative") for e in nonnegative]
    zeros = [_as_scalar(e, "constraints") for e in constraints]
    if differentiate:
        fixed = {s for comps in units for s in comps} | sp.Tuple(*zeros).free_symbols
        lhs, rhs = _differentiated(lhs, fixed), _differentiated(rhs, fixed)
    left, right = _as_matrix(lhs, "lhs"), _as_matrix(rhs, "rhs")
    if left.shape != right.shape:
        raise ValueError(f"the two sides have different shapes: {left.shape} and {right.shape}")
    extra = sp.Tuple(*assumed, *zeros).free_symbols
    real = {s: sp.Dummy(s.name,
                        real=True) for s in (left.free_symbols | right.free_symbols | extra)}
    # pragma: no mutate start -- these symbols are in no side
    real.update({s: sp.Dummy(s.name, real=True) for comps in units for s in comps if s not in real})
    # pragma: no mutate end
    left, right = left.xreplace(real), right.xreplace(real)
    units = [tuple(real[s] for s in comps) for comps in units]
    assumed, zeros = [e.xreplace(real) for e in assumed], [e.xreplace(real) for e in zeros]
    # pragma: no mutate start -- [] means what () means
    assumptions = (assumed, zeros) if assumed or zeros else ()
    # pragma: no mutate end
    _check_defined(left, units, "lhs", *assumptions)
    _check_defined(right, units, "rhs", *assumptions)
    pairs = list(zip(left, right))
    if zeros:  # random points do not satisfy the constraints: the algebra alone decides
        if not _algebraically_zero_all(pairs, units, *assumptions):
            return False
        # the ideal's points are complex: a True needs a real point (where both sides are defined)
        _require_real_point(
            zeros, units, assumed, [side for pair in pairs for side in pair],
            lambda e, basis: _algebraically_zero(e, units, (), basis),
        )
        return True
    if _numerically_equal(pairs, units, nonnegative=assumed) or _numerically_equal(
        pairs, units, digits=_MORE_DIGITS, nonnegative=assumed
    ):
        # (the second look: a true identity whose terms cancel beyond 40 digits)
        return _algebraically_zero_all(pairs, units, *assumptions)
    return False


def _check_defined(
    side: sp.Matrix,
    units: list[tuple[sp.Symbol, ...]],
    name: str,
    nonnegative: Iterable[sp.Expr] = (),
    constraints: Iterable[sp.Expr] = (),
) -> None:
    """Raise ValueError if a denominator of ``side`` is zero wherever the constraints hold.

    Such a side is defined nowhere, so "equal wherever both sides are defined" would hold
    vacuously: ``(1 - cos(x)**2 - sin(x)**2)/(sin(x)**2 + cos(x)**2 - 1)`` would equal anything.
    Every base of a negative power (after ``tan``, ``sec``, ... become quotients of ``sin`` and
    ``cos``) is reduced by the same algebra that decides identities.
    """
    seen: set[sp.Expr] = set()
    for entry in side:
        rewritten = _to_sin_cos(entry)
        if rewritten.has(sp.zoo, sp.nan):  # a quotient that collapsed to 1/0 on rewriting
            raise ValueError(f"{name} is undefined everywhere: it divides by zero "
                             f"({_shown(entry)})")
        powers = rewritten.atoms(sp.Pow)
        bases = {p.base for p in powers if p.exp.is_negative} - seen
        # each denominator once, however many entries share it
        seen |= bases  # pragma: no mutate -- seen only saves work
        for base in bases:
            if _algebraically_zero(base, units, nonnegative, constraints):
                raise ValueError(
                    f"{name} is undefined everywhere: its denominator {_shown(base)} is zero "
                    "for all values satisfying the constraints"
                )


def _shown(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the checker's real dummies printed under the caller's symbol names."""
    return expr.xreplace({d: sp.Symbol(d.name) for d in expr.atoms(sp.Dummy)})


def _algebraically_zero_all(
    pairs: list[tuple[sp.Expr, sp.Expr]],
    units: list[tuple[sp.Symbol, ...]],
    nonnegative: Iterable[sp.Expr] = (),
    constraints: Iterable[sp.Expr] = (),
) -> bool:
    return all(_algebraically_zero(a - b, units, nonnegative, constraints) for a, b in pairs)


# --- step 1: exact decision ------------------------------------------------------------------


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
        # pragma: no mutate start -- see above
        root = power.exp.is_Rational and not power.exp.is_Integer
        reducible = root and power.base.free_symbols & unit_symbols
        # pragma: no mutate end
        if reducible:
            return sp.Pow(relations.remainder(sp.expand(power.base)), power.exp)
        return power

    return expr.replace(lambda e: isinstance(e, sp.Pow), reduce_base)


def _algebraically_zero(
    diff: sp.Expr,
    units: list[tuple[sp.Symbol, ...]],
    nonnegative: Iterable[sp.Expr] = (),
    constraints: Iterable[sp.Expr] = (),
) -> bool:
    """Decide whether ``diff`` vanishes under the trig, i, unit-vector, root and caller's
    relations."""
    try:
        return _normal_form(diff, units, nonnegative, constraints) == 0
    except (sp.PolynomialError, sp.polys.polyerrors.GeneratorsError):
        return False  # an expression the polynomial algebra cannot represent: not proved


def _normal_form(
    diff: sp.Expr,
    units: list[tuple[sp.Symbol, ...]],
    nonnegative: Iterable[sp.Expr] = (),
    constraints: Iterable[sp.Expr] = (),
) -> sp.Expr:
    """Return the remainder of the numerator of ``diff`` modulo all relations (0 iff an identity).

    ``nonnegative`` and ``constraints`` (expressions assumed ``>= 0`` and ``= 0``) go through the
    same rewriting as ``diff``, so that their angles, roots and absolute values are the same
    variables.
    """
    nonnegative, constraints = tuple(nonnegative), tuple(constraints)
    whole = _to_sin_cos(_reduce_radicands(sp.Tuple(sp.sympify(diff), *nonnegative, *constraints),
                                          units))
    unit_symbols = {s for comps in units for s in comps}
    angles = whole.free_symbols - unit_symbols
    real = set(whole.free_symbols)  # the caller's symbols are real
    relations = _Relations()
    whole = expand_trig(whole, angles, relations, real)

    imaginary = _IMAGINARY
    relations.add(imaginary, (), imaginary**2 + 1)
    whole = whole.xreplace({sp.I: imaginary})
    for comps in units:
        relations.unit(comps)

    # roots and absolute values: new variables with relations (see rotors.symbolic._radicals)
    radicals = Radicals(relations, lambda e: _is_zero_modulo(e, relations), relations.remainder,
                        real)
    # pragma: no mutate start -- adds only a true assumption
    expr, assumed, zeros = whole[0], whole[1:1 + len(nonnegative)], whole[1 + len(nonnegative):]
    # pragma: no mutate end
    for zero in zeros:
        numerator = sp.fraction(sp.together(radicals.eliminate(zero)))[0]
        relations.constraint(sp.expand(numerator))
    for m in assumed:
        radicals.declare_nonnegative(radicals.eliminate(m))
    expr = radicals.eliminate(expr)
    return _remainder_of(expr, relations)


def _is_zero_modulo(expr: sp.Expr, relations: _Relations) -> bool:
    """Whether ``expr`` (in the checker's variables) reduces to zero.

    What the polynomial algebra cannot read raises, and :func:`_algebraically_zero` then answers
    "not proved" for the whole identity.
    """
    return _remainder_of(expr, relations) == 0


def _remainder_of(expr: sp.Expr, relations: _Relations) -> sp.Expr:
    """The remainder of the numerator of ``expr`` modulo ``relations``, with constants decided."""
    expr = _reduce_denominators(expr, relations)
    fast = _reduced_numerator(expr, relations)
    if fast is not None:
        return fast
    numerator, _ = sp.fraction(sp.together(sp.expand(expr)))
    numerator = sp.expand(numerator)
    if not numerator.free_symbols:
        return sp.Integer(0) if _constant_is_zero(numerator) else numerator
    remainder = relations.remainder(numerator)
    if remainder == 0:  # pragma: no mutate -- a shortcut: 0 and 1 pass unchanged
        return remainder
    coefficients = sp.Poly(remainder, *relations.gens(remainder)).coeffs()
    return sp.Integer(0) if all(_constant_is_zero(c) for c in coefficients) else remainder


def _constant_is_zero(value: sp.Expr) -> bool:
    """Decide whether a number such as ``sqrt(3)/2 - cos(pi/6)`` is zero; undecidable counts as
    nonzero."""
    value = sp.simplify(value)
    return bool(value.is_zero)
