"""The paper's validation study and parameter sweeps (as `kneesim validate` / `kneesim sweep`),
on this machine's cores."""
import json

import pandas as pd

from . import _native
from .model import spec


def validate(model=None, set=None, jobs=0):
    """The validation landing and the posterior-force sweep of Shin 2007 Fig. 8, every
    acceptance band evaluated, as `kneesim validate`.

    Returns `(bands, report)`: one row per band (`id`, the table's columns `quantity`,
    `ours`, `paper exp.`, `paper sim.`, `band`, `result` as printed, `pass` and the measured
    `value`; `bands.attrs["text"]` is the table exactly as the command line prints it) and the
    report as a dict (`validation` run with its summary, `posterior_sweep`, `bands`,
    `bands_passed`, `runs`)."""
    rows, text, report = _native.validate(spec(model, set), int(jobs))
    headers = _native.validation_headers()
    records = [
        {"id": id_, **dict(zip(headers, cells)), "pass": ok, "value": value}
        for id_, cells, ok, value in rows
    ]
    bands = pd.DataFrame.from_records(records, columns=["id", *headers, "pass", "value"])
    bands.attrs["text"] = text
    return bands, json.loads(report)


def sweep_frame(header, rows):
    """Sweep rows as the DataFrame of sweep.csv (NaN where a run did not run)."""
    nan = float("nan")
    records = [
        [value, *(nan if x is None else x for x in values), status]
        for value, values, status in rows
    ]
    return pd.DataFrame.from_records(records, columns=header)


def sweep(param, values, model=None, set=None, jobs=0):
    """One landing per value of `param` (any numeric model key, as `--set` takes) on `jobs`
    threads (0: every core), as `kneesim sweep --param PARAM=V1,V2,...`.

    Returns `(df, report)`: the rows of sweep.csv (the swept key, the summary quantities of
    the validation bands and `peak_acl_force_n`, `status`: "ok", "solver failed: ..." or
    "error: ...") and the report as a dict (every run's summary)."""
    header, rows, report = _native.sweep(
        spec(model, set), str(param), [float(v) for v in values], int(jobs)
    )
    return sweep_frame(header, rows), json.loads(report)
