//! The model a call runs, as the Python side passes it: a model dict (as JSON, with the
//! directory its relative paths start from), a model file, or the built-in default; then
//! the `set={key: value}` overrides in order.
use std::path::Path;

use pyo3::FromPyObject;

use kneesim::model::{LoadedModel, Model};

use super::errors::Failure;

/// `(model_json, path, base_dir, source, sets)` from `kneesim.model.spec`; at most one of
/// `model_json` and `path` is set; `sets` are the `(key, value)` overrides in order.
#[derive(Debug, Clone, FromPyObject)]
pub struct ModelSpec(
    pub Option<String>,
    pub Option<String>,
    pub Option<String>,
    pub Option<String>,
    pub Vec<(String, f64)>,
);

impl ModelSpec {
    /// The loaded, validated model with every override applied.
    pub fn load(&self) -> Result<LoadedModel, Failure> {
        let ModelSpec(json, path, base_dir, source, sets) = self;
        let mut lm = match (json, path) {
            (Some(text), _) => {
                let source = source.as_deref().unwrap_or("<model dict>");
                let model: Model = serde_json::from_str(text)
                    .map_err(|e| Failure::Model(format!("{source}: {e}")))?;
                LoadedModel::from_model(model, source, base_dir.as_deref().map(Path::new))?
            }
            (None, Some(p)) => LoadedModel::from_file(Path::new(p))?,
            (None, None) => LoadedModel::default_shin2007(),
        };
        let file = lm.source.clone();
        for (k, v) in sets {
            lm.set_param(k, *v)
                .map_err(|e| Failure::Model(format!("set {k}={v} on {file}: {e}")))?;
        }
        Ok(lm)
    }
}
