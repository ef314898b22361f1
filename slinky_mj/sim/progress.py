"""What a run shows on stderr while it runs: the preparation's stages and progress, then the release's bar.

Library calls are quiet unless asked (`enabled=False` prints nothing); the CLI asks. Each stage of the
preparation is named by a line as it starts ("preparing: twisting 3 turns at 2 turns/s", "preparing:
settling the hung spring ..."), and its bar shows that stage's simulated time against its length (the
drive's, `Protocol.drive_s`) or its limit (`max_settle_s`), with the settling test's residual against its
threshold (`settling.SettleTest.residual`) after it. A line says how the settling ended; a preparation
read from the cache of prepared springs says so instead. After release the run's own bar counts the
simulated time of the record (`release_bar`).

The run loop reports once per chunk of steps (a settling test, every `simulate.SETTLE_TEST_INTERVAL_S`
of simulated time), never per step, and the bars are drawn at most every 0.1 s of wall time.
"""

import math
import sys
import time
from typing import Optional

from slinky_mj.sim import settling

# The preparation's bar is drawn at most this often (s of wall time), tqdm's own default rate for the release bar.
REDRAW_S = 0.1
_BAR_FORMAT = "{l_bar}{bar}| {n:.2f}/{total:.2f} sim s [{elapsed}<{remaining}{postfix}]"


def release_bar(enabled: bool, total_s: float):
    """The bar of the run after release: simulated seconds of `total_s`."""
    from tqdm import tqdm

    return tqdm(total=round(total_s, 3), unit="sim s", disable=not enabled, bar_format=_BAR_FORMAT, leave=False)


class Preparation:
    """The preparation's stages and its bar (module docstring); does nothing when not `enabled`."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self._bar = None

    def say(self, text: str) -> None:
        """A line "preparing: <text>", above the bar if one is showing."""
        if self.enabled:
            from tqdm import tqdm

            tqdm.write(f"preparing: {text}", file=sys.stderr)

    def stage(self, name: str, *, total_s: float, detail: str = "") -> None:
        """A stage starts: its line (with `detail` in brackets), and a bar over its `total_s` of simulated time."""
        if not self.enabled:
            return
        self.close()
        self.say(f"{name} ({detail})" if detail else name)
        from tqdm import tqdm

        self._bar = tqdm(total=round(total_s, 3), desc=name, unit="sim s", bar_format=_BAR_FORMAT, leave=False)
        self._next_draw_s = -math.inf

    def advance(self, elapsed_s: float, *, test: Optional[settling.SettleTest] = None) -> None:
        """The stage has run `elapsed_s` of simulated time; the settling stage passes its `test`, whose
        residual goes after the bar's times. Drawn every `REDRAW_S` at most, the first reading at once (a
        short stage still shows what it waited for); between draws this costs one clock reading."""
        bar = self._bar
        if bar is None:
            return
        now = time.monotonic()
        if now < self._next_draw_s:
            return
        self._next_draw_s = now + REDRAW_S
        if test is not None:
            bar.set_postfix_str(residual_note(test), refresh=False)
        bar.n = min(elapsed_s, bar.total)
        bar.refresh()

    def close(self) -> None:
        """Takes the bar away (the stage lines stay)."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def residual_note(test: settling.SettleTest) -> str:
    """The settling bar's note, e.g. "residual 3.20e-03 / 1e-04": "kinetic only" until the energy's change
    over a period counts, and "buckled" once the stack has buckled."""
    note = f"residual {test.residual:.2e} / {test.kinetic_ratio:.0e}"
    if not test.residual_has_change:
        note += " (kinetic only, for the first period)"
    return f"buckled, {note}" if test.buckled else note


def settle_detail(test: settling.SettleTest) -> str:
    """What the settling stage waits for."""
    return (f"until the kinetic energy and the stored energy's change over a period are below "
            f"{test.kinetic_ratio:.0e} of the stored energy; at most {test.max_settle_s:g} s simulated")


def settle_outcome(outcome: str, test: settling.SettleTest, settled_s: float, wall_s: float) -> str:
    """The line that ends the settling stage."""
    how = {settling.SETTLED: f"settled after {settled_s:.3g} s simulated",
           settling.BUCKLED: f"buckled, and still after {settled_s:.3g} s simulated",
           settling.TIMED_OUT: f"released at the {test.max_settle_s:g} s limit of settling"}[outcome]
    return f"{how} ({residual_note(test)}; {wall_s:.1f} s in all)"
