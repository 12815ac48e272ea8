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
