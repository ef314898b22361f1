"""Reusing finished recordings (`--resume`): a long plan that was stopped, or whose analysis changed, goes on
from the runs it already has instead of simulating them again.

Only twist-and-release runs are reused (the other protocols' summaries need the built model). A
recording is reused only when it is the run that would be made now:

* `run.h5` is complete and not truncated (an interrupted run is simulated again);
* it was made with the installed MuJoCo (`mujoco_version`);
* its parameter record (`params_json`: the slinky, the model options with the contact's closing speed
  resolved by the protocol, and the protocol) equals that of the run asked for. A protocol field or a model
  option the recording predates counts as its default, which gives the run it made (a record made before
  `stop_margin_s` ran its whole duration, as `stop_margin_s=None` does; one made before `loss_model` had the
  Kelvin-Voigt hinge damping that is its default). So a record that ended when its
  top stopped is reused by a plan that asks the same margin and longest duration, and not by one that asks
  a fixed record (or another margin), whose frames would go on.

Anything else is simulated again, so a resumed plan gives what a fresh one would, at the same code. The
analysis is never reused: the summary's measured quantities are read again from the frames with the
current definitions (`refreshed_summary`), and every report is rewritten.
"""

import dataclasses
import json
import pathlib
from typing import Optional

import mujoco

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import recording, simulate


@dataclasses.dataclass(frozen=True)
class Recorded:
    """A reused run: its frames (`recording.FRAME_FIELDS` names) and its refreshed summary, shaped like the
    `simulate.RunResult` fields that the measures read."""

    frames: dict
    summary: dict


def _plain(value) -> object:
    return json.loads(json.dumps(value, default=str))


def expected_params(slinky: Slinky, options: ModelOptions, protocol: simulate.Protocol) -> dict:
    """The parameter record a run of these would carry (`simulate.params_dict`), as plain JSON data."""
    resolved = simulate.options_for(protocol, options, slinky)
    return _plain({"slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(resolved),
                   "protocol": {"name": protocol.name, **dataclasses.asdict(protocol)}})


def recorded(run_dir, slinky: Slinky, options: ModelOptions, protocol: simulate.Protocol) -> Optional[recording.Run]:
    """The recording in `run_dir` if it is the run these parameters would make now (module docstring), else None."""
    path = pathlib.Path(run_dir)
    if not isinstance(protocol, simulate.TwistRelease) or not (path / recording.RUN_FILE).exists():
        return None
    try:
        run = recording.Run(path)
    except SlinkyInputError:
        return None
    attrs = run.attrs
    if not attrs.get("complete") or attrs.get("truncated") or attrs.get("mujoco_version") != mujoco.__version__:
        return None
    return run if _with_defaults(_plain(run.params), protocol) == expected_params(slinky, options, protocol) else None


def _with_defaults(params: dict, protocol: simulate.Protocol) -> dict:
    """`params` with the protocol fields and model options it lacks (a recording older than them) set to their
    defaults."""
    for key, fields in (("protocol", dataclasses.fields(protocol)), ("options", dataclasses.fields(ModelOptions))):
        recorded = params.get(key)
        if not isinstance(recorded, dict):
            continue
        defaults = {f.name: f.default for f in fields if f.default is not dataclasses.MISSING}
        missing = {k: v for k, v in defaults.items() if k not in recorded}
        if missing:
            params = {**params, key: {**recorded, **_plain(missing)}}
    return params


def refreshed_summary(run: recording.Run, protocol: simulate.Protocol) -> dict:
    """The run's summary with the protocol's measured quantities (`observables`) read again from its frames."""
    after = run.released
    return {**run.summary, **protocol.observables(None, run, after)}


def reuse(run_dir, slinky: Slinky, options: ModelOptions, protocol: simulate.Protocol) -> Optional[Recorded]:
    """`Recorded` for a reusable recording in `run_dir` (summary refreshed, and rewritten), else None."""
    run = recorded(run_dir, slinky, options, protocol)
    if run is None:
        return None
    summary = refreshed_summary(run, protocol)
    recording.write_summary(pathlib.Path(run_dir), summary)
    return Recorded(frames=run.arrays, summary=summary)
