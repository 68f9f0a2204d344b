"""kneesim.simulate(out=DIR) writes the run folder of `kneesim simulate --out`, its 3D view
included: the meshes are found at run time through KNEESIM_DATA_DIR, which importing kneesim
sets to the package's data when it is unset."""
import json
import os
import pathlib
import subprocess
import sys

import pandas as pd
import pytest

import kneesim

ROOT = pathlib.Path(__file__).resolve().parents[2]
T_END = 0.015


def run_python(code, env):
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          timeout=120)


def test_simulate_writes_the_run_folder_with_its_view(tmp_path):
    out = tmp_path / "run"
    df, summary = kneesim.simulate(t_end=T_END, out=out)
    for f in ["timeseries.csv", "summary.json", "solver.json", "model.toml", "poses.csv",
              "kinematics.mot", "forces.sto", "view.html"]:
        assert (out / f).is_file(), f
    # The files hold this run: as many rows as the DataFrame, the same peaks.
    csv = pd.read_csv(out / "timeseries.csv")
    assert len(csv) == len(df)
    assert csv["acl.relative_strain [1]"].tolist() == pytest.approx(df["acl.relative_strain"].tolist(), rel=1e-12, abs=1e-15)
    written = json.loads((out / "summary.json").read_text())
    assert written["peak_acl_relative_strain_pct"] == pytest.approx(summary["peak_acl_relative_strain_pct"], rel=1e-12)
    # The page embeds the meshes (about 1.5 MB).
    assert (out / "view.html").stat().st_size > 500_000


def test_the_data_folder_is_found_at_run_time(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "KNEESIM_DATA_DIR"}
    o = run_python("import os, kneesim; print(os.environ['KNEESIM_DATA_DIR'])", env)
    assert o.returncode == 0, o.stderr
    data = pathlib.Path(o.stdout.strip())
    assert data == ROOT / "python" / "kneesim" / "data"
    assert (data / "lenhart2015" / "lenhart2015-R-tibia-bone.stl").is_file()
    # A variable set by the user wins; one without the meshes leaves the view out with a
    # warning that names it, and the rest of the folder is written.
    empty = tmp_path / "empty"
    empty.mkdir()
    out = tmp_path / "run"
    code = f"import kneesim; kneesim.simulate(t_end={T_END}, out={str(out)!r})"
    o = run_python(code, env | {"KNEESIM_DATA_DIR": str(empty)})
    assert o.returncode == 0, o.stderr
    assert "no view.html written" in o.stderr and str(empty) in o.stderr
    assert (out / "summary.json").is_file() and not (out / "view.html").exists()
