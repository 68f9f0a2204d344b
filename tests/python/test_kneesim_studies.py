"""kneesim.validate and kneesim.sweep: the library's study reports as DataFrames and dicts,
the same runs as kneesim.simulate, errors as StudyError with the command line's words."""
import subprocess

import pytest

import kneesim
from conftest import kneesim_exe

# 10 ms at rest and 35 ms of impact: past the ACL strain peak (27.5 ms after impact start).
SHORT = {"solver.t_end_s": 0.045}


@pytest.fixture(scope="module")
def validation():
    return kneesim.validate()


def test_validate_gives_the_band_table_and_the_report(validation):
    bands, report = validation
    assert len(bands) == report["bands_total"] == 11
    assert list(bands.columns[1:7]) == ["quantity", "ours", "paper exp.", "paper sim.", "band", "result"]
    assert (bands["result"] == bands["pass"].map({True: "pass", False: "FAIL"})).all()
    passed = int(bands["pass"].sum())
    assert report["bands_passed"] == passed
    assert bands.attrs["text"].endswith(f"{passed} of 11 bands pass\n")
    # The validation run is the plain landing: the same numbers as kneesim.simulate.
    _, summary = kneesim.simulate()
    run = report["validation"]["summary"]
    for key in ("peak_acl_relative_strain_pct", "peak_quadriceps_force_n", "flexion_increase_deg"):
        assert run[key] == summary[key], key
        assert bands.set_index("id").loc[key, "value"] == summary[key]
    # The band's verdict is its range applied to the value (peak impact: the 1294 N input ± 1 %).
    impact = bands.set_index("id").loc["peak_impact_force_n"]
    assert impact["pass"] == (abs(impact["value"] - 1294.0) <= 12.94)
    assert all(r["status"] == "ok" for r in report["runs"])


def test_validate_sweeps_the_posterior_ratios_of_fig_8(validation):
    _, report = validation
    sweep = report["posterior_sweep"]
    assert [p["ratio"] for p in sweep] == [0.0, 0.05, 0.1, 0.15, 0.2, 0.3]
    peaks = [p["peak_acl_relative_strain_pct"] for p in sweep]
    # The posterior force protects the ACL: the peak strain at r = 0.3 is a fraction of r = 0's.
    assert peaks[0] > 1.0 and peaks[-1] < 0.5 * peaks[0]
    ratio = next(b for b in report["bands"] if b["id"] == "posterior_sweep_peak_ratio")
    assert ratio["value"] == pytest.approx(peaks[-1] / peaks[0], rel=1e-12)


def test_sweep_runs_one_landing_per_value():
    values = [0.0, 0.05, 0.1]
    df, report = kneesim.sweep("loads.posterior_ratio", values, set=SHORT)
    assert list(df["loads.posterior_ratio"]) == values
    assert list(df.columns[-2:]) == ["peak_acl_force_n", "status"]
    assert (df["status"] == "ok").all()
    assert df["peak_acl_relative_strain_pct"].is_monotonic_decreasing
    assert df["peak_acl_relative_strain_pct"].iloc[0] > df["peak_acl_relative_strain_pct"].iloc[2] + 0.5
    _, one = kneesim.simulate(posterior_ratio=0.05, set=SHORT)
    assert df["peak_acl_relative_strain_pct"].iloc[1] == one["peak_acl_relative_strain_pct"]
    assert [r["label"] for r in report["runs"]] == [
        "loads.posterior_ratio=0", "loads.posterior_ratio=0.05", "loads.posterior_ratio=0.1"]
    assert report["runs"][1]["summary"]["posterior_ratio"] == 0.05


def test_sweep_and_validate_errors_are_study_errors():
    key = "ligaments.ACLa.stiffness_n_per_mm"
    with pytest.raises(kneesim.StudyError, match=rf"sweep: {key} = -5 on <built-in"):
        kneesim.sweep(key, [100.0, -5.0])
    with pytest.raises(kneesim.StudyError, match="sweep of loads.posterior_ratio: no values"):
        kneesim.sweep("loads.posterior_ratio", [])
    with pytest.raises(kneesim.ModelError, match="no key `stifness`"):
        kneesim.validate(set={"ligaments.ACLa.stifness": 1.0})


@pytest.mark.parametrize("call, args", [
    (lambda: kneesim.simulate(set={"ligaments.ACLa.stifness_n_per_mm": 1}),
     ["simulate", "--set", "ligaments.ACLa.stifness_n_per_mm=1"]),
    (lambda: kneesim.sweep("ligaments.ACLa.stiffness_n_per_mm", [-5]),
     ["sweep", "--param", "ligaments.ACLa.stiffness_n_per_mm=-5"]),
])
def test_errors_have_the_command_lines_words(call, args, tmp_path):
    with pytest.raises(kneesim.KneesimError) as e:
        call()
    o = subprocess.run([str(kneesim_exe()), *args, "--out", str(tmp_path)], capture_output=True,
                       text=True)
    assert o.returncode != 0
    # The CLI names its flag in front ("--set ...", "--param sweep: ..."); the rest is the same.
    assert o.stderr.strip().endswith(str(e.value)), (o.stderr, str(e.value))
