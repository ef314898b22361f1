"""Free response of one damped mode released from rest; shared by the seed and linear models."""

from __future__ import annotations

import numpy as np

__all__ = ["released_mode_response"]


def released_mode_response(time_s, angular_frequency_rad_s, damping_per_s):
    """q(t) for q'' + gamma q' + omega^2 q = 0 with q(0) = 1, q'(0) = 0 (release from rest).

    Under-damped (omega > gamma/2), with omega_d = sqrt(omega^2 - gamma^2/4):
        q = exp(-gamma t/2) (cos(omega_d t) + gamma/(2 omega_d) sin(omega_d t)).
    Critically and over-damped modes use the analytic continuation (cosh/sinh), evaluated in a
    form that neither overflows nor cancels near critical damping.

    Args:
        time_s: times t (s), any shape.
        angular_frequency_rad_s: undamped omega (rad/s), broadcastable against ``time_s``.
        damping_per_s: gamma (1/s) >= 0, broadcastable; the amplitude envelope is exp(-gamma t/2).

    Returns:
        q, the broadcast shape of the three inputs.
    """
    t, omega, gamma = np.broadcast_arrays(
        np.asarray(time_s, dtype=float),
        np.asarray(angular_frequency_rad_s, dtype=float),
        np.asarray(damping_per_s, dtype=float),
    )
    if np.any(gamma < 0):
        raise ValueError("damping_per_s must be >= 0 (gamma is a decay coefficient).")
    half = 0.5 * gamma
    disc = omega**2 - half**2
    under = disc > 0
    omega_d = np.sqrt(np.where(under, disc, 0.0))
    beta = np.sqrt(np.where(under, 0.0, -disc))
    # sin(omega_d t)/omega_d = t sinc(omega_d t / pi) stays finite as omega_d -> 0.
    under_q = np.exp(-half * t) * (np.cos(omega_d * t) + half * t * np.sinc(omega_d * t / np.pi))
    # Over-damped: exp(-gamma t/2)(cosh bt + (gamma/2) sinh(bt)/b), with b <= gamma/2 so every
    # exponent below is <= 0; -expm1(-2bt)/(2b) -> t as b -> 0 (critical damping).
    grow = np.exp((beta - half) * t)
    with np.errstate(invalid="ignore", divide="ignore"):
        sinh_over_b = np.where(beta > 0, -np.expm1(-2.0 * beta * t) / (2.0 * np.where(beta > 0, beta, 1.0)), t)
    cosh_part = 0.5 * (grow + np.exp(-(beta + half) * t))
    over_q = cosh_part + half * grow * sinh_over_b
    return np.where(under, under_q, over_q)
