//! The GUID of an exported model: a hash of its modelDescription, so it changes exactly when
//! the description does. [`ModelInfo`] gets it here, when it is built.
use super::model::{DefaultExperiment, ModelInfo};
use super::model_description_xml::render;
use super::variables::VariableTable;

impl ModelInfo {
    /// Describe a model; the GUID is computed from the description.
    pub fn new(
        model_name: &'static str,
        description: &'static str,
        variables: VariableTable,
        default_experiment: DefaultExperiment,
        extra_log_categories: &'static [(&'static str, &'static str)],
    ) -> Self {
        let mut info = ModelInfo {
            model_name,
            description,
            variables,
            default_experiment,
            extra_log_categories,
            can_interpolate_inputs: false,
            guid: String::new(),
        };
        info.guid = guid(&info);
        info
    }

    /// Declare `canInterpolateInputs="true"` (the model reads [`super::Values::derivatives`]).
    pub fn with_input_derivatives(mut self) -> Self {
        self.can_interpolate_inputs = true;
        self.guid = guid(&self);
        self
    }
}

/// The GUID of `info`: a 128-bit FNV-1a hash of its modelDescription rendered without GUID.
pub fn guid(info: &ModelInfo) -> String {
    let text = render(info, "");
    let a = fnv1a64(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a64(text.as_bytes(), 0x6c62_272e_07bb_0142);
    let h = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

fn fnv1a64(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
