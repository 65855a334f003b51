"""Paper 2 Eq. 1, 2 and 4 checked numerically."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomo.motions.cpg import (
    PhaseOscillators,
    eq4_update,
    oscillator_output,
    rectified_lift,
)


def _pair(k: float, phi: float, omega: tuple[float, float], e0: float) -> PhaseOscillators:
    return PhaseOscillators(
        omega_rad_s=np.array(omega),
        coupling_per_s=np.array([[0.0, k], [k, 0.0]]),
        bias_rad=np.array([[0.0, phi], [-phi, 0.0]]),  # phi_ij = psi_j - psi_i
        phases_rad=np.array([0.3, 0.3 + phi + e0]),
    )


def test_eq1_derivative_is_the_formula() -> None:
    net = _pair(k=1.5, phi=0.7, omega=(2.0, 3.0), e0=0.4)
    theta = np.array([0.2, 1.9])
    expected = [2.0 + 1.5 * math.sin(1.9 - 0.2 - 0.7), 3.0 + 1.5 * math.sin(0.2 - 1.9 + 0.7)]
    assert np.allclose(net.derivative(theta), expected)


def test_two_coupled_oscillators_converge_to_the_bias_at_the_predicted_rate() -> None:
    # e = theta_2 - theta_1 - phi obeys de/dt = -2K sin(e): tan(e/2) = tan(e0/2) exp(-2Kt).
    k, phi, e0, dt = 2.0, 1.1, 2.5, 0.008
    net = _pair(k=k, phi=phi, omega=(10.0, 10.0), e0=e0)
    for tick in range(1, 251):
        net.step(dt)
        t = tick * dt
        e = net.phases[1] - net.phases[0] - phi
        predicted = 2.0 * math.atan(math.tan(e0 / 2.0) * math.exp(-2.0 * k * t))
        assert e == pytest.approx(predicted, abs=1e-7)
    assert abs(e) < 0.001 * e0  # 2 s at rate 2K = 4/s: 2 atan(tan(1.25) e^-8) = 0.002


def test_frequency_mismatch_locks_at_the_classical_offset() -> None:
    # With omega_2 - omega_1 = d the locked error satisfies 2K sin(e) = d.
    k, d = 3.0, 1.2
    net = _pair(k=k, phi=0.4, omega=(8.0, 8.0 + d), e0=0.0)
    for _ in range(2000):
        net.step(0.008)
    e = net.phases[1] - net.phases[0] - 0.4
    assert e == pytest.approx(math.asin(d / (2.0 * k)), abs=1e-9)


def test_uncoupled_oscillators_advance_at_omega() -> None:
    net = _pair(k=0.0, phi=0.0, omega=(5.0, 7.0), e0=0.0)
    start = net.phases.copy()
    for _ in range(100):
        net.step(0.01)
    assert np.allclose(net.phases - start, [5.0, 7.0], atol=1e-12)


def test_eq2_output() -> None:
    assert oscillator_output(0.02, math.pi / 2.0, 0.005) == pytest.approx(0.025)
    assert oscillator_output(0.02, -math.pi / 6.0) == pytest.approx(-0.01)
    assert oscillator_output(3.0, 0.0, 1.0) == 1.0


def test_lift_is_zero_in_double_support_and_peaks_at_mid_swing() -> None:
    dsp = 0.1
    threshold_phase = math.asin(math.sin(math.pi * dsp / 2.0))
    assert rectified_lift(threshold_phase, 0.04, dsp) == pytest.approx(0.0, abs=1e-12)
    assert rectified_lift(-1.0, 0.04, dsp) == 0.0
    assert rectified_lift(math.pi / 2.0, 0.04, dsp) == pytest.approx(0.04)
    # Foot is down for exactly the DSP fraction of the cycle (two halves of dsp/2 each side).
    phases = np.linspace(0.0, 2.0 * math.pi, 200001)
    down = np.array([rectified_lift(p, 0.04, dsp) == 0.0 for p in phases])
    assert down.mean() == pytest.approx(0.5 + dsp / 2.0, abs=1e-4)


@pytest.mark.parametrize(
    ("start", "command", "expected"),
    [
        (0.0, 1.0, [0.25, 0.5, 0.75, 1.0, 1.0]),  # accelerate: min(u + alpha, x_max)
        (1.0, -1.0, [0.75, 0.5, 0.25, 0.0, -0.25, -0.5, -0.75, -1.0, -1.0]),  # decelerate
        (1.0, 0.0, [0.5, 0.25, 0.125, 0.0625]),  # otherwise: u (1 - beta)
        (-0.8, 0.0, [-0.4, -0.2, -0.1]),
        (0.0, 0.6, [0.25, 0.5, 0.6, 0.6]),  # intermediate command caps the acceleration
        (0.9, 0.3, [0.65, 0.4, 0.3, 0.3]),
    ],
)
def test_eq4_sequences(start: float, command: float, expected: list[float]) -> None:
    u, sequence = start, []
    for _ in expected:
        u = eq4_update(u, command, alpha=0.25, beta=0.5)
        sequence.append(u)
    assert sequence == pytest.approx(expected)
