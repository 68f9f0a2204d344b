"""One drop-landing run."""
import json
import os

import pandas as pd

from . import _native
from .model import spec

# Named options and the model keys they set (as the command line's `simulate` flags).
_NAMED = {
    "posterior_ratio": "loads.posterior_ratio",
    "valgus_moment": "loads.valgus_moment_nm",
    "internal_moment": "loads.internal_moment_nm",
    "t_end": "solver.t_end_s",
}


def overrides(set=None, **named):
    """The `set` dict with the named options (`posterior_ratio=...`) in front of it."""
    out = {_NAMED[k]: v for k, v in named.items() if v is not None}
    out.update(set or {})
    return out


def simulate(
    model=None,
    set=None,
    posterior_ratio=None,
    valgus_moment=None,
    internal_moment=None,
    t_end=None,
    out=None,
):
    """One landing run of `model` (None: the built-in model; a path; or a model dict).

    `set={key: value}` sets any numeric model key (as `kneesim simulate --set`); the named
    options set `loads.posterior_ratio`, `loads.valgus_moment_nm` (N m),
    `loads.internal_moment_nm` (N m) and `solver.t_end_s` (s, including the 10 ms before
    impact). With `out` (a folder), also writes the run's folder as `kneesim simulate --out`:
    timeseries.csv, summary.json, solver.json, model.toml, poses.csv, the OpenSim files, the
    figures and the 3D view view.html (docs/outputs.md). Returns `(df, summary)`: one row per output sample, the columns `time` and
    `time_since_impact` (s) and every output channel in SI (`df.attrs["units"]`,
    `df.attrs["descriptions"]`); and the summary.json values as a dict (times in ms from
    impact start).
    """
    ov = overrides(
        set,
        posterior_ratio=posterior_ratio,
        valgus_moment=valgus_moment,
        internal_moment=internal_moment,
        t_end=t_end,
    )
    time, columns, impact_start, summary = _native.simulate(
        spec(model, ov), None if out is None else os.fspath(out)
    )
    table = _native.channel_table()
    data = {"time": time, "time_since_impact": [t - impact_start for t in time]}
    data.update({name: col for (name, _, _), col in zip(table, columns)})
    df = pd.DataFrame(data)
    df.attrs["units"] = {"time": "s", "time_since_impact": "s"} | {n: u for n, u, _ in table}
    df.attrs["descriptions"] = {n: d for n, _, d in table}
    return df, json.loads(summary)
