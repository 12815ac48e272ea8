"""Speed of rotors against scipy and numpy-quaternion, as ratios measured in one run.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/speed.py``; ``-n 1000`` for a quick
run at one size, ``--only rotate mul`` for the cases whose name starts with one of the words). For every public
function of :mod:`rotors.quaternion` and every batch size it times three calls on the same
inputs, alternately, and keeps the best of several repeats of each:

- ``rotors``: the function, validation included (it is part of the cost a caller pays);
- ``reference``: the natural call of scipy's ``Rotation`` (``scalar_first=True``) or of
  numpy-quaternion, including the conversions a caller holding float arrays would make;
- ``floor``: the memory passes the operation cannot avoid in numpy: one read of every input,
  one write of a fresh output, and one read of that output (a validation pass), each a single
  numpy call (``np.add.reduce`` and ``ndarray.fill``).

It prints ``rotors / reference`` (below 1: rotors is faster) with the design's target, and
``rotors / floor`` (how far the function is from the cost of just touching its data). Functions
not in the package yet are skipped with a note. Nothing here asserts: speed is reported, not
tested, because the machine may be shared and the absolute times drift.
"""

from __future__ import annotations

import argparse
import time
import timeit
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
import quaternion as npq
from scipy.spatial.transform import Rotation, Slerp

from rotors import quaternion as qt
from rotors import _blocks
from rotors.quaternion._algebra import _hamilton, _rotated  # the formulas, unchecked

SIZES = (1, 1_000, 1_000_000)


@dataclass
class Case:
    """One timed comparison: a rotors call, its reference, and the arrays that bound its floor."""

    name: str
    function: str  # the rotors.quaternion attribute it needs (skipped while missing)
    ours: Callable[[], object]
    theirs: Callable[[], object]
    reference: str
    inputs: tuple[np.ndarray, ...]


def target(case: Case, n: int) -> float | None:
    """The design's target ratio for ``case`` at batch size ``n`` (``design.md``, "Targets").

    One call: at most 1x scipy's single call, and 2x numpy-quaternion for the products and
    curves it has (float arrays in and out). At 10^6: rotate 0.5x scipy paired and 1x for one
    rotation of many vectors, mul 3x numpy-quaternion, every conversion 1x scipy; at 10^3 the
    paired rotation 0.5x. The indented rows (the plain-numpy forms) and the bare
    quaternion-dtype product have no target; they show where a floor lies.
    """
    if case.name.startswith(" ") or case.reference == "npq, quaternion dtype":
        return None
    peer_npq = case.reference.startswith("npq")
    if n == 1:
        if peer_npq:
            return 2.0 if case.function in ("mul", "exp", "log", "slerp") else None
        return 1.0
    if case.name == "rotate, paired":
        return 0.5
    if n == 1_000_000:
        if case.function == "mul" and peer_npq:
            return 3.0
        if case.name == "rotate, one q, n v" or case.function in CONVERSIONS:
            return 1.0
    return None


#: The functions the design's "every conversion at 10^6 at most 1x scipy" covers.
CONVERSIONS = ("to_matrix", "from_matrix", "from_euler", "to_euler", "from_rotvec", "to_rotvec",
               "from_mrp", "to_mrp", "mean", "align_vectors")


CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}


def best_times(calls: list[Callable[[], object]], repeat: int, clock: str = "cpu") -> list[float]:
    """Best per-call time in seconds of each of ``calls``, timed alternately.

    Every repeat times each call in turn, so all of them meet the same machine load and the
    ratios stay meaningful on a busy machine even when the absolute times drift. The ``cpu``
    clock counts the processor time of this process (all its threads, kernel time included),
    so that time given to other processes on a shared machine is not counted; ``wall`` is the
    elapsed time.
    """
    timers = [timeit.Timer(call, timer=CLOCKS[clock]) for call in calls]
    numbers = [max(1, t.autorange()[0] // 5) for t in timers]
    best = [float("inf")] * len(timers)
    for _ in range(repeat):
        for i, (timer, number) in enumerate(zip(timers, numbers)):
            best[i] = min(best[i], timer.timeit(number) / number)
    return best


def floor_call(inputs: tuple[np.ndarray, ...], result: object) -> Callable[[], None]:
    """Return a call that reads every input once, writes a fresh output and reads it once."""
    outputs = result if isinstance(result, tuple) else (result,)
    shapes = [np.shape(o) for o in outputs]
    arrays = [np.ascontiguousarray(x) for x in inputs]

    def floor() -> None:
        for x in arrays:
            np.add.reduce(x, axis=None)
        for shape in shapes:
            out = np.empty(shape)
            out.fill(0.0)
            np.add.reduce(out, axis=None)

    return floor


def unit(rng: np.random.Generator, n: int) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def squeeze(x: np.ndarray, n: int) -> np.ndarray:
    """The single element itself (no batch axis) when n is 1: the single-call case."""
    return x[0] if n == 1 else x


def cases(n: int, rng: np.random.Generator) -> Iterator[Case]:
    """Yield the comparisons at batch size ``n``."""
    big = n == 1_000_000
    single = n == 1
    q = squeeze(rng.normal(size=(n, 4)), n)
    p = squeeze(rng.normal(size=(n, 4)), n)
    v = squeeze(rng.normal(size=(n, 3)), n)
    u, w = squeeze(unit(rng, n), n), squeeze(unit(rng, n), n)
    R = Rotation.from_quat(u, scalar_first=True).as_matrix()
    r = Rotation.from_quat(u, scalar_first=True).as_rotvec()
    axis = squeeze(rng.normal(size=(n, 3)), n)
    angle = squeeze(rng.uniform(-np.pi, np.pi, size=n), n)
    euler = squeeze(rng.uniform(-1.5, 1.5, size=(n, 3)), n)
    t = squeeze(rng.uniform(0, 1, size=n), n)
    small = squeeze(rng.normal(size=(n, 4)) / 4.0, n)  # exp of a modest quaternion stays finite

    if single:
        yield Case("rotate, single", "rotate", lambda: qt.rotate(q, v),
                   lambda: Rotation.from_quat(q, scalar_first=True).apply(v), "scipy", (q, v))
    else:
        yield Case("rotate, paired", "rotate", lambda: qt.rotate(q, v),
                   lambda: Rotation.from_quat(q, scalar_first=True).apply(v), "scipy", (q, v))
        columns = [*q.T, *v.T]
        yield Case("  its formula alone", "rotate", lambda: _rotated(*columns),
                   lambda: Rotation.from_quat(q, scalar_first=True).apply(v),
                   "scipy; 44 numpy operations, no checks", (q, v))
        q1 = q[0]
        yield Case("rotate, one q, n v", "rotate", lambda: qt.rotate(q1, v),
                   lambda: Rotation.from_quat(q1, scalar_first=True).apply(v), "scipy", (q1, v))
        matrix = qt.to_matrix(q1)
        yield Case("  its product alone", "rotate", lambda: matrix @ v.T,
                   lambda: Rotation.from_quat(q1, scalar_first=True).apply(v),
                   "scipy; BLAS R @ v.T, no checks", (v,))
    pq, qq = npq.as_quat_array(p), npq.as_quat_array(q)
    yield Case("mul", "mul", lambda: qt.mul(p, q),
               lambda: npq.as_float_array(npq.as_quat_array(p) * npq.as_quat_array(q)),
               "npq, float arrays", (p, q))
    yield Case("mul", "mul", lambda: qt.mul(p, q), lambda: pq * qq, "npq, quaternion dtype",
               (p, q))
    if not single:  # the floor of one formula in numpy: its 28 operations on cached blocks
        rows = [np.ascontiguousarray(p), np.ascontiguousarray(q)]
        yield Case("  its formula alone", "mul", lambda: _blocks.apply(_hamilton, 4, rows),
                   lambda: npq.as_float_array(npq.as_quat_array(p) * npq.as_quat_array(q)),
                   "npq; _hamilton on blocks, no checks", (p, q))
    yield Case("conj", "conj", lambda: qt.conj(q),
               lambda: npq.as_float_array(npq.as_quat_array(q).conjugate()), "npq", (q,))
    yield Case("inverse", "inverse", lambda: qt.inverse(q),
               lambda: npq.as_float_array(np.reciprocal(npq.as_quat_array(q))), "npq", (q,))
    yield Case("normalize", "normalize", lambda: qt.normalize(q),
               lambda: npq.as_float_array(npq.as_quat_array(q) / np.abs(npq.as_quat_array(q))),
               "npq q / abs(q)", (q,))
    yield Case("norm", "norm", lambda: qt.norm(q), lambda: np.abs(npq.as_quat_array(q)), "npq",
               (q,))
    yield Case("to_matrix", "to_matrix", lambda: qt.to_matrix(q),
               lambda: Rotation.from_quat(q, scalar_first=True).as_matrix(), "scipy", (q,))
    yield Case("from_matrix", "from_matrix", lambda: qt.from_matrix(R),
               lambda: Rotation.from_matrix(R).as_quat(scalar_first=True), "scipy", (R,))
    yield Case("from_axis_angle", "from_axis_angle", lambda: qt.from_axis_angle(axis, angle),
               lambda: Rotation.from_rotvec(
                   axis / np.linalg.norm(axis, axis=-1, keepdims=True) * np.asarray(angle)[..., None]
               ).as_quat(scalar_first=True),
               "scipy rotvec", (axis, angle))
    yield Case("to_axis_angle", "to_axis_angle", lambda: qt.to_axis_angle(q),
               lambda: _scipy_axis_angle(q), "scipy rotvec", (q,))
    yield Case("from_rotvec", "from_rotvec", lambda: qt.from_rotvec(r),
               lambda: Rotation.from_rotvec(r).as_quat(scalar_first=True), "scipy", (r,))
    yield Case("to_rotvec", "to_rotvec", lambda: qt.to_rotvec(q),
               lambda: Rotation.from_quat(q, scalar_first=True).as_rotvec(), "scipy", (q,))
    for seq in ("xyz", "ZYX", "ZXZ"):
        yield Case(f"from_euler {seq}", "from_euler", lambda seq=seq: qt.from_euler(seq, euler),
                   lambda seq=seq: Rotation.from_euler(seq, euler).as_quat(scalar_first=True),
                   "scipy", (euler,))
        yield Case(f"to_euler {seq}", "to_euler", lambda seq=seq: qt.to_euler(u, seq),
                   lambda seq=seq: Rotation.from_quat(u, scalar_first=True).as_euler(seq),
                   "scipy", (u,))
    yield Case("slerp", "slerp", lambda: qt.slerp(u, w, t),
               lambda: _npq_slerp(u, w, t), "npq q0 (q0* q1)^t", (u, w, t))
    if single:  # the reference for one call: numpy-quaternion's slerp_evaluate
        yield Case("slerp", "slerp", lambda: qt.slerp(u, w, t),
                   lambda: npq.as_float_array(npq.slerp_evaluate(npq.as_quat_array(u),
                                                                 npq.as_quat_array(w), t)),
                   "npq slerp_evaluate, float arrays", (u, w, t))
    yield from _reuse_cases(n, rng, q, u, w, v, R, single, big)
    yield Case("exp", "exp", lambda: qt.exp(small),
               lambda: npq.as_float_array(np.exp(npq.as_quat_array(small))), "npq np.exp",
               (small,))
    yield Case("log", "log", lambda: qt.log(q),
               lambda: npq.as_float_array(np.log(npq.as_quat_array(q))), "npq np.log", (q,))
    yield Case("angle_between", "angle_between", lambda: qt.angle_between(u, w),
               lambda: (Rotation.from_quat(u, scalar_first=True).inv()
                        * Rotation.from_quat(w, scalar_first=True)).magnitude(),
               "scipy inv * magnitude", (u, w))


def _reuse_cases(n: int, rng: np.random.Generator, q: np.ndarray, u: np.ndarray, w: np.ndarray,
                 v: np.ndarray, R: np.ndarray, single: bool, big: bool) -> Iterator[Case]:
    """The functions a scipy user reaches for first (issue 18), against their peers."""
    r_u = Rotation.from_quat(u, scalar_first=True)
    mrp = r_u.as_mrp()
    yield Case("identity", "identity", lambda: qt.identity(() if single else n),
               lambda: Rotation.identity(None if single else n).as_quat(scalar_first=True),
               "scipy", ())
    yield Case("random", "random", lambda: qt.random(() if single else n, rng=1),
               lambda: Rotation.random(None if single else n, rng=1).as_quat(scalar_first=True),
               "scipy", ())
    yield Case("to_scalar_last", "to_scalar_last", lambda: qt.to_scalar_last(q),
               lambda: Rotation.from_quat(q, scalar_first=True).as_quat(canonical=False), "scipy",
               (q,))
    yield Case("from_scalar_last", "from_scalar_last", lambda: qt.from_scalar_last(q),
               lambda: Rotation.from_quat(q).as_quat(scalar_first=True, canonical=False), "scipy",
               (q,))
    yield Case("same_rotation", "same_rotation", lambda: qt.same_rotation(u, w),
               lambda: r_u.approx_equal(Rotation.from_quat(w, scalar_first=True)), "scipy", (u, w))
    yield Case("from_mrp", "from_mrp", lambda: qt.from_mrp(mrp),
               lambda: Rotation.from_mrp(mrp).as_quat(scalar_first=True), "scipy", (mrp,))
    yield Case("to_mrp", "to_mrp", lambda: qt.to_mrp(u),
               lambda: Rotation.from_quat(u, scalar_first=True).as_mrp(), "scipy", (u,))
    b = rng.normal(size=v.shape)
    if single:
        yield Case("from_two_vectors", "from_two_vectors", lambda: qt.from_two_vectors(v, b),
                   lambda: Rotation.align_vectors(b[None], v[None])[0].as_quat(scalar_first=True),
                   "scipy align_vectors, one pair", (v, b))
    else:
        yield Case("mean", "mean", lambda: qt.mean(u),
                   lambda: Rotation.from_quat(u, scalar_first=True).mean().as_quat(scalar_first=True),
                   "scipy Rotation.mean", (u,))
        yield Case("align_vectors", "align_vectors", lambda: qt.align_vectors(v, b),
                   lambda: Rotation.align_vectors(b, v)[0].as_quat(scalar_first=True),
                   "scipy align_vectors(b, a)", (v, b))
        yield Case("nearest_rotation", "nearest_rotation", lambda: qt.nearest_rotation(R),
                   lambda: Rotation.from_matrix(R).as_matrix(), "scipy from_matrix as_matrix",
                   (R,))
        yield Case("from_matrix orthonorm.", "from_matrix",
                   lambda: qt.from_matrix(R, orthonormalize=True),
                   lambda: Rotation.from_matrix(R).as_quat(scalar_first=True), "scipy", (R,))
        times = np.cumsum(rng.uniform(0.5, 1.5, size=n))
        t_out = rng.uniform(times[0], times[-1], size=n)
        keys = u
        slerp_scipy = Slerp(times, Rotation.from_quat(keys, scalar_first=True))
        yield Case("piecewise_slerp times", "piecewise_slerp",
                   lambda: qt.piecewise_slerp(keys, t_out, times=times),
                   lambda: slerp_scipy(t_out).as_quat(scalar_first=True), "scipy Slerp",
                   (keys, times, t_out))
        aligned = qt.squad_controls(keys)[0]
        yield Case("squad times", "squad", lambda: qt.squad(keys, t_out, times=times),
                   lambda: npq.as_float_array(npq.squad(npq.as_quat_array(aligned), times, t_out)),
                   "npq squad(R_in, t_in, t_out)", (keys, times, t_out))
        omega = rng.normal(size=(n, 3))
        if big:  # no peer integrates 10^6 samples in one call: the cost of making the steps
            yield Case("integrate rk4", "integrate", lambda: qt.integrate(u[0], omega, 1e-3),
                       lambda: Rotation.from_rotvec(1e-3 * omega).as_quat(scalar_first=True),
                       "scipy from_rotvec of the steps alone (no product)", (omega,))
        else:
            t_in = 1e-3 * np.arange(n)
            yield Case("integrate rk4", "integrate",
                       lambda: qt.integrate(u[0], omega, 1e-3, frame="world"),
                       lambda: npq.integrate_angular_velocity((t_in, omega), 0.0, t_in[-1],
                                                              R0=npq.as_quat_array(u[0])),
                       "npq integrate_angular_velocity (ODE solver)", (omega,))


def _npq_slerp(q0: np.ndarray, q1: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Slerp by numpy-quaternion's power, element-wise in t (it takes no short path)."""
    a = npq.as_quat_array(q0)
    return npq.as_float_array(a * (a.conjugate() * npq.as_quat_array(q1)) ** t)


def _scipy_axis_angle(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rotvec = Rotation.from_quat(q, scalar_first=True).as_rotvec()
    angle = np.linalg.norm(rotvec, axis=-1)
    return rotvec / angle[..., None], angle


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", "--sizes", type=int, nargs="+", default=list(SIZES),
                        help="batch sizes (default: 1 1000 1000000)")
    parser.add_argument("--repeat", type=int, default=7, help="repeats, best taken (default 7)")
    parser.add_argument("--only", nargs="+", default=[""], metavar="WORD",
                        help="run only the cases whose name starts with one of these words")
    parser.add_argument("--clock", choices=sorted(CLOCKS), default="wall",
                        help="wall: elapsed time, as a user feels it (default); cpu: processor "
                             "time of this process, for a shared machine")
    args = parser.parse_args()
    rng = np.random.default_rng(2018)
    print(f"best of {args.repeat} ({args.clock} clock), rotors, reference and floor timed alternately; "
          "ratio = rotors time / reference time, floor ratio = rotors time / floor time")
    header = (f"{'case':22} {'n':>9} {'rotors':>10} {'reference':>10} {'ratio':>6} {'target':>6}"
              f" {'floor':>10} {'/floor':>6}  reference")
    met, missed, skipped = 0, [], set()
    shown = True
    for n in args.sizes:
        print()
        print(header)
        for case in cases(n, rng):
            if not case.name.startswith(" "):  # an indented case goes with the one above it
                shown = case.name.startswith(tuple(args.only))
            if not shown:
                continue
            if not hasattr(qt, case.function):
                if case.function not in skipped:
                    print(f"{case.name:22} {n:>9,}  skipped: rotors.quaternion.{case.function} "
                          "does not exist yet")
                skipped.add(case.function)
                continue
            result = case.ours()
            floor = floor_call(case.inputs, result)
            t_ours, t_ref, t_floor = best_times([case.ours, case.theirs, floor], args.repeat, args.clock)
            ratio = t_ours / t_ref
            verdict = ""
            goal = target(case, n)
            if goal is not None:
                if ratio <= goal:
                    met += 1
                    verdict = " [ok]"
                else:
                    missed.append(f"{case.name} n={n:,}")
                    verdict = " [MISSED]"
            shown_goal = "" if goal is None else f"≤{goal:g}"
            print(f"{case.name:22} {n:>9,} {_ms(t_ours)} {_ms(t_ref)} {ratio:6.2f} {shown_goal:>6}"
                  f" {_ms(t_floor)} {t_ours / t_floor:6.1f}  {case.reference}{verdict}")
    print()
    print(f"{met} of {met + len(missed)} targets met" + (f"; missed: {', '.join(missed)}" if missed else ""))
    if skipped:
        print(f"skipped (not in rotors.quaternion yet): {', '.join(sorted(skipped))}")


def _ms(seconds: float) -> str:
    """Seconds as a right-aligned time in ms or µs, 10 characters wide."""
    if seconds < 1e-3:
        return f"{seconds * 1e6:8.1f}µs"
    return f"{seconds * 1e3:8.2f}ms"


if __name__ == "__main__":
    main()
