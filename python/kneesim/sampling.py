"""The Monte Carlo / sensitivity study on this machine's cores."""
import pandas as pd

from . import _native
from .model import spec


def vary_list(vary):
    """`{key: "uniform(a,b)"}` as the native `[(key, dist)]`."""
    if not isinstance(vary, dict) or not vary:
        raise TypeError('vary must be a non-empty dict {key: "uniform(a,b)" | "normal(mean,sd)" | "lognormal(mean,sd)"}')
    return [(str(k), str(d)) for k, d in vary.items()]


def design(pairs, samples, seed, lhs):
    """A study design as the native side takes it."""
    return (pairs, int(samples), int(seed), bool(lhs))


def frame(keys, rows, rho=None):
    """The samples as a DataFrame, the columns of samples.csv; Spearman's rho of each key
    with the peak ACL strain in `df.attrs["rank_correlation"]`."""
    names = _native.peak_names()
    records = []
    for index, inputs, peaks, error in sorted(rows, key=lambda r: r[0]):
        rec = {"sample": index}
        rec.update(zip(keys, inputs))
        rec.update(zip(names, peaks if peaks is not None else [float("nan")] * len(names)))
        rec["status"] = "ok" if error is None else "failed"
        rec["error"] = error or ""
        records.append(rec)
    df = pd.DataFrame.from_records(records, columns=["sample", *keys, *names, "status", "error"])
    if rho is None:
        rho = _native.rank_correlations(keys, rows)
    df.attrs["rank_correlation"] = dict(zip(keys, rho))
    return df


def montecarlo(vary, samples=100, seed=0, lhs=False, model=None, set=None, jobs=0):
    """Draws `samples` values of each key of `vary` ({key: "uniform(low,high)",
    "normal(mean,sd)" or "lognormal(mean,sd)"}: mean and sd of the value itself) from `seed`
    (Latin hypercube with `lhs=True`), runs each on `jobs` threads (0: every core) and
    returns one row per sample: inputs, peaks, `status` ("ok"/"failed") and `error`. A
    failed sample is a row, never dropped. As `kneesim montecarlo`, sample for sample."""
    pairs = vary_list(vary)
    keys = [k for k, _ in pairs]
    rows, rho = _native.montecarlo_run(
        spec(model, set), design(pairs, samples, seed, lhs), int(jobs)
    )
    return frame(keys, rows, rho)
