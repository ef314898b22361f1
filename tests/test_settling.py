"""The settling test (`sim.settling`): settled, buckled and still, or out of time; and the twist's
buckling verdict (`TwistRelease.buckled`) against the straight spring's static torque."""

import collections
import math
import types

import numpy as np
import pytest

import conftest

from slinky_mj.sim import protocols, settling

PERIOD_S = 0.4
INTERVAL_S = 2e-3
RATIO = 1e-4
MAX_SETTLE_S = 5.0


def _reference(readings, *, start_s: float = 0.0):
    """The settling test as it was before buckling was known (a plain transcription): the first reading
    that settles, or that passes `MAX_SETTLE_S`, with its outcome."""
    history, past = collections.deque(), (0.0, math.inf)
    for t, stored, kinetic, _ in readings:
        history.append((t, stored))
        while history and history[0][0] < t - PERIOD_S:
            past = history.popleft()
        if (stored > 0 and kinetic < RATIO * stored and t - start_s >= PERIOD_S
                and abs(stored - past[1]) < RATIO * stored):
            return t, settling.SETTLED
        if t - start_s > MAX_SETTLE_S:
            return t, settling.TIMED_OUT
    return None


def _run(readings, *, start_s: float = 0.0):
    test = settling.SettleTest(kinetic_ratio=RATIO, period_s=PERIOD_S, max_settle_s=MAX_SETTLE_S, start_s=start_s)
    for t, stored, kinetic, buckled in readings:
        outcome = test.check(t, elastic_j=stored, kinetic_j=kinetic, buckled=buckled)
        if outcome is not None:
            return t, outcome
    return None


def _times(duration_s: float):
    return np.arange(1, int(round(duration_s / INTERVAL_S)) + 1) * INTERVAL_S


def test_a_spring_that_does_not_buckle_settles_exactly_as_before():
    """Decaying, creeping and noisy readings, never buckled: the same reading ends the test, with the same
    outcome, as the plain transcription of the old test."""
    rng = np.random.default_rng(0)
    t = _times(6.0)
    cases = [
        (1.0 + np.exp(-t / 0.3), 0.5 * np.exp(-t / 0.05)),             # settles after the period
        (1.0 + 0.01 * np.exp(-t / 3.0), 1e-6 * np.ones_like(t)),       # creeps: out of time
        (1.0 + 1e-3 * rng.standard_normal(t.size), 1e-3 * rng.random(t.size)),  # never calm
    ]
    for stored, kinetic in cases:
        readings = list(zip(t, stored, kinetic, [False] * t.size))
        assert _run(readings) == _reference(readings)
    assert _run(list(zip(t, *cases[0], [False] * t.size)))[1] == settling.SETTLED
    assert _run(list(zip(t, *cases[1], [False] * t.size)))[1] == settling.TIMED_OUT


def test_the_residual_shown_is_the_larger_of_the_kinetic_and_the_periods_change_and_ends_below_the_ratio():
    """What the progress shows (`SettleTest.residual`): the kinetic part alone in the first period, then the
    larger of the two parts; below the ratio at the reading that settles."""
    t = _times(6.0)
    stored, kinetic = 1.0 + np.exp(-t / 0.3), 0.5 * np.exp(-t / 0.05)
    test = settling.SettleTest(kinetic_ratio=RATIO, period_s=PERIOD_S, max_settle_s=MAX_SETTLE_S, start_s=0.0)
    for i, (a, e, k) in enumerate(zip(t, stored, kinetic)):
        outcome = test.check(a, elastic_j=e, kinetic_j=k, buckled=False)
        past = np.flatnonzero(t < a - PERIOD_S)
        assert test.residual_has_change == (past.size > 0)
        change = abs(e - stored[past[-1]]) if past.size else 0.0
        assert test.residual == pytest.approx(max(k, change) / e, rel=1e-12)
        if outcome is not None:
            break
    assert outcome == settling.SETTLED and test.residual < RATIO


def test_a_buckled_stack_is_released_a_period_after_it_is_still():
    """The 5-turn twist's story: buckled at once, the kink collapsing (kinetic energy high) for 0.9 s, then
    still but creeping for seconds (the stored energy's drift never below the ratio)."""
    t = _times(6.0)
    stored = 1.0 + 0.2 * np.exp(-t / 1.0)
    kinetic = np.where(t < 0.9, 1e-3, 1e-6)
    readings = list(zip(t, stored, kinetic, [True] * t.size))
    end_s, outcome = _run(readings)
    assert outcome == settling.BUCKLED
    assert end_s == pytest.approx(0.9 + settling.BUCKLED_QUIET_PERIODS * PERIOD_S, abs=2 * INTERVAL_S)
    # Not buckled, the same readings wait the whole `max_settle_s`.
    assert _run([(a, b, c, False) for a, b, c, _ in readings])[1] == settling.TIMED_OUT


def test_a_buckled_stack_that_keeps_moving_runs_out_of_time_and_one_still_and_settled_settles():
    t = _times(6.0)
    moving = [(a, 1.0, 1e-3 * (2.0 + math.sin(a)), True) for a in t]
    assert _run(moving)[1] == settling.TIMED_OUT
    # Kinetic energy that dips below the ratio only briefly never counts as still.
    flicker = [(a, 1.0 + 0.1 * math.exp(-a), 1e-6 if (a % 0.3) < 0.1 else 1e-3, True) for a in t]
    assert _run(flicker)[1] == settling.TIMED_OUT
    # Buckled, but settled by the first test as well: settled wins (the stored energy has stopped changing).
    still = [(a, 1.0, 1e-8, a > 0.1) for a in t]
    end_s, outcome = _run(still)
    assert outcome == settling.SETTLED and end_s == pytest.approx(PERIOD_S, abs=2 * INTERVAL_S)


def test_a_buckled_verdict_is_kept_once_given_and_not_taken_in_the_first_period():
    t = _times(3.0)
    readings = [(a, 1.0 + 0.1 * math.exp(-a), 1e-6, bool(abs(a - 0.5) < INTERVAL_S / 2)) for a in t]
    assert _run(readings)[1] == settling.BUCKLED
    # The clamp's stop at the end of the drive is a transient of its torque, not a buckle.
    transient = [(a, 1.0 + 0.1 * math.exp(-a), 1e-6, a < 0.05) for a in _times(6.0)]
    assert _run(transient)[1] == settling.TIMED_OUT


def test_twist_buckled_when_the_clamp_holds_less_than_the_fraction_of_the_static_torque():
    slinky = conftest.shared_slinky()
    protocol = protocols.TwistRelease(twist_turns=-2.0)
    built = types.SimpleNamespace(slinky=slinky)
    fixture = {"clamp_dofs": [0, 1]}
    static = slinky.torsion_rate_n_m_per_rad * protocol.twist_rad

    def held(fraction):
        return types.SimpleNamespace(qfrc_actuator=np.array([0.0, fraction * static]))

    assert not protocol.buckled(built, held(1.003), fixture)  # a straight stack holds its static torque
    assert not protocol.buckled(built, held(protocols.BUCKLED_TORQUE_FRACTION + 0.01), fixture)
    assert protocol.buckled(built, held(0.39), fixture)       # the kinked 5-turn stack's
    assert protocol.buckled(built, held(-0.1), fixture)
    assert not protocols.TwistRelease(twist_turns=0.0).buckled(built, held(0.0), fixture)
    assert not protocols.HangDrop().buckled(built, held(0.0), fixture)
