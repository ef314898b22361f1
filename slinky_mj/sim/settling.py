"""When a preparation ends: the spring has settled, or its twisted stack has buckled and will not settle.

Settled: the kinetic energy is below `kinetic_ratio` times the stored elastic energy *and* the stored
energy changed by less than that fraction over the last period of the fundamental, at least a period
after the drive stopped (a heavily damped spring can creep with almost no kinetic energy, so the first
test alone ends too early).

Buckled: a stack twisted past its stability limit kinks sideways, as a twisted rod does (Greenhill's
problem): part of the twist goes into the writhe of the kinked axis, and the clamp holds much less than
the straight spring's static torque (the protocol's `buckled`, `protocols.BUCKLED_TORQUE_FRACTION`). The
kinked stack then creeps towards a shorter shape for seconds: a soft mode, which the settling damping
(Kelvin-Voigt, damping ratio w tau / 2, critical for the fundamental) leaves nearly undamped. In the
reproduce plan's 5-turn twist turned by the servo (`--start twist`; from the computed start the 5- and
6-turn stacks stay straight and settle in a period) the stored energy still changed by 0.26 % a period
after the whole 5 s
`max_settle_s`, while the length and the clamp's torque had stopped changing 1.3 s into the settling
(32.1 mm and 0.39 of the static torque, against 32.0 mm and 0.395 at 5 s). So once buckled, the
preparation ends as soon as the kinetic test has held for `BUCKLED_QUIET_PERIODS` periods (the kink's
collapse is over), without waiting for the creep to stop: the run is released from the buckled state.
The protocol's verdict counts from one period after the drive stopped, as the settled test does: the
clamp's own stop is a transient in its torque.
"""

import collections
import dataclasses
import math
from typing import Optional

SETTLED = "settled"
BUCKLED = "buckled"
TIMED_OUT = "max_settle_s"
OUTCOMES = (SETTLED, BUCKLED, TIMED_OUT)

# A buckled stack is released once its kinetic energy has stayed below the settling ratio for this many
# fundamental periods: long enough that the collapse of the kink is over (in the 5-turn twist the
# kinetic energy dipped below the ratio 0.45 s into the settling and rose above it again as the kink
# folded back, for good below it from 0.87 s), short against the creep's seconds.
BUCKLED_QUIET_PERIODS = 1.0


@dataclasses.dataclass
class SettleTest:
    """The settling test of one preparation (module docstring), fed a reading every test interval.

    Attributes:
        kinetic_ratio: settled when kinetic < ratio x stored elastic energy, and the stored energy's change
            over a period is below the same fraction.
        period_s: the fundamental's period (s).
        max_settle_s: the longest wait after the drive (s).
        start_s: when the drive stopped (s, simulated time).
        buckled: whether the protocol has reported the stack buckled, a period or more after the drive
            stopped (it stays so once reported).
        residual: at the latest reading, the larger of the kinetic energy and the stored energy's change
            over the last period, as fractions of the stored energy (inf while nothing is stored; the
            change counts once a period of readings is in, `residual_has_change`): settled needs it below
            `kinetic_ratio`. For the progress; the test itself does not read it.
    """

    kinetic_ratio: float
    period_s: float
    max_settle_s: float
    start_s: float
    buckled: bool = False
    residual: float = math.inf
    _history: collections.deque = dataclasses.field(default_factory=collections.deque)
    _past_j: float = math.inf
    _quiet_since_s: Optional[float] = None

    @property
    def residual_has_change(self) -> bool:
        """Whether `residual` counts the stored energy's change (a period of readings is in)."""
        return math.isfinite(self._past_j)

    def check(self, time_s: float, *, elastic_j: float, kinetic_j: float, buckled: bool) -> Optional[str]:
        """One reading: the outcome (`SETTLED`, `BUCKLED`, `TIMED_OUT`) when the preparation ends here, else
        None. `buckled` is the protocol's verdict on the state now."""
        self._history.append((time_s, elastic_j))
        while self._history and self._history[0][0] < time_s - self.period_s:
            self._past_j = self._history.popleft()[1]
        calm = elastic_j > 0 and kinetic_j < self.kinetic_ratio * elastic_j
        change_j = abs(elastic_j - self._past_j) if math.isfinite(self._past_j) else 0.0
        self.residual = max(kinetic_j, change_j) / elastic_j if elastic_j > 0 else math.inf
        if (calm and time_s - self.start_s >= self.period_s
                and abs(elastic_j - self._past_j) < self.kinetic_ratio * elastic_j):
            return SETTLED
        # Judged from a period after the drive stopped: the clamp stopping is a transient of the servo (the
        # 1-turn twist's clamp held 0.32 of the static torque at the first reading, 1.002 by 20 ms).
        self.buckled = self.buckled or (buckled and time_s - self.start_s >= self.period_s)
        if self.buckled:
            self._quiet_since_s = (time_s if self._quiet_since_s is None else self._quiet_since_s) if calm else None
            if self._quiet_since_s is not None and time_s - self._quiet_since_s >= BUCKLED_QUIET_PERIODS * self.period_s:
                return BUCKLED
        if time_s - self.start_s > self.max_settle_s:
            return TIMED_OUT
        return None
