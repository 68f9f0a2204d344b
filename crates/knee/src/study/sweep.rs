//! A sweep over one numeric model parameter: one run per value.
use serde::Serialize;

use super::StudyError;
use super::bands::Quantity;
use super::paper::BANDS;
use super::runs::{Job, Run, StudyOptions, run_all, with_param};
use crate::model::LoadedModel;
use crate::sim::Summary;

/// What `sweep` found: one run per value, in the order given.
#[derive(Debug, Serialize)]
pub struct SweepReport {
    /// The dotted model key swept.
    pub param: String,
    pub runs: Vec<Run>,
}

/// A column of a sweep's table: its summary.json key, how to read it, decimals shown.
pub type TableQuantity = (&'static str, fn(&Summary) -> f64, usize);

/// The summary quantities of a sweep's table: the validation bands' run quantities and the
/// peak ACL force, by their summary.json key.
pub fn table_quantities() -> Vec<TableQuantity> {
    let mut q: Vec<TableQuantity> = BANDS
        .iter()
        .filter_map(|b| match b.quantity {
            Quantity::Run(f) => Some((b.id, f, b.decimals)),
            _ => None,
        })
        .collect();
    q.push(("peak_acl_force_n", |s| s.peak_acl_force_n, 1));
    q
}

impl SweepReport {
    /// (value, peak relative ACL strain %) of every run that ran.
    pub fn peaks(&self) -> Vec<(f64, f64)> {
        self.runs
            .iter()
            .filter_map(|r| {
                r.summary()
                    .map(|s| (r.value, s.peak_acl_relative_strain_pct))
            })
            .collect()
    }

    /// Runs that failed, as `label: message`.
    pub fn problems(&self) -> Vec<String> {
        self.runs.iter().filter_map(Run::problem).collect()
    }
}

/// Runs `model` once per value of `param` (a dotted model key).
pub fn sweep(
    model: &LoadedModel,
    param: &str,
    values: &[f64],
    opts: &StudyOptions,
) -> Result<SweepReport, StudyError> {
    Ok(SweepReport {
        param: param.to_string(),
        runs: run_all(sweep_jobs(model, param, values)?, opts)?,
    })
}

/// The runs of a sweep, each model checked: an error names the study, file, key and value
/// (so that a caller who runs them elsewhere fails as early and in the same words).
pub fn sweep_jobs(
    model: &LoadedModel,
    param: &str,
    values: &[f64],
) -> Result<Vec<Job>, StudyError> {
    if values.is_empty() {
        return Err(StudyError::NoValues {
            param: param.to_string(),
        });
    }
    values
        .iter()
        .map(|&v| {
            Ok((
                format!("{param}={v}"),
                v,
                with_param(model, param, v, "sweep")?,
            ))
        })
        .collect()
}
