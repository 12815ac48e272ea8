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


def best_times(ours, theirs, repeat: int) -> tuple[float, float]:
    """Best per-call times of ``ours`` and ``theirs`` in seconds, timed alternately.

    Alternating the two in every repeat exposes both to the same machine load, so the ratio
    stays meaningful on a busy machine even when the absolute times drift.
    """
    timers = [timeit.Timer(ours), timeit.Timer(theirs)]
    numbers = [max(1, t.autorange()[0] // 5) for t in timers]
    best = [float("inf"), float("inf")]
    for _ in range(repeat):
        for i, (timer, number) in enumerate(zip(timers, numbers)):
            best[i] = min(best[i], timer.timeit(number) / number)
    return best[0], best[1]


def cases(n: int, rng: np.random.Generator):
    """Yield (name, rotors call, reference call, target ratio, name of the reference)."""
    q = rng.normal(size=(n, 4))
    p = rng.normal(size=(n, 4))
    v = rng.normal(size=(n, 3))
    q1, v1 = q[0], v[0]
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=1_000_000, help="batch size (default 10^6)")
    parser.add_argument("--repeat", type=int, default=7, help="repeats, best taken (default 7)")
    args = parser.parse_args()
    rng = np.random.default_rng(2018)
    print(f"batch n = {args.n:,}; best of {args.repeat}; ratio = rotors time / reference time")
    print(f"{'case':24} {'rotors':>11} {'reference':>11} {'ratio':>6} {'target':>7}  reference")
    worst = []
    for name, ours, theirs, target, ref in cases(args.n, rng):
        t_ours, t_ref = best_times(ours, theirs, args.repeat)
        ratio = t_ours / t_ref
        flag = "ok" if ratio <= target else "MISSED"
        worst.append(flag)
        print(f"{name:24} {t_ours * 1e3:9.3f}ms {t_ref * 1e3:9.3f}ms {ratio:6.2f} {'≤' + str(target):>7}  {ref} [{flag}]")
    print(f"{worst.count('ok')} of {len(worst)} targets met")


if __name__ == "__main__":
    main()
