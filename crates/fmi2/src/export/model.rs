//! The safe trait a model implements to become an FMI 2.0 co-simulation FMU.
//!
//! The export layer ([`super::Instance`]) owns the FMI state machine, the variable values,
//! the time, the logging and the FMU state; the model only builds itself, initializes from
//! the values, advances over one communication step and copies its outputs into the values.
use super::variables::{Kind, VariableTable};
use serde::{Deserialize, Serialize, de::DeserializeOwned};
use std::path::PathBuf;

/// Static description of an exported model.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (the binary's file name without `.so`).
    pub model_name: &'static str,
    pub description: &'static str,
    pub variables: VariableTable,
    pub default_experiment: DefaultExperiment,
    /// Log categories of the model itself, besides the layer's own (see [`super::log`]).
    pub extra_log_categories: &'static [(&'static str, &'static str)],
    /// `canInterpolateInputs`: the model uses the first input derivatives of
    /// fmi2SetRealInputDerivatives ([`Values::derivatives`]) over a step.
    pub can_interpolate_inputs: bool,
    /// Derived from everything above (see [`super::guid`]): it
    /// changes exactly when the modelDescription does.
    pub guid: String,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// What the model gets at instantiation.
#[derive(Debug, Clone)]
pub struct InstanceContext {
    pub instance_name: String,
    /// The decoded `fmuResourceLocation` directory, when the host gave a `file:` URI.
    pub resource_dir: Option<PathBuf>,
}

/// The experiment set up by the host (`fmi2SetupExperiment`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Relative tolerance for the solver, when the host defined one.
    pub tolerance: Option<f64>,
}

/// Current values of all variables, indexed by value reference (one slot per type).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    /// First time derivatives of the Real inputs (fmi2SetRealInputDerivatives, order 1);
    /// 0 until set. They hold until set again.
    #[serde(default)]
    pub derivatives: Vec<f64>,
}

impl Values {
    /// The start values of the table (0 / false where a variable has none).
    pub fn from_start(table: &VariableTable) -> Self {
        let n = table.len();
        let mut v = Values {
            reals: vec![0.0; n],
            integers: vec![0; n],
            booleans: vec![false; n],
            derivatives: vec![0.0; n],
        };
        for (i, var) in table.iter().enumerate() {
            match var.kind {
                Kind::Real { start, .. } => v.reals[i] = start.unwrap_or(0.0),
                Kind::Integer { start } => v.integers[i] = start.unwrap_or(0),
                Kind::Boolean { start } => v.booleans[i] = start.unwrap_or(false),
            }
        }
        v
    }

    pub fn real(&self, vr: u32) -> f64 {
        self.reals[vr as usize]
    }

    pub fn boolean(&self, vr: u32) -> bool {
        self.booleans[vr as usize]
    }

    pub fn set_real(&mut self, vr: u32, x: f64) {
        self.reals[vr as usize] = x;
    }
}

/// Log lines a model emits during a call; the layer filters them by category and sends them
/// to the host's logger.
#[derive(Debug, Default)]
pub struct Log {
    pub(crate) lines: Vec<(LogLevel, &'static str, String)>,
}

/// Severity of a model log line (mapped to fmi2OK / fmi2Warning).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    Info,
    Warning,
}

impl Log {
    /// An informational line in `category` (shown when that category is enabled).
    pub fn info(&mut self, category: &'static str, msg: impl Into<String>) {
        self.lines.push((LogLevel::Info, category, msg.into()));
    }

    /// A warning line in `category`.
    pub fn warning(&mut self, category: &'static str, msg: impl Into<String>) {
        self.lines.push((LogLevel::Warning, category, msg.into()));
    }
}

/// Why a communication step did not complete; `E` is the model's error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError<E> {
    /// The solver failed: the step is discarded (fmi2Discard); the instance keeps its state
    /// at the start of the step and can be restored or reset.
    #[error("{0}")]
    Discard(E),
    /// The instance cannot continue (fmi2Error); only reset, a state restore or free help.
    #[error("{0}")]
    Error(E),
}

/// A model exported as an FMI 2.0 co-simulation FMU. Pure safe Rust; see
/// [`crate::export_fmi2`] for the C symbols.
pub trait Fmi2Model: Send + Sized + 'static {
    /// Everything needed to continue a run exactly: plain data, so that a serialized state
    /// restores in another process.
    type State: Serialize + DeserializeOwned + Clone + Send + 'static;

    /// Why instantiation, a value check, initialization, a step or a restore failed. Its
    /// message is what the host's logger receives (the layer adds the function and time).
    type Error: std::error::Error + Send + 'static;

    /// The model's description: name, variable table, default experiment. Built once.
    fn info() -> &'static ModelInfo;

    /// The model's "how to drive it" section of documentation/index.html (HTML).
    fn usage_html() -> &'static str {
        ""
    }

    /// Files of the archive's `resources/` directory: (file name, bytes).
    fn resources() -> Vec<(String, Vec<u8>)> {
        Vec::new()
    }

    /// A fresh model (fmi2Instantiate, fmi2Reset).
    fn instantiate(ctx: &InstanceContext) -> Result<Self, Self::Error>;

    /// Check a value the host sets, beyond finiteness and the table's min/max (which the
    /// layer checks). `Err` names the reason.
    fn check_value(&self, _vr: u32, _value: f64) -> Result<(), Self::Error> {
        Ok(())
    }

    /// Build the simulation from the parameter and input values at the start time
    /// (fmi2ExitInitializationMode, or a getter in initialization mode).
    fn initialize(
        &mut self,
        values: &Values,
        experiment: &Experiment,
        log: &mut Log,
    ) -> Result<(), Self::Error>;

    /// Advance from `t` to `t_end` with the current input values.
    fn do_step(
        &mut self,
        values: &Values,
        t: f64,
        t_end: f64,
        log: &mut Log,
    ) -> Result<(), StepError<Self::Error>>;

    /// Copy the current outputs into `values`.
    fn write_outputs(&self, values: &mut Values);

    /// Called by fmi2Terminate (e.g. to log solver statistics).
    fn terminate(&mut self, _log: &mut Log) {}

    /// A copy of the model's state. Taking it changes nothing: a run that saves states is
    /// bit-identical to one that does not. (A solver whose history the plain-data state
    /// cannot hold, such as IDA's step sizes and order, restarts on `restore`; every restore
    /// of one state then continues identically.)
    fn snapshot(&self) -> Self::State;

    /// Checks a state read by fmi2DeSerializeFMUstate (every field in range, lengths that
    /// match the model) before it can be set; `values` are the variable values saved with
    /// it, already checked against the variable table. `Err` names the field at fault.
    fn check_state(_state: &Self::State, _values: &Values) -> Result<(), Self::Error> {
        Ok(())
    }

    /// Continue from `state`; `values` are the variable values saved with it.
    fn restore(&mut self, values: &Values, state: &Self::State) -> Result<(), Self::Error>;
}
