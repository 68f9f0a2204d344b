//! The virtual knee tests for Python: the same bench as `kneesim test` (intact and cut
//! knees), results as the test's CSV text and summary JSON.
use pyo3::prelude::*;

use super::errors::{Failure, detached};
use super::spec::ModelSpec;
use kneesim::vkt::protocols::TestKind;
use kneesim::vkt::{Bench, FixtureOptions, Knees, bench, output};

/// The test by name and its two numbers: (flexion or start, load or end) in degrees, N, N m.
fn kind(test: &str, a: f64, b: f64, posterior: bool) -> Result<TestKind, Failure> {
    Ok(match test {
        "drawer" => TestKind::Drawer {
            flexion_deg: a,
            force_n: b,
            posterior,
        },
        "varus-valgus" => TestKind::VarusValgus {
            flexion_deg: a,
            moment_nm: b,
        },
        "internal-external" => TestKind::InternalExternal {
            flexion_deg: a,
            torque_nm: b,
        },
        "passive-flexion" => TestKind::PassiveFlexion {
            from_deg: a,
            to_deg: b,
        },
        other => {
            return Err(Failure::Study(format!(
                "unknown virtual test `{other}` (drawer, varus-valgus, internal-external, passive-flexion)"
            )));
        }
    })
}

/// Runs one virtual test; returns its CSV text and summary.json text.
#[pyfunction]
#[pyo3(signature = (spec, test, a, b, posterior, cut, only, quadriceps, muscles, patella, compression, steps))]
#[allow(clippy::too_many_arguments)]
fn vkt_run(
    py: Python<'_>,
    spec: ModelSpec,
    test: String,
    a: f64,
    b: f64,
    posterior: bool,
    cut: String,
    only: Option<String>,
    quadriceps: f64,
    muscles: bool,
    patella: bool,
    compression: f64,
    steps: usize,
) -> PyResult<(String, String)> {
    detached(py, move || {
        let knees = match only.as_deref() {
            None => Knees::Both,
            Some("intact") => Knees::IntactOnly,
            Some("cut") => Knees::CutOnly,
            Some(o) => {
                return Err(Failure::Study(format!(
                    "only = `{o}`: expected None, \"intact\" or \"cut\""
                )));
            }
        };
        let bench = Bench {
            kind: kind(&test, a, b, posterior)?,
            cut,
            knees,
            options: FixtureOptions {
                quadriceps_n: quadriceps,
                muscles,
                patella,
                ..FixtureOptions::default()
            },
            compression_n: compression,
            steps,
        };
        let base = spec.load()?;
        let run = bench::run(&base, &bench, &|_| {})?;
        let summary = output::summary(&run.results, bench::setup(&base.source, &bench, &run));
        let csv = output::csv_text(&run.results)?;
        Ok((csv, summary.to_string()))
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(vkt_run, m)?)
}
