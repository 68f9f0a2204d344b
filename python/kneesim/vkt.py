"""The virtual knee tests (as `kneesim test ...`): a fixture holds the femur and the flexion
angle, the tibia's other 5 DOF and the patella are free, and static equilibria are solved
along a load ramp, on the intact knee and on one with the `cut` bundles removed.

Each returns `(df, summary)`: the test's CSV as a DataFrame (one row per knee, branch and
load step; the columns of `kneesim test`'s CSV in SI, docs/outputs.md: the ramped load such
as `load.anterior_force`, the kinematics `knee.*` and their change from the unloaded pose
`knee.*_change`, `ligament.<bundle>.force`/`.strain`, contact forces; units in
`df.attrs["units"]`) and its summary.json as a dict (key figures per knee in mm and degrees,
cut/intact comparison, setup).
"""
import json

from . import _native
from .model import spec
from .series import read_csv


def _run(test, a, b, *, posterior=False, model=None, set=None, cut="ACLa,ACLp", only=None,
         quadriceps=20.0, muscles=False, patella=True, compression=0.0, steps=20):
    text, summary = _native.vkt_run(
        spec(model, set), test, float(a), float(b), bool(posterior), str(cut), only,
        float(quadriceps), bool(muscles), bool(patella), float(compression), int(steps),
    )
    return read_csv(text), json.loads(summary)


def drawer(flexion=25.0, force=134.0, posterior=False, **options):
    """Anterior drawer 0 -> `force` N at `flexion` deg (134 N: the clinical KT-1000 load);
    with `posterior=True` also 0 -> -force. Options: model, set, cut ("ACLa,ACLp"), only
    ("intact"/"cut"), quadriceps (N), muscles, patella, compression (N), steps."""
    return _run("drawer", flexion, force, posterior=posterior, **options)


def varus_valgus(flexion=25.0, moment=10.0, **options):
    """Valgus 0 -> +moment and varus 0 -> -moment (N m) at `flexion` deg."""
    return _run("varus-valgus", flexion, moment, **options)


def internal_external(flexion=25.0, torque=5.0, **options):
    """Internal 0 -> +torque and external 0 -> -torque (N m) at `flexion` deg."""
    return _run("internal-external", flexion, torque, **options)


def passive_flexion(start=0.0, end=90.0, compression=20.0, steps=90, patella=False, **options):
    """Flexion from `start` to `end` deg in `steps` steps under `compression` N; without the
    patella by default (as `kneesim test passive-flexion`)."""
    return _run("passive-flexion", start, end, compression=compression, steps=steps,
                patella=patella, **options)
