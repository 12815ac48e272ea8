"""Speed of rotors against scipy and numpy-quaternion, as ratios measured in one run.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/speed.py``). Each case times the
rotors call and its reference on the same inputs, best of several repeats, and prints
``rotors / reference``; below 1 means rotors is faster. The design's targets are printed
beside each ratio. Nothing here asserts: speed is reported, not tested.
"""

from __future__ import annotations

import argparse
import timeit

import numpy as np
import quaternion as npq
from scipy.spatial.transform import Rotation

from rotors import quaternion as qt


def best_time(func, repeat: int) -> float:
    """Return the best per-call time of ``func`` in seconds over ``repeat`` runs."""
    timer = timeit.Timer(func)
    number, _ = timer.autorange()
    number = max(1, number // 5)
    return min(timer.repeat(repeat=repeat, number=number)) / number


def cases(n: int, rng: np.random.Generator):
    """Yield (name, rotors call, reference call, target ratio)."""
    q = rng.normal(size=(n, 4))
    p = rng.normal(size=(n, 4))
    v = rng.normal(size=(n, 3))
    q1, v1 = q[0], v[0]
    matrices = Rotation.from_quat(q, scalar_first=True).as_matrix()
    pq, qq = npq.as_quat_array(p), npq.as_quat_array(q)
    yield ("rotate, paired", lambda: qt.rotate(q, v),
           lambda: Rotation.from_quat(q, scalar_first=True).apply(v), 0.5, "scipy")
    yield ("rotate, one q to all v", lambda: qt.rotate(q1, v),
           lambda: Rotation.from_quat(q1, scalar_first=True).apply(v), 1.0, "scipy")
    yield ("rotate, single", lambda: qt.rotate(q1, v1),
           lambda: Rotation.from_quat(q1, scalar_first=True).apply(v1), 1.0, "scipy")
    yield ("mul, paired", lambda: qt.mul(p, q),
           lambda: npq.as_float_array(npq.as_quat_array(p) * npq.as_quat_array(q)), 3.0,
           "numpy-quaternion (with float-array conversion)")
    yield ("mul, paired", lambda: qt.mul(p, q), lambda: pq * qq, 3.0,
           "numpy-quaternion (quaternion dtype, no conversion)")
    yield ("to_matrix", lambda: qt.to_matrix(q),
           lambda: Rotation.from_quat(q, scalar_first=True).as_matrix(), 1.0, "scipy")
    del matrices


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=1_000_000, help="batch size (default 10^6)")
    parser.add_argument("--repeat", type=int, default=5, help="repeats, best taken (default 5)")
    args = parser.parse_args()
    rng = np.random.default_rng(2018)
    print(f"batch n = {args.n:,}; best of {args.repeat}; ratio = rotors time / reference time")
    print(f"{'case':24} {'rotors':>11} {'reference':>11} {'ratio':>6} {'target':>7}  reference")
    worst = []
    for name, ours, theirs, target, ref in cases(args.n, rng):
        t_ours = best_time(ours, args.repeat)
        t_ref = best_time(theirs, args.repeat)
        ratio = t_ours / t_ref
        flag = "ok" if ratio <= target else "MISSED"
        worst.append(flag)
        print(f"{name:24} {t_ours * 1e3:9.3f}ms {t_ref * 1e3:9.3f}ms {ratio:6.2f} {'≤' + str(target):>7}  {ref} [{flag}]")
    print(f"{worst.count('ok')} of {len(worst)} targets met")


if __name__ == "__main__":
    main()
