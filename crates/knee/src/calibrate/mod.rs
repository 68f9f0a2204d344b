//! The calibration stage (DESIGN.md §3.1, stage 1): the soft tissue is fitted to published
//! laxity experiments before any landing is run. The targets ([`targets`]) are drawer,
//! varus-valgus, internal-external and passive-flexion results with their spread and
//! citation; the free parameters ([`params`]) are per-bundle reference strains and stiffness
//! within published ranges ([`ranges`]) and optionally tibial insertions within a tolerance;
//! the model's answers come from the virtual knee tests ([`evaluate`]); a bounded
//! Levenberg-Marquardt fit ([`fit`]) minimises the spread-scaled residuals.
pub mod evaluate;
pub mod fit;
pub mod params;
pub mod ranges;
pub mod report;
pub mod targets;

use std::path::Path;

pub use evaluate::{EvalOptions, Evaluation};
pub use fit::{FitResult, FitSettings};
pub use params::{Families, FreeParam, ParamKind};
pub use targets::{Quantity, Target};

use crate::model::LoadedModel;

/// Why a calibration could not run.
#[derive(Debug, thiserror::Error)]
pub enum CalibrateError {
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    #[error("{file}: {message}")]
    Parse { file: String, message: String },
    #[error("{file}: target `{id}`: {message}")]
    Target {
        file: String,
        id: String,
        message: String,
    },
    #[error("{file}: bundle `{bundle}`: {message}")]
    Range {
        file: String,
        bundle: String,
        message: String,
    },
    #[error("model: {0}")]
    Model(String),
    #[error("virtual test: {0}")]
    Test(String),
}

/// Everything a calibration needs.
pub struct Problem<'a> {
    pub model: &'a LoadedModel,
    pub targets: &'a [Target],
    pub params: &'a [FreeParam],
    pub eval: EvalOptions,
    pub fit: FitSettings,
}

/// The outcome: fitted values and both evaluations.
pub struct Calibration {
    pub values: Vec<f64>,
    pub before: Vec<f64>,
    pub after: Evaluation,
    pub fit: FitResult,
    pub model: LoadedModel,
}

/// Residuals of model values against the targets, each scaled by its spread and weight.
pub fn residuals(targets: &[Target], values: &[f64]) -> Vec<f64> {
    targets
        .iter()
        .zip(values)
        .map(|(t, &v)| t.residual(v))
        .collect()
}

/// Runs the fit. `progress` sees (iteration, cost, evaluations).
pub fn calibrate(
    p: &Problem,
    progress: impl FnMut(usize, f64, usize),
) -> Result<Calibration, CalibrateError> {
    let before = evaluate::evaluate(p.model, p.targets, &p.eval);
    let r = |u: &[f64]| {
        let v: Vec<f64> = p.params.iter().zip(u).map(|(q, &x)| q.value(x)).collect();
        match params::apply(p.model, p.params, &v) {
            Ok(m) => residuals(
                p.targets,
                &evaluate::evaluate(&m, p.targets, &p.eval).values,
            ),
            Err(_) => vec![f64::NAN; p.targets.len()],
        }
    };
    let u0: Vec<f64> = p.params.iter().map(|q| q.unit(q.start)).collect();
    let fit = fit::fit(r, u0, &p.fit, progress);
    let values: Vec<f64> = p
        .params
        .iter()
        .zip(&fit.u)
        .map(|(q, &x)| q.value(x))
        .collect();
    let model = params::apply(p.model, p.params, &values)?;
    let after = evaluate::evaluate(&model, p.targets, &p.eval);
    Ok(Calibration {
        values,
        before: before.values,
        after,
        fit,
        model,
    })
}

/// The text of the model a calibration started from: the file, or the built-in default.
pub fn model_text(model_file: Option<&Path>) -> Result<String, CalibrateError> {
    match model_file {
        None => Ok(crate::model::DEFAULT_MODEL_TOML.to_string()),
        Some(p) => std::fs::read_to_string(p).map_err(|e| CalibrateError::Io {
            file: p.display().to_string(),
            message: e.to_string(),
        }),
    }
}
