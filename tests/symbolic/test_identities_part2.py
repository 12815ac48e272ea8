"""The checker's Part II capabilities: true identities proved, near misses rejected, by the algebra.

Part II (matrices, conversions, interpolation, kinematics) needs sines of products such as
sin(t*Omega), roots and absolute values, derivatives, and 3x3 matrices of unit quaternions.
Every capability is tested on true identities and on near misses (a wrong sign, t for 1 - t, a
dropped constraint, a missing nonnegativity assumption, one wrong matrix entry); the near
misses that agree to more than 40 digits at the sample points can only be rejected by the
algebra, and each is checked to pass the numbers first.
"""

import time

import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from rotors.symbolic import _algebraically_zero, is_identity, vector
from rotors.symbolic._sampling import _numerically_equal
from rotors.symbolic import _sides

t, W, w, x, y = sp.symbols("t Omega omega x y", real=True)
s, a, b, c = sp.symbols("s a b c", real=True)
p0, p1, p2, p3 = sp.symbols("p0:4", real=True)
k, v = vector("k"), vector("v")
q0 = Quaternion(s, a, b, c)
p = Quaternion(p0, p1, p2, p3)
TINY = sp.Rational(1, 10**45)  # below the numerical tolerance of 10**-40


def Q(scalar, vec):
    return Quaternion(scalar, *vec)


def norm2(q):
    return q.a**2 + q.b**2 + q.c**2 + q.d**2


def components(q):
    return sp.Matrix([q.a, q.b, q.c, q.d])


# slerp from q0 to q1 = q0 [cos W, k sin W]: the angle between them is W
q1 = q0 * Q(sp.cos(W), sp.sin(W) * k)


def slerp(u, first=q0, second=q1):
    return (sp.sin((1 - u) * W) / sp.sin(W)) * first + (sp.sin(u * W) / sp.sin(W)) * second


def power(u):
    """q0 (q0* q1)^u, with (q0* q1)^u = [cos uW, k sin uW] written out."""
    return q0 * Q(sp.cos(u * W), sp.sin(u * W) * k)


# a rotation at constant rate w about the unit axis k, and the same after an initial attitude q0
spin = Q(sp.cos(w * t / 2), sp.sin(w * t / 2) * k)
rate = Q(0, w * k)


def explicit_matrix(q):
    """The rotation matrix of a unit quaternion as textbooks write it (the unit constraint used)."""
    s0, x0, y0, z0 = q.a, q.b, q.c, q.d
    return sp.Matrix([
        [1 - 2 * (y0**2 + z0**2), 2 * (x0 * y0 - s0 * z0), 2 * (x0 * z0 + s0 * y0)],
        [2 * (x0 * y0 + s0 * z0), 1 - 2 * (x0**2 + z0**2), 2 * (y0 * z0 - s0 * x0)],
        [2 * (x0 * z0 - s0 * y0), 2 * (y0 * z0 + s0 * x0), 1 - 2 * (x0**2 + y0**2)],
    ])


def _euler_quaternion():
    """Turns by W about z, then w about the new y, then t about the newest x."""
    def turn(axis, angle):
        return Q(sp.cos(angle / 2), sp.sin(angle / 2) * sp.Matrix(axis))
    return turn([0, 0, 1], W) * turn([0, 1, 0], w) * turn([1, 0, 0], t)


CROSS = sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
RODRIGUES = sp.eye(3) + sp.sin(t) * CROSS + (1 - sp.cos(t)) * CROSS * CROSS
R = q0.to_rotation_matrix()  # sympy's, divided by |q|^2
E = explicit_matrix(q0)

# name, lhs, rhs, keyword arguments
TRUE = [
    # 1. sines and cosines of polynomial arguments
    ("sin((1 - t)W) by the difference rule", sp.sin((1 - t) * W), sp.sin(W) * sp.cos(t * W) - sp.cos(W) * sp.sin(t * W), {}),
    ("cos(tW/2) squared", sp.cos(t * W / 2) ** 2, (1 + sp.cos(t * W)) / 2, {}),
    ("products of three symbols", sp.sin(2 * t * W * w), 2 * sp.sin(t * W * w) * sp.cos(t * W * w), {}),
    ("powers in the argument", sp.cos(t**2 + W), sp.cos(t**2) * sp.cos(W) - sp.sin(t**2) * sp.sin(W), {}),
    ("slerp at t = 0", slerp(0), q0, {}),
    ("slerp at t = 1", slerp(1), q1, {}),
    ("slerp stays on the unit sphere", norm2(slerp(t)), 1, {"unit": [q0, k]}),
    ("slerp is q0 (q0* q1)^t", slerp(t), power(t), {"unit": [q0, k]}),
    ("slerp at t = 1/2 halves the angle", slerp(sp.Rational(1, 2)), q0 * Q(sp.cos(W / 2), sp.sin(W / 2) * k), {"unit": [q0, k]}),
    ("slerp between two general unit quaternions, cos W = q0 . p", norm2(slerp(t, q0, p)), 1,
     {"unit": [q0, p], "constraints": [sp.Eq(s * p0 + a * p1 + b * p2 + c * p3, sp.cos(W))]}),
    # 2. roots and absolute values
    ("sqrt(x^2) is |x|", sp.sqrt(x**2), sp.Abs(x), {}),
    ("sqrt(x^2) is x for x >= 0", sp.sqrt(x**2), x, {"nonnegative": [x]}),
    ("|x| is x for x >= 0", sp.Abs(x), x, {"nonnegative": [x]}),
    ("|-x| is x for x >= 0", sp.Abs(-x), x, {"nonnegative": [x]}),
    ("the norm of a unit quaternion", sp.sqrt(s**2 + a**2 + b**2 + c**2), 1, {"unit": [q0]}),
    ("a root squared", sp.sqrt(1 + x**2) ** 2, 1 + x**2, {}),
    ("a root in a denominator", 1 / sp.sqrt(1 + x**2), sp.sqrt(1 + x**2) / (1 + x**2), {}),
    ("|cos(t/2)| with cos(t/2) >= 0", sp.Abs(sp.cos(t / 2)), sp.cos(t / 2), {"nonnegative": [sp.cos(t / 2)]}),
    ("sqrt(1 - sin^2 t) with cos t >= 0", sp.sqrt(1 - sp.sin(t) ** 2), sp.cos(t), {"nonnegative": [sp.cos(t)]}),
    ("|xy| = |x||y|", sp.Abs(x * y), sp.Abs(x) * sp.Abs(y), {}),
    ("sqrt(xy) = sqrt(x) sqrt(y) for x, y >= 0", sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y), {"nonnegative": [x, y]}),
    ("the angle of a unit quaternion, |vector part| = sin(theta/2)",
     sp.sqrt(sp.sin(t / 2) ** 2 * k.dot(k)), sp.sin(t / 2), {"unit": [k], "nonnegative": [sp.sin(t / 2)]}),
    # 3. derivatives
    ("d/dt sin(wt/2)", sp.Derivative(sp.sin(w * t / 2), t), w * sp.cos(w * t / 2) / 2, {"differentiate": True}),
    ("q' = q w / 2, body rate", sp.Derivative(spin, t), spin * rate / 2, {"unit": [k], "differentiate": True}),
    ("q' = w q / 2, world rate (the same for a fixed axis)", sp.Derivative(spin, t), rate * spin / 2,
     {"unit": [k], "differentiate": True}),
    ("q' = q w / 2 after an initial attitude", sp.Derivative(q0 * spin, t), q0 * spin * rate / 2,
     {"unit": [k], "differentiate": True}),
    ("q' = q w / 2 as a 4-vector", sp.Derivative(components(spin), t), components(spin * rate / 2),
     {"unit": [k], "differentiate": True}),
    ("|d slerp / dt| = W", sum(sp.Derivative(e, t) ** 2 for e in components(slerp(t))), W**2,
     {"unit": [q0, k], "differentiate": True}),
    # 4. 3x3 matrices of unit quaternions
    ("R^T R = I (sympy's matrix)", R.T * R, sp.eye(3), {"unit": [q0]}),
    ("det R = 1 (sympy's matrix)", R.det(), 1, {"unit": [q0]}),
    ("R^T R = I (explicit matrix)", E.T * E, sp.eye(3), {"unit": [q0]}),
    ("det R = 1 (explicit matrix)", E.det(), 1, {"unit": [q0]}),
    ("R(pq) = R(p) R(q)", (p * q0).to_rotation_matrix(), p.to_rotation_matrix() * q0.to_rotation_matrix(), {"unit": [p, q0]}),
    ("R(pq) = R(p) R(q), explicit", explicit_matrix(p * q0), explicit_matrix(p) * explicit_matrix(q0), {"unit": [p, q0]}),
    ("R(-q) = R(q)", explicit_matrix(-q0), E, {}),
    ("Euler angles z-y-x: the quaternion product's matrix", _euler_quaternion().to_rotation_matrix(),
     sp.rot_axis3(W).T * sp.rot_axis2(w).T * sp.rot_axis1(t).T, {}),
    ("Rodrigues' matrix is the quaternion's", Q(sp.cos(t / 2), sp.sin(t / 2) * k).to_rotation_matrix(), RODRIGUES, {"unit": [k]}),
    ("the sandwich is the matrix", (q0 * Q(0, v) * q0.conjugate()).to_Matrix()[1:, :], E * v, {"unit": [q0]}),
    ("the scalar part from the trace, s >= 0", sp.sqrt(1 + R.trace()) / 2, s, {"unit": [q0], "nonnegative": [s]}),
    ("|2 sin t cos t| = 2 sin t cos t for both >= 0", sp.Abs(sp.sin(2 * t)), 2 * sp.sin(t) * sp.cos(t),
     {"nonnegative": [sp.sin(t), sp.cos(t)]}),
]


def _wrong_entry(matrix, i, j):
    """``matrix`` with entry (i, j) changed: a sign flipped (off the diagonal) or 1 - e for e."""
    wrong = sp.Matrix(matrix)
    wrong[i, j] = -wrong[i, j] if i != j else wrong[i, j] + 2 * (q0.b**2 - q0.a**2)
    return wrong


FALSE = [
    ("sin((1 - t)W) with the wrong sign", sp.sin((1 - t) * W), sp.sin(W) * sp.cos(t * W) + sp.cos(W) * sp.sin(t * W), {}),
    ("slerp with t for 1 - t", slerp(1 - t), power(t), {"unit": [q0, k]}),
    ("slerp without the unit axis", norm2(slerp(t)), 1, {"unit": [q0]}),
    ("slerp without the unit q0", norm2(slerp(t)), 1, {"unit": [k]}),
    ("slerp at half the angle", slerp(t), q0 * Q(sp.cos(t * W / 2), sp.sin(t * W / 2) * k), {"unit": [q0, k]}),
    ("sqrt(x^2) is not x", sp.sqrt(x**2), x, {}),
    ("|x| is not x without x >= 0", sp.Abs(x), x, {}),
    ("|x| is not -x for x >= 0", sp.Abs(x), -x, {"nonnegative": [x]}),
    ("sqrt(1 - sin^2 t) is not cos t without cos t >= 0", sp.sqrt(1 - sp.sin(t) ** 2), sp.cos(t), {}),
    ("|cos(t/2)| needs its sign", sp.Abs(sp.cos(t / 2)), sp.cos(t / 2), {}),
    ("sqrt(xy) is not sqrt(x) sqrt(y) for all reals", sp.sqrt(x * y), sp.sqrt(x) * sp.sqrt(y), {}),
    ("the norm without the unit constraint", sp.sqrt(s**2 + a**2 + b**2 + c**2), 1, {}),
    ("derivative without the half", sp.Derivative(spin, t), spin * rate, {"unit": [k], "differentiate": True}),
    ("world rate after an initial attitude", sp.Derivative(q0 * spin, t), rate * q0 * spin / 2,
     {"unit": [k], "differentiate": True}),
    ("derivative with the wrong sign", sp.Derivative(spin, t), -spin * rate / 2, {"unit": [k], "differentiate": True}),
    ("R^T R = I without the unit constraint", E.T * E, sp.eye(3), {}),
    ("det R = 1 without the unit constraint", E.det(), 1, {}),
    ("the sandwich is the transposed matrix", (q0 * Q(0, v) * q0.conjugate()).to_Matrix()[1:, :], E.T * v, {"unit": [q0]}),
    ("the scalar part from the trace needs s >= 0", sp.sqrt(1 + R.trace()) / 2, s, {"unit": [q0]}),
    ("the scalar part from the trace is not -s", sp.sqrt(1 + R.trace()) / 2, -s, {"unit": [q0], "nonnegative": [s]}),
    ("Euler angles in the wrong order", _euler_quaternion().to_rotation_matrix(),
     sp.rot_axis1(t).T * sp.rot_axis2(w).T * sp.rot_axis3(W).T, {}),
    ("Rodrigues' matrix needs the unit axis", Q(sp.cos(t / 2), sp.sin(t / 2) * k).to_rotation_matrix(), RODRIGUES, {}),
    ("R(pq) = R(q) R(p)", explicit_matrix(p * q0), explicit_matrix(q0) * explicit_matrix(p), {"unit": [p, q0]}),
    *[
        (f"R^T R = I with entry ({i}, {j}) of R wrong", _wrong_entry(E, i, j).T * _wrong_entry(E, i, j), sp.eye(3),
         {"unit": [q0]})
        for i in range(3)
        for j in range(3)
    ],
]

# agree to more than 40 digits at the sample points: only the algebra can reject them
BEYOND_DIGITS = [
    ("slerp off by 1e-45 t", norm2(slerp(t)), 1 + TINY * t, {"unit": [q0, k]}),
    ("sin((1 - t)W) off by 1e-45 sin(tW)", sp.sin((1 - t) * W),
     sp.sin(W) * sp.cos(t * W) - sp.cos(W) * sp.sin(t * W) + TINY * sp.sin(t * W), {}),
    ("a root off by 1e-45", sp.sqrt(x**2), x + TINY, {"nonnegative": [x]}),
    ("an absolute value off by 1e-45 x", sp.Abs(sp.cos(t / 2)), (1 + TINY) * sp.cos(t / 2), {"nonnegative": [sp.cos(t / 2)]}),
    ("a derivative off by 1e-45", sp.Derivative(spin, t), spin * rate * (1 + TINY) / 2, {"unit": [k], "differentiate": True}),
    *[
        (f"R(pq) = R(p) R(q) with entry ({i}, {j}) off by 1e-45 p0",
         explicit_matrix(p * q0), explicit_matrix(p) * explicit_matrix(q0) + TINY * p0 * sp.eye(3)[:, i] * sp.eye(3)[j, :],
         {"unit": [p, q0]})
        for i in range(3)
        for j in range(3)
    ],
]


def _ids(cases):
    return [case[0] for case in cases]


@pytest.mark.parametrize("name, lhs, rhs, options", TRUE, ids=_ids(TRUE))
def test_true_identities_are_proved(name, lhs, rhs, options):
    assert is_identity(lhs, rhs, **options) is True


@pytest.mark.parametrize("name, lhs, rhs, options", FALSE, ids=_ids(FALSE))
def test_near_misses_are_rejected(name, lhs, rhs, options):
    assert is_identity(lhs, rhs, **options) is False


def _prepared(lhs, rhs, options):
    """The pairs, units and assumptions as is_identity hands them to its two gates."""
    if options.get("differentiate"):
        lhs, rhs = _sides._differentiated(lhs), _sides._differentiated(rhs)
    pairs = list(zip(_sides._as_matrix(lhs, "lhs"), _sides._as_matrix(rhs, "rhs")))
    units = [tuple(u.args[:4]) if isinstance(u, Quaternion) else tuple(u) for u in options.get("unit", ())]
    return pairs, units, list(options.get("nonnegative", ())), [
        e.lhs - e.rhs if isinstance(e, sp.Equality) else e for e in options.get("constraints", ())
    ]


@pytest.mark.parametrize("name, lhs, rhs, options", FALSE, ids=_ids(FALSE))
def test_the_algebra_alone_rejects_the_near_misses(name, lhs, rhs, options):
    pairs, units, assumed, zeros = _prepared(lhs, rhs, options)
    assert not all(_algebraically_zero(l - r, units, assumed, zeros) for l, r in pairs)


@pytest.mark.parametrize("name, lhs, rhs, options", TRUE, ids=_ids(TRUE))
def test_the_algebra_alone_proves_the_true_identities(name, lhs, rhs, options):
    pairs, units, assumed, zeros = _prepared(lhs, rhs, options)
    assert all(_algebraically_zero(l - r, units, assumed, zeros) for l, r in pairs)


@pytest.mark.parametrize("name, lhs, rhs, options", BEYOND_DIGITS, ids=_ids(BEYOND_DIGITS))
def test_differences_beyond_40_digits_are_rejected_by_the_algebra(name, lhs, rhs, options):
    pairs, units, assumed, _ = _prepared(lhs, rhs, options)
    assert _numerically_equal(pairs, units, nonnegative=assumed)  # the numbers cannot tell...
    assert is_identity(lhs, rhs, **options) is False  # ...so the exact step must


# --- what the new keywords mean ---------------------------------------------------------------


def test_nonnegative_restricts_the_sample_points():
    """sqrt(x^2) = x is false for x < 0: the numbers alone reject it unless x >= 0 is assumed."""
    pairs, _, _, _ = _prepared(sp.sqrt(x**2), x, {})
    assert not _numerically_equal(pairs, [])
    assert _numerically_equal(pairs, [], nonnegative=[x])


def test_an_assumption_nothing_satisfies_is_refused():
    with pytest.raises(ValueError, match="nonnegative: no point"):
        is_identity(x, y, nonnegative=[-1 - x**2])


def test_contradictory_constraints_are_refused():
    with pytest.raises(ValueError, match="constraints contradict"):
        is_identity(x, y, constraints=[x - 1, sp.Eq(x, 2)])


def test_constraints_are_used_by_the_algebra():
    assert is_identity(x**2, 1, constraints=[x - 1])
    assert not is_identity(x**2, 2, constraints=[x - 1])
    # x^3 = 1 has the real root 1 only, but the algebra works over the complex numbers,
    # where x^2 = 1 fails: True is a proof, this False only "not proved"
    assert not is_identity(x**2, 1, constraints=[sp.Eq(x**3, 1)])


def test_constraints_whose_leading_terms_overlap_get_a_groebner_basis():
    """x - y = x (y^2 - 1) - y (x y - 1) is in the ideal, but dividing by the two relations as
    they stand leaves x - y: only a Gröbner basis (which contains x - y) proves it."""
    from rotors.symbolic import _relations

    relations = _relations.Relations()
    relations.constraint(x * y - 1)
    relations.constraint(y**2 - 1)
    assert set(relations.basis()) != {x * y - 1, y**2 - 1}
    assert is_identity(x, y, constraints=[x * y - 1, y**2 - 1])
    assert not is_identity(x, -y, constraints=[x * y - 1, y**2 - 1])


def test_a_root_with_a_denominator_gets_a_groebner_basis(monkeypatch):
    """sqrt(sin t/(1 + cos t)) gives r^2 (1 + C) = S, whose leading term r^2 C shares C with C^2."""
    from rotors.symbolic import _relations

    calls = []
    original = _relations.sp.groebner
    monkeypatch.setattr(_relations.sp, "groebner", lambda *a, **kw: calls.append(a) or original(*a, **kw))
    _relations._groebner.cache_clear()
    root = sp.sqrt(sp.sin(t) / (1 + sp.cos(t)))
    assert is_identity(root * (1 + x), root + x * root)
    assert calls  # a true Gröbner basis, not the coprime shortcut
    assert not is_identity(root * (1 + x), root + x * root + TINY * root)


def test_relations_whose_leading_terms_are_coprime_are_their_own_basis(monkeypatch):
    """Leading terms x^2, y^2, z^3 (lex, x > y > z) share no variable, pairwise: by Buchberger's
    first criterion the relations are already a Gröbner basis, returned as they are, uncomputed;
    one shared variable (x y and y^2) computes the basis."""
    from rotors.symbolic import _relations

    z = sp.Symbol("z", real=True)
    calls = []
    original = _relations.sp.groebner
    monkeypatch.setattr(_relations.sp, "groebner", lambda *a, **kw: calls.append(a) or original(*a, **kw))
    _relations._groebner.cache_clear()
    coprime = (x**2 + y - 1, y**2 - 2, z**3 - 2)
    assert _relations._groebner(coprime, (x, y, z)) is coprime
    assert calls == []
    sharing = (x * y - 1, y**2 - 1, z**3 - 2)
    assert set(_relations._groebner(sharing, (x, y, z))) != set(sharing)
    assert len(calls) == 1


def test_a_nonscalar_assumption_is_refused():
    with pytest.raises(ValueError, match="each entry of nonnegative must be a scalar"):
        is_identity(x, x, nonnegative=[sp.Matrix([x, y])])


def test_derivatives_are_refused_unless_asked_to_evaluate_them():
    lhs, rhs = sp.Derivative(sp.sin(w * t / 2), t), w * sp.cos(w * t / 2) / 2
    with pytest.raises(ValueError, match="Derivative"):
        is_identity(lhs, rhs)
    assert is_identity(lhs, rhs, differentiate=True)


def test_a_derivative_along_a_constrained_symbol_is_refused():
    """k.k = 1 on the sphere, but d/dk_x (k.k) = 2 k_x: the constraint does not fix derivatives."""
    with pytest.raises(ValueError, match="derivative with respect to k_x"):
        is_identity(sp.Derivative(k.dot(k), k[0]), 0, unit=[k], differentiate=True)
    with pytest.raises(ValueError, match="derivative with respect to x"):
        is_identity(sp.Derivative(x**2, x), 2, constraints=[x - 1], differentiate=True)
    assert is_identity(sp.Derivative(k.dot(k), k[0]), 2 * k[0], differentiate=True)  # k free: fine


def test_higher_derivatives():
    assert is_identity(sp.Derivative(sp.sin(w * t), (t, 2)), -(w**2) * sp.sin(w * t), differentiate=True)
    assert not is_identity(sp.Derivative(sp.sin(w * t), (t, 2)), w**2 * sp.sin(w * t), differentiate=True)


def test_a_quaternion_is_differentiated_entry_by_entry():
    derivative = _sides._differentiated(sp.Derivative(spin, t))
    assert isinstance(derivative, Quaternion)
    assert derivative.a == sp.diff(spin.a, t) and derivative.d == sp.diff(spin.d, t)


def test_the_angles_of_a_product_are_independent_of_its_factors():
    """sin(tW) is not sin(t) sin(W) or a multiple of sin(W): each monomial is its own angle."""
    assert not is_identity(sp.sin(t * W), sp.sin(t) * sp.sin(W))
    assert not is_identity(sp.sin(t * W) + TINY * sp.cos(t * W), sp.sin(t * W))
    assert is_identity(sp.sin(W * t), sp.sin(t * W))


def test_an_absolute_value_of_a_complex_number_is_not_its_square_root():
    """|z|^2 = z^2 only for real z: |i x| is |x|, not sqrt(-x^2)."""
    assert is_identity(sp.Abs(sp.I * x) ** 2, x**2)
    assert not is_identity(sp.Abs(sp.I * x + y) ** 2, (sp.I * x + y) ** 2)


def test_sign_dependent_identities_stay_unproved_without_an_assumption():
    """sqrt(1 - sin^2 t) = |cos t| holds, but the algebra knows only r^2 = A^2: not proved."""
    assert not is_identity(sp.sqrt(1 - sp.sin(t) ** 2), sp.Abs(sp.cos(t)))
    assert is_identity(sp.sqrt(1 - sp.sin(t) ** 2), sp.Abs(sp.cos(t)), nonnegative=[sp.cos(t)])


MATRIX_PROOFS = [case for case in TRUE if case[0].startswith(("R^T", "det", "R(pq)"))]


@pytest.mark.parametrize("name, lhs, rhs, options", MATRIX_PROOFS, ids=_ids(MATRIX_PROOFS))
def test_matrix_proofs_report_their_time(name, lhs, rhs, options, capsys):
    """Timing report only (the machine is shared): the design's budget is 2 s a proof."""
    start = time.perf_counter()
    assert is_identity(lhs, rhs, **options)
    with capsys.disabled():
        print(f"\n  {name}: {time.perf_counter() - start:.2f} s", end="")
