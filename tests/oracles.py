"""Independent references for the tests: mpmath at high precision, written from the definitions.

Nothing here imports rotors: each function recomputes a result from first principles so the
package is checked against something it could not have copied.
"""

from __future__ import annotations

import mpmath
import numpy as np

mpmath.mp.dps = 50


def mp(values) -> list:
    """Convert floats to mpmath numbers, exactly."""
    return [mpmath.mpf(float(c)) for c in values]


def hamilton(p, q):
    """Hamilton product from the multiplication table i^2 = j^2 = k^2 = ijk = -1, in mpmath."""
    s1, x1, y1, z1 = p if isinstance(p[0], mpmath.mpf) else mp(p)
    s2, x2, y2, z2 = q if isinstance(q[0], mpmath.mpf) else mp(q)
    return [
        s1 * s2 - x1 * x2 - y1 * y2 - z1 * z2,
        s1 * x2 + x1 * s2 + y1 * z2 - z1 * y2,
        s1 * y2 - x1 * z2 + y1 * s2 + z1 * x2,
        s1 * z2 + x1 * y2 - y1 * x2 + z1 * s2,
    ]


def sandwich(q, v):
    """Vector part of q [0, v] q^-1 computed with two Hamilton products in mpmath."""
    qm = mp(q)
    n2 = sum(c * c for c in qm)
    inv = [qm[0] / n2] + [-c / n2 for c in qm[1:]]
    return hamilton(hamilton(qm, [mpmath.mpf(0)] + mp(v)), inv)[1:]


def rodrigues(v, axis, angle):
    """Rodrigues' formula in mpmath, with the axis normalised at high precision."""
    k = mp(axis)
    length = mpmath.sqrt(sum(c * c for c in k))
    k = [c / length for c in k]
    vm = mp(v)
    t = mpmath.mpf(float(angle))
    c, s = mpmath.cos(t), mpmath.sin(t)
    kv = sum(a * b for a, b in zip(k, vm))
    cross = [k[1] * vm[2] - k[2] * vm[1], k[2] * vm[0] - k[0] * vm[2], k[0] * vm[1] - k[1] * vm[0]]
    return [vm[i] * c + cross[i] * s + k[i] * kv * (1 - c) for i in range(3)]


def to_float(values) -> np.ndarray:
    return np.array([float(x) for x in values])


def ulp_error(computed, reference, scale) -> float:
    """Largest error of ``computed`` in units of eps * ``scale``: a normwise error in ulps.

    For a rotated vector the scale is |v|, so "4 ulp" means no component is off by more than
    4 * 2**-52 * |v|, whatever its own size (a per-component ulp would be meaningless for a
    component that cancels to nearly zero).
    """
    err = max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(computed, reference))
    unit = max(np.finfo(np.float64).eps * float(scale), 2.0**-1074)  # subnormals: their fixed ulp
    return float(err / mpmath.mpf(unit))


# --- references for the conversions, written from the definitions (mpmath, 50 digits) --------


def norm(values):
    return mpmath.sqrt(sum(c * c for c in values))


def conj(q):
    return [q[0]] + [-c for c in q[1:]]


def axis_quaternion(axis: int, angle):
    """[cos(a/2), e sin(a/2)] for coordinate axis 0, 1 or 2 (x, y, z), in mpmath."""
    half = mpmath.mpf(float(angle)) / 2
    q = [mpmath.cos(half), mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)]
    q[1 + axis] = mpmath.sin(half)
    return q


def euler_quaternion(seq: str, angles):
    """The product of the three single-axis quaternions: in the order of the string for
    intrinsic (upper-case) sequences, in the reverse order for extrinsic ones."""
    factors = [axis_quaternion("xyz".index(ch.lower()), a) for ch, a in zip(seq, angles)]
    if seq.islower():
        factors = factors[::-1]
    return hamilton(hamilton(factors[0], factors[1]), factors[2])


def rotvec_quaternion(r):
    """[cos(|r|/2), r sin(|r|/2) / |r|] in mpmath (the identity for r = 0)."""
    rm = mp(r)
    theta = norm(rm)
    if theta == 0:
        return [mpmath.mpf(1), mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)]
    f = mpmath.sin(theta / 2) / theta
    return [mpmath.cos(theta / 2)] + [c * f for c in rm]


def canonical(q):
    """q or -q, whichever has its first nonzero component positive."""
    for c in q:
        if c != 0:
            return q if c > 0 else [-x for x in q]
    return q


def rotvec_of(q):
    """theta k of the canonical q: theta = 2 atan2(|u|, s) in [0, pi]."""
    qm = canonical(mp(q))
    n = norm(qm[1:])
    if n == 0:
        return [mpmath.mpf(0)] * 3
    theta = 2 * mpmath.atan2(n, qm[0])
    return [c * theta / n for c in qm[1:]]


def quaternion_exp(q):
    """The exponential series sum q^n / n!, summed until the terms vanish at 50 digits."""
    size = float(np.linalg.norm(np.asarray(q, dtype=float)))
    with mpmath.workdps(60 + int(0.44 * size)):  # the terms grow to e^|q| before they shrink
        qm = mp(q)
        term = [mpmath.mpf(1), mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)]
        total = list(term)
        for n in range(1, 400 + int(5 * size)):
            term = [c / n for c in hamilton(term, qm)]
            total = [a + b for a, b in zip(total, term)]
            if n > size and norm(term) < mpmath.mpf(10) ** -60 * norm(total):
                return [+c for c in total]
    raise AssertionError("the series did not converge")


def quaternion_log(q):
    """[ln|q|, u/|u| * angle] with the angle of q from the real axis (x axis on the negative reals)."""
    qm = mp(q)
    n = norm(qm[1:])
    length = norm(qm)
    angle = mpmath.atan2(n, qm[0])  # acos(s / |q|) would lose digits where the angle is tiny
    direction = [c / n for c in qm[1:]] if n != 0 else [mpmath.mpf(1), mpmath.mpf(0), mpmath.mpf(0)]
    return [mpmath.log(length)] + [c * angle for c in direction]


def unit(q):
    qm = q if isinstance(q[0], mpmath.mpf) else mp(q)
    n = norm(qm)
    return [c / n for c in qm]


def rotation_angle(p, q):
    """Angle of the rotation p* q (unit p, q), from the rotation matrix's trace: acos((tr - 1)/2)."""
    d = hamilton(conj(unit(p)), unit(q))
    tr = 3 - 4 * (d[1] ** 2 + d[2] ** 2 + d[3] ** 2)  # trace of its matrix, from the matrix formula
    c = (tr - 1) / 2
    return mpmath.acos(max(min(c, mpmath.mpf(1)), mpmath.mpf(-1)))


def slerp(q0, q1, t):
    """Great-circle interpolation of the normalised ends, short path, from the sine formula."""
    a, b = unit(q0), unit(q1)
    dot = sum(x * y for x, y in zip(a, b))
    if dot < 0:
        b, dot = [-c for c in b], -dot
    omega = mpmath.acos(min(dot, mpmath.mpf(1)))
    tm = mpmath.mpf(float(t))
    if omega == 0:
        return a
    c0, c1 = mpmath.sin((1 - tm) * omega) / mpmath.sin(omega), mpmath.sin(tm * omega) / mpmath.sin(omega)
    return [c0 * x + c1 * y for x, y in zip(a, b)]


def matrix(q):
    """The matrix of v -> q v q^-1, column by column as images of the basis vectors."""
    columns = [sandwich(q, e) for e in ([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0])]
    return [[columns[j][i] for j in range(3)] for i in range(3)]


def quaternion_of_matrix(R):
    """Bar-Itzhack (2000): the unit eigenvector of the largest eigenvalue of his symmetric 4x4
    matrix K, components ordered (x, y, z, s) there; returned scalar first, canonical sign."""
    r = [[mpmath.mpf(float(R[i][j])) for j in range(3)] for i in range(3)]
    K = mpmath.matrix([
        [r[0][0] - r[1][1] - r[2][2], r[1][0] + r[0][1], r[2][0] + r[0][2], r[2][1] - r[1][2]],
        [r[1][0] + r[0][1], r[1][1] - r[0][0] - r[2][2], r[2][1] + r[1][2], r[0][2] - r[2][0]],
        [r[2][0] + r[0][2], r[2][1] + r[1][2], r[2][2] - r[0][0] - r[1][1], r[1][0] - r[0][1]],
        [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1], r[0][0] + r[1][1] + r[2][2]],
    ]) / 3
    values, vectors = mpmath.eigsy(K)
    best = max(range(4), key=lambda n: values[n])
    x, y, z, s = (vectors[n, best] for n in range(4))
    return canonical(unit([s, x, y, z]))


def distance_up_to_sign(computed, reference):
    """Largest component error of computed against reference or -reference, whichever is nearer."""
    plus = max(abs(mpmath.mpf(float(c)) - r) for c, r in zip(computed, reference))
    minus = max(abs(mpmath.mpf(float(c)) + r) for c, r in zip(computed, reference))
    return min(plus, minus)


EPS = mpmath.mpf(2) ** -52


def ulps(error, scale=1.0) -> float:
    """An absolute error in units of eps * scale (eps = 2**-52): a normwise error in ulps."""
    return float(mpmath.mpf(error) / (EPS * mpmath.mpf(scale)))


def euler_angles(seq: str, q, start):
    """The exact Euler angles of the rotation of q (any length): the root, near ``start``, of
    vec(euler_quaternion(seq, angles)^* q / |q|) = 0, found by Newton's method at 50 digits."""
    target = unit(mp(q))

    def residual(*angles):
        e = _euler_mp(seq, angles)
        d = hamilton(conj(e), target)
        sign = 1 if d[0] >= 0 else -1
        return [sign * c for c in d[1:]]

    root = mpmath.findroot(residual, [mpmath.mpf(float(a)) for a in start], tol=mpmath.mpf(10) ** -45)
    return [root[n] for n in range(3)]


def _euler_mp(seq, angles):
    """euler_quaternion for angles that are already mpmath numbers (no rounding to float)."""
    def factor(ch, a):
        q = [mpmath.cos(a / 2), mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0)]
        q["xyz".index(ch.lower()) + 1] = mpmath.sin(a / 2)
        return q
    factors = [factor(ch, a) for ch, a in zip(seq, angles)]
    if seq.islower():
        factors = factors[::-1]
    return hamilton(hamilton(factors[0], factors[1]), factors[2])


def great_circle(q0, q1, t):
    """Shoemake's slerp in mpmath: the sine formula between the ends as given (no sign choice)."""
    a, b = unit(q0), unit(q1)
    omega = mpmath.acos(max(min(sum(x * y for x, y in zip(a, b)), mpmath.mpf(1)), mpmath.mpf(-1)))
    tm = mpmath.mpf(float(t))
    if omega == 0:
        return a
    c0, c1 = mpmath.sin((1 - tm) * omega) / mpmath.sin(omega), mpmath.sin(tm * omega) / mpmath.sin(omega)
    return [c0 * x + c1 * y for x, y in zip(a, b)]


def squad(keys, t):
    """Squad as Shoemake (1985) defines it: keys aligned once, then three plain great circles."""
    q = [unit(k) for k in keys]
    for i in range(1, len(q)):
        if sum(a * b for a, b in zip(q[i - 1], q[i])) < 0:
            q[i] = [-c for c in q[i]]
    controls = [q[0]]
    for i in range(1, len(q) - 1):
        back = conj(q[i])
        la = quaternion_log(to_float(hamilton(back, q[i + 1])))
        lb = quaternion_log(to_float(hamilton(back, q[i - 1])))
        tangent = [-(x + y) / 4 for x, y in zip(la, lb)]
        controls.append(hamilton(q[i], quaternion_exp(to_float(tangent))))
    controls.append(q[-1])
    i = min(int(np.floor(t)), len(q) - 2)
    h = t - i
    outer = great_circle(q[i], q[i + 1], h)
    inner = great_circle(controls[i], controls[i + 1], h)
    return to_float(great_circle(outer, inner, 2 * h * (1 - h)))
