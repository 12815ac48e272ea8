"""integrate: orientations from sampled angular velocity, each scheme's order of convergence on
a motion with a closed form, and the world frame against numpy-quaternion's
integrate_angular_velocity."""

from __future__ import annotations

import numpy as np
import pytest

from rotors import quaternion as qt

# The closed-form motion q(t) = exp(a t / 2) exp(b t / 2): a turn about b carried by a turn
# about a, whose rate axis itself turns (coning). Its body rate is B* a B + b, its world rate
# a + A b A*, with A = exp(a t / 2), B = exp(b t / 2).
A_RATE = np.array([0.3, -0.2, 1.1])
B_RATE = np.array([1.8, 1.0, -0.8])
T = 2.0
METHODS = ("exponential", "trapezoid", "coning", "rk4")


def exact(t: np.ndarray) -> np.ndarray:
    return qt.mul(qt.from_rotvec(np.multiply.outer(t, A_RATE)),
                  qt.from_rotvec(np.multiply.outer(t, B_RATE)))


def rates(t: np.ndarray, frame: str) -> np.ndarray:
    if frame == "body":
        return qt.rotate(qt.from_rotvec(np.multiply.outer(-t, B_RATE)), A_RATE) + B_RATE
    return A_RATE + qt.rotate(qt.from_rotvec(np.multiply.outer(t, A_RATE)), B_RATE)


def final_error(method: str, frame: str, steps: int) -> float:
    t = np.linspace(0.0, T, steps + 1)
    q = qt.integrate(qt.identity(), rates(t, frame), T / steps, frame=frame, method=method)
    return float(qt.angle_between(q[-1], exact(T)))


@pytest.mark.parametrize("frame", ["body", "world"])
@pytest.mark.parametrize("method, order", [("exponential", 1), ("trapezoid", 2), ("coning", 2),
                                           ("rk4", 4)])
def test_each_scheme_converges_at_its_order(method, order, frame):
    errors = np.array([final_error(method, frame, n) for n in (32, 64, 128, 256)])
    measured = np.log2(errors[:-1] / errors[1:])
    np.testing.assert_allclose(measured, order, atol=0.15)


@pytest.mark.parametrize("frame", ["body", "world"])
def test_the_coning_term_has_the_right_sign(frame):
    # With the commutator's sign right the error halves on this coning motion; with the
    # wrong sign it would grow by half instead.
    trapezoid = final_error("trapezoid", frame, 64)
    coning = final_error("coning", frame, 64)
    assert coning < 0.6 * trapezoid


def test_the_coning_term_is_exact_for_a_rate_linear_in_time():
    # Bortz's series to the commutator term, for w = c + d t over one short step h: the
    # error of the coning step is O(h^5) (the next terms), of the trapezoid O(h^3).
    c, d = np.array([0.2, 0.1, 0.9]), np.array([1.0, -0.5, 0.3])
    fine = np.linspace(0.0, 0.5, 2049)  # the reference: rk4 at steps of 1/4096
    reference = qt.integrate(qt.identity(), c + np.multiply.outer(fine, d), 0.5 / 2048)
    errors = {}
    for method in ("trapezoid", "coning"):
        errs = []
        for k in (512, 256):  # one step of h = 1/8, then of 1/16
            h = k * 0.5 / 2048
            q = qt.integrate(qt.identity(), c + np.multiply.outer([0.0, h], d), h, method=method)
            errs.append(float(qt.angle_between(q[-1], reference[k])))
        errors[method] = np.log2(errs[0] / errs[1])
    assert abs(errors["trapezoid"] - 3.0) < 0.2
    assert errors["coning"] > 4.7


def test_world_frame_agrees_with_numpy_quaternion():
    quaternion = pytest.importorskip("quaternion")
    t = np.linspace(0.0, T, 401)
    omega = rates(t, "world")
    q0 = qt.normalize([0.9, 0.1, -0.3, 0.2])
    _, theirs = quaternion.integrate_angular_velocity((t, omega), 0.0, T,
                                                      R0=quaternion.quaternion(*q0))
    theirs = quaternion.as_float_array(theirs)
    ours = qt.integrate(q0, omega, t[1] - t[0], frame="world")
    assert np.max(qt.angle_between(ours, theirs)) < 1e-8
    # and both agree with the closed form, moved to start at q0 (world rates: q(t) q0)
    truth = qt.mul(exact(t), q0)
    assert np.max(qt.angle_between(ours, truth)) < 1e-9
    assert np.max(qt.angle_between(theirs, truth)) < 1e-8


def test_a_start_other_than_the_identity_multiplies_on_its_side():
    # body rates do not change under q -> q0 q, world rates under q -> q q0
    t = np.linspace(0.0, T, 101)
    q0 = qt.normalize([0.5, -0.5, 0.1, 0.7])
    for method in METHODS:
        body = qt.integrate(q0, rates(t, "body"), t[1], frame="body", method=method)
        from_one = qt.integrate(qt.identity(), rates(t, "body"), t[1], frame="body", method=method)
        assert np.max(qt.angle_between(body, qt.mul(q0, from_one))) < 1e-14
        world = qt.integrate(q0, rates(t, "world"), t[1], frame="world", method=method)
        from_one = qt.integrate(qt.identity(), rates(t, "world"), t[1], frame="world",
                                method=method)
        assert np.max(qt.angle_between(world, qt.mul(from_one, q0))) < 1e-14


def test_exponential_steps_invert_body_rates():
    q = qt.random(50, rng=4)
    # successive samples a small turn apart, so that each step is the short way
    q = qt.mul(q[0], qt.from_rotvec(np.cumsum(0.1 * qt.to_rotvec(q), axis=0)))
    w = qt.body_rates(q, 0.01)
    again = qt.integrate(q[0], np.vstack([w, np.zeros(3)]), 0.01, method="exponential")
    assert np.max(up_to_sign_error(again, q)) < 1e-13


def up_to_sign_error(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def test_constant_rate_is_exact_but_in_rk4_and_shapes_broadcast():
    omega = np.tile([[0.0, 0.0, 2.0], [1.0, 0.0, 0.0]], (9, 1, 1))  # 9 samples, 2 motions
    q0 = qt.identity((3, 1))  # broadcast: 3 x 2 motions
    for method in METHODS:
        for frame in ("body", "world"):
            q = qt.integrate(q0, omega, 0.125, frame=frame, method=method)
            assert q.shape == (9, 3, 2, 4)
            expected = qt.from_rotvec(np.arange(9)[:, None, None, None] * 0.125 * omega[:, None])
            # exact but for rk4, whose step is exp's Taylor polynomial to h^4, normalised
            tol = 1e-5 if method == "rk4" else 1e-14
            assert np.max(qt.angle_between(q, expected)) < tol
    one = qt.integrate([2.0, 0.0, 0.0, 0.0], [[0.0, 0.0, 1.0]], 0.1)
    np.testing.assert_array_equal(one, [[1.0, 0.0, 0.0, 0.0]])


def textbook_rk4(q0, rate, h, steps, frame):
    """The classical Runge-Kutta method on q' = M(w(t)) q / 2 in 4x4 matrix form (M the matrix
    of q -> q [0, w] in the body frame, of q -> [0, w] q in the world frame), each step
    normalised: the reference for integrate's "rk4", written without quaternion products."""
    def matrix(w):
        x, y, z = w
        if frame == "body":
            return np.array([[0, -x, -y, -z], [x, 0, z, -y], [y, -z, 0, x], [z, y, -x, 0]])
        return np.array([[0, -x, -y, -z], [x, 0, -z, y], [y, z, 0, -x], [z, -y, x, 0]])

    def f(t, q):
        return 0.5 * matrix(rate(t)) @ q

    out = [np.asarray(q0, dtype=float)]
    for k in range(steps):
        t, q = k * h, out[-1]
        k1 = f(t, q)
        k2 = f(t + h / 2, q + h / 2 * k1)
        k3 = f(t + h / 2, q + h / 2 * k2)
        k4 = f(t + h, q + h * k3)
        new = q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(new / np.linalg.norm(new))
    return np.array(out)


@pytest.mark.parametrize("frame", ["body", "world"])
@pytest.mark.parametrize("samples, degree", [(2, 1), (3, 1), (4, 3), (5, 3), (12, 3)])
def test_rk4_is_the_classical_runge_kutta_step(samples, degree, frame):
    # The rate at the middle of a step comes from the samples: the cubic through four of
    # them (exact for a cubic rate), or the mean of the step's ends with fewer than four
    # samples (exact for a linear rate); with those rates the step is the textbook one.
    coefficients = np.array([[0.4, -1.0, 0.7], [1.2, 0.5, -0.3], [-0.6, 0.8, 0.2],
                             [0.3, -0.4, 0.5]])[: degree + 1]

    def rate(t):
        return sum(c * t**i for i, c in enumerate(coefficients))

    h = 0.3
    q0 = qt.from_rotvec([0.2, -0.1, 0.4])
    omega = np.array([rate(k * h) for k in range(samples)])
    ours = qt.integrate(q0, omega, h, frame=frame, method="rk4")
    expected = textbook_rk4(q0, rate, h, samples - 1, frame)
    np.testing.assert_allclose(ours, expected, rtol=0, atol=2e-15)


def test_rk4_takes_a_huge_rate_with_a_tiny_step():
    # The turn of a step, omega * dt, is what matters: 1e308 rad/s for 1e-307 s is a turn of
    # 10 rad per step, as 1 rad/s for 10 s (its intermediate products once overflowed)
    axis = np.array([0.6, 0.0, 0.8])
    huge = qt.integrate(qt.identity(), np.tile(1e308 * axis, (4, 1)), 1e-307)
    plain = qt.integrate(qt.identity(), np.tile(axis, (4, 1)), 10.0)
    np.testing.assert_allclose(huge, plain, rtol=0, atol=1e-14)


def test_rk4_with_few_samples_and_a_long_run_stays_unit():
    t = np.linspace(0.0, 1.0, 3)
    q = qt.integrate(qt.identity(), rates(t, "body"), 0.5)
    assert q.shape == (3, 4)
    long = qt.integrate(qt.identity(), rates(np.linspace(0.0, 200.0, 20001), "body"), 0.01)
    np.testing.assert_allclose(np.linalg.norm(long, axis=-1), 1.0, rtol=0, atol=4e-16)
    assert float(qt.angle_between(long[-1], exact(200.0))) < 2e-6  # truncation, ~ 200 h^4


def test_integrate_never_modifies_its_inputs():
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    omega = rates(np.linspace(0.0, 1.0, 11), "world")
    before = q0.copy(), omega.copy()
    for frame in ("body", "world"):
        qt.integrate(q0, omega, 0.1, frame=frame)
    np.testing.assert_array_equal(q0, before[0])
    np.testing.assert_array_equal(omega, before[1])


@pytest.mark.parametrize("kwargs, message", [
    ({"q0": [0.0, 0.0, 0.0, 0.0]}, r"^q0 is the zero quaternion"),
    ({"q0": [[1.0, 0, 0, 0], [0.0, 0, 0, 0]]}, r"^q0\[1\] is the zero quaternion"),
    ({"q0": [1.0, 0.0, 0.0]}, r"^q0 must have shape \(\.\.\., 4\)"),
    ({"omega": [0.0, 0.0, 1.0]}, r"^omega must have shape \(n, \.\.\., 3\) with n >= 1"),
    ({"omega": np.zeros((0, 3))}, r"^omega must have shape \(n, \.\.\., 3\)"),
    ({"omega": [[0.0, np.nan, 1.0]]}, r"^omega contains NaN or infinity( \(first at .+\))?$"),
    ({"omega": np.zeros((4, 2, 3)), "q0": qt.identity(3)}, r"^the leading shapes of q0 and omega"),
    ({"dt": 0.0}, r"^dt must be one positive number, got 0\.0$"),
    ({"dt": [0.1, 0.1]}, r"^dt must be one positive number"),
    ({"dt": np.inf}, r"^dt contains NaN or infinity( \(first at .+\))?$"),
    ({"frame": "inertial"}, r"^frame must be 'body' or 'world', got 'inertial'$"),
    ({"method": "euler"},
     r"^method must be one of 'exponential', 'trapezoid', 'coning', 'rk4', got 'euler'$"),
])
def test_integrate_refuses_bad_input(kwargs, message):
    args = {"q0": qt.identity(), "omega": np.zeros((4, 3)), "dt": 0.1} | kwargs
    with pytest.raises(ValueError, match=message):
        qt.integrate(**args)


@pytest.mark.parametrize("method, omega, dt", [
    *[(m, 1e200, 1e200) for m in ("exponential", "trapezoid", "coning", "rk4")],
    *[(m, 1e308, 1.0) for m in ("trapezoid", "coning", "rk4")],  # the sum of two rates
    ("rk4", 1.0, 1.7e308),  # the fourth power of the turn
    ("rk4", 1e308, 10.0),  # turns beyond float64 in the cubic for the middle rates
])
def test_a_step_beyond_float64_is_refused_by_name(method, omega, dt):
    # Once an overflow RuntimeWarning, then "q contains NaN or infinity" (no argument of
    # integrate is called q) or "the product overflows float64".
    rates = np.tile([omega, 0.0, 0.0], (5, 1))
    with pytest.raises(ValueError, match=r"^a step of omega \* dt overflows float64$"):
        qt.integrate([1.0, 0.0, 0.0, 0.0], rates, dt, method=method)
