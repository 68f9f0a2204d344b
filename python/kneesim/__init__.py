"""kneesim from Python: the knee of Shin, Chaudhari & Andriacchi (2007) under landing loads.

    import kneesim
    df, summary = kneesim.simulate(posterior_ratio=0.1, set={"ligaments.ACLa.stiffness_scale": 0.5})
    m = kneesim.model.load(); m["loads"]["posterior_ratio"] = 0.2; kneesim.simulate(model=m)
    bands, report = kneesim.validate()
    df, report = kneesim.sweep("loads.posterior_ratio", [0, 0.1, 0.2, 0.3])
    samples = kneesim.montecarlo({"loads.posterior_ratio": "uniform(0,0.3)"}, samples=100)
    kneesim.vkt.drawer(flexion=25, force=134)

Every error is a `KneesimError` (subclasses `ModelError`, `SimulationError`, `StudyError`)
with the same message as the command line's. The knee runs without the GIL, so Python threads
can run studies side by side. Distributed studies: `kneesim.dask` (needs dask.distributed).
The meshes of the 3D view are found in `$KNEESIM_DATA_DIR`; when it is unset, importing
kneesim sets it to the package's data (`kneesim/data`: the meshes ship in the wheel).
"""
from ._data import use_package_data as _use_package_data
from ._native import KneesimError, ModelError, SimulationError, StudyError
from . import model, vkt
from .landing import simulate
from .sampling import montecarlo
from .studies import sweep, validate

_use_package_data()

__all__ = [
    "KneesimError",
    "ModelError",
    "SimulationError",
    "StudyError",
    "model",
    "vkt",
    "simulate",
    "montecarlo",
    "validate",
    "sweep",
]
