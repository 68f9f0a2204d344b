"""Tables in kneesim's one output convention (docs/outputs.md): a header cell is
`name [unit]` (SI; no brackets for text and counts). Read into a DataFrame whose columns are
the bare names, the units in `df.attrs["units"]`."""
import io

import pandas as pd


def split_header(cell):
    """`"knee.flexion [rad]"` as `("knee.flexion", "rad")`; `"knee"` as `("knee", "")`."""
    name, sep, rest = cell.partition(" [")
    if sep and rest.endswith("]"):
        return name, rest[:-1]
    return cell, ""


def read_csv(text):
    """The CSV text as a DataFrame with bare column names and `attrs["units"]`."""
    df = pd.read_csv(io.StringIO(text))
    pairs = [split_header(c) for c in df.columns]
    df.columns = [n for n, _ in pairs]
    df.attrs["units"] = dict(pairs)
    return df
