"""The shared damped-mode response against a direct ODE solution, in all three damping regimes."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from slinky_mj.analysis.continuum._modal import released_mode_response

ODE_ATOL = 1e-9
"""solve_ivp (DOP853) at rtol = atol = 1e-12 is accurate to ~1e-11 on these unit-amplitude decays."""


@pytest.mark.parametrize("gamma", [0.0, 0.3, 3.9999, 4.0, 4.0001, 9.0])
def test_matches_ode_under_critical_and_over_damped(gamma):
    omega = 2.0  # critical damping at gamma = 4
    t = np.linspace(0, 6, 61)
    ode = solve_ivp(
        lambda _, q: [q[1], -gamma * q[1] - omega**2 * q[0]], (0, 6), [1.0, 0.0], t_eval=t, method="DOP853",
        rtol=1e-12, atol=1e-12,
    )
    assert_allclose(released_mode_response(t, omega, gamma), ode.y[0], atol=ODE_ATOL)


def test_broadcasts_and_stays_finite_for_strong_damping():
    t = np.linspace(0, 100, 5)[:, None]
    q = released_mode_response(t, np.array([1.0, 2.0]), np.array([1e3, 1e-3]))
    assert q.shape == (5, 2)
    assert np.all(np.isfinite(q))
    with pytest.raises(ValueError, match="damping"):
        released_mode_response(t, 1.0, -1.0)
