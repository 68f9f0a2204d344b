//! One FMU instance: the FMI 2.0 co-simulation state machine around a [`Fmi2Model`], in safe
//! Rust. The C entry points (`entry_c.rs`) only convert arguments and call these methods.
//!
//! Documented behaviour (also in each FMU's documentation/index.html):
//! - A call in a phase where the standard does not allow it returns fmi2Error, logs
//!   "<function> not allowed in phase <phase>" and changes nothing.
//! - fmi2DoStep: the currentCommunicationPoint must equal the FMU's time within
//!   1e-9·max(1, |t|) s; the step then runs from the FMU's own time to
//!   currentCommunicationPoint + communicationStepSize. A step size ≤ 0 or not finite, or a
//!   step that would end past a defined stop time (beyond the same tolerance), returns
//!   fmi2Error and changes nothing. A solver failure returns fmi2Discard: the phase becomes
//!   StepFailed, the model keeps (or returns to) its state at the start of the step,
//!   fmi2LastSuccessfulTime answers that time and fmi2Terminated false (the FMU does not
//!   ask to end the simulation: fmi2SetFMUstate to an earlier state and a shorter step, or
//!   fmi2Reset, continue it).
//! - Inputs are held constant over a communication step (zero-order hold); the model decides
//!   whether a changed value restarts its solver.
use super::log::{LogSink, Logger};
use super::model::{Experiment, Fmi2Model, InstanceContext, Log, LogLevel, StepError, Values};
use crate::abi::Status;
use crate::phase::Phase;
use crate::uri::resource_dir_from_uri;

/// Tolerance of the communication-point check, seconds, relative to max(1, |t|).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// One instance of model `M`.
pub struct Instance<M: Fmi2Model> {
    pub(super) ctx: InstanceContext,
    pub(super) logging_on: bool,
    pub(super) logger: Logger,
    pub(super) phase: Phase,
    pub(super) experiment: Experiment,
    pub(super) time: f64,
    pub(super) values: Values,
    /// The model was initialized from the current values (initialization-mode getters).
    pub(super) model_ready: bool,
    pub(super) model: M,
}

impl<M: Fmi2Model> Instance<M> {
    /// fmi2Instantiate. `None` (after logging why through `sink`) on an empty name, a
    /// non-co-simulation type, a wrong GUID or a model that fails to build.
    pub fn instantiate(
        name: &str,
        is_co_simulation: bool,
        guid: &str,
        resource_uri: Option<&str>,
        logging_on: bool,
        sink: LogSink,
    ) -> Option<Self> {
        let info = M::info();
        let mut logger = Logger::new(info.extra_log_categories, logging_on, sink);
        if name.is_empty() {
            logger.error("fmi2Instantiate: the instance name is empty");
            return None;
        }
        if !is_co_simulation {
            logger.error(&format!("fmi2Instantiate: {} is a co-simulation FMU only; fmuType fmi2ModelExchange is not supported", info.model_name));
            return None;
        }
        if guid != info.guid {
            logger.error(&format!(
                "fmi2Instantiate: wrong GUID {guid}; this binary of {} has GUID {}",
                info.model_name, info.guid
            ));
            return None;
        }
        let resource_dir = resource_uri.and_then(resource_dir_from_uri);
        if resource_dir.is_none() {
            logger.warning(&format!("fmi2Instantiate: no usable file: resource location ({resource_uri:?}); built-in defaults are used"));
        }
        let ctx = InstanceContext {
            instance_name: name.to_owned(),
            resource_dir,
        };
        let model = match M::instantiate(&ctx) {
            Ok(m) => m,
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: {e}"));
                return None;
            }
        };
        logger.log(
            Status::Ok,
            "logCalls",
            &format!(
                "fmi2Instantiate(instanceName={name:?}, resources={:?})",
                ctx.resource_dir
            ),
        );
        Some(Instance {
            ctx,
            logging_on,
            logger,
            phase: Phase::Instantiated,
            experiment: Experiment {
                start_time: 0.0,
                stop_time: None,
                tolerance: None,
            },
            time: 0.0,
            values: Values::from_start(&info.variables),
            model_ready: false,
            model,
        })
    }

    pub fn instance_name(&self) -> &str {
        &self.ctx.instance_name
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The model, for inspection in tests.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Log `function` not allowed unless the phase is one of `allowed`.
    pub(super) fn require(&mut self, function: &str, allowed: &[Phase]) -> bool {
        if allowed.contains(&self.phase) {
            return true;
        }
        let names: Vec<&str> = allowed.iter().map(|p| p.name()).collect();
        self.logger.error(&format!(
            "{function} not allowed in phase {}; allowed in: {}",
            self.phase.name(),
            names.join(", ")
        ));
        false
    }

    pub(super) fn log_call(&mut self, text: impl FnOnce() -> String) {
        if self.logger.calls_enabled() {
            let t = text();
            self.logger.log(Status::Ok, "logCalls", &t);
        }
    }

    pub(super) fn flush(&mut self, log: Log) {
        for (level, category, msg) in log.lines {
            let status = if level == LogLevel::Warning {
                Status::Warning
            } else {
                Status::Ok
            };
            self.logger.log(status, category, &msg);
        }
    }

    /// Log an error and move to the Error phase.
    pub(super) fn fail(&mut self, msg: &str) -> Status {
        self.logger.error(msg);
        self.phase = Phase::Error;
        Status::Error
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => {
                self.logger.error(&format!("fmi2SetDebugLogging: {e}"));
                Status::Error
            }
        }
    }

    /// A function this FMU does not implement: log why, fmi2Error (the phase is unchanged).
    pub fn unsupported(&mut self, function: &str, why: &str) -> Status {
        self.logger
            .error(&format!("{function} is not supported: {why}"));
        Status::Error
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        self.log_call(|| format!("fmi2SetupExperiment(tolerance={tolerance:?}, startTime={start_time}, stopTime={stop_time:?})"));
        if !self.require("fmi2SetupExperiment", &[Phase::Instantiated]) {
            return Status::Error;
        }
        if !start_time.is_finite() || stop_time.is_some_and(|s| !s.is_finite() || s < start_time) {
            self.logger.error(&format!(
                "fmi2SetupExperiment: startTime {start_time} / stopTime {stop_time:?} invalid"
            ));
            return Status::Error;
        }
        if tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
            self.logger.error(&format!(
                "fmi2SetupExperiment: tolerance {tolerance:?} must be a positive number"
            ));
            return Status::Error;
        }
        self.experiment = Experiment {
            start_time,
            stop_time,
            tolerance,
        };
        self.time = start_time;
        self.model_ready = false;
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.log_call(|| "fmi2EnterInitializationMode()".to_owned());
        if !self.require("fmi2EnterInitializationMode", &[Phase::Instantiated]) {
            return Status::Error;
        }
        self.phase = Phase::InitializationMode;
        Status::Ok
    }

    /// Initialize the model from the current values unless already done.
    pub(super) fn ensure_initialized(&mut self) -> Status {
        if self.model_ready {
            return Status::Ok;
        }
        let mut log = Log::default();
        let r = self
            .model
            .initialize(&self.values, &self.experiment, &mut log);
        self.flush(log);
        match r {
            Ok(()) => {
                self.model.write_outputs(&mut self.values);
                self.model_ready = true;
                Status::Ok
            }
            Err(e) => self.fail(&format!(
                "initialization at t = {} failed: {e}",
                self.experiment.start_time
            )),
        }
    }

    /// fmi2ExitInitializationMode: builds the simulation from the values set so far.
    pub fn exit_initialization_mode(&mut self) -> Status {
        self.log_call(|| "fmi2ExitInitializationMode()".to_owned());
        if !self.require("fmi2ExitInitializationMode", &[Phase::InitializationMode]) {
            return Status::Error;
        }
        let s = self.ensure_initialized();
        if s == Status::Ok {
            self.phase = Phase::StepComplete;
        }
        s
    }

    /// fmi2DoStep (see the module documentation for the checks).
    pub fn do_step(&mut self, current: f64, h: f64) -> Status {
        self.log_call(|| {
            format!("fmi2DoStep(currentCommunicationPoint={current}, communicationStepSize={h})")
        });
        if self.phase == Phase::StepFailed {
            self.logger.error("fmi2DoStep not allowed after a discarded step: restore a state (fmi2SetFMUstate) or call fmi2Reset");
            return Status::Error;
        }
        if !self.require("fmi2DoStep", &[Phase::StepComplete]) {
            return Status::Error;
        }
        if !(h.is_finite() && h > 0.0) {
            self.logger.error(&format!("fmi2DoStep: communicationStepSize {h} at t = {current} must be positive and finite; nothing done"));
            return Status::Error;
        }
        let tol = TIME_TOLERANCE * self.time.abs().max(1.0);
        if !current.is_finite() || (current - self.time).abs() > tol {
            self.logger.error(&format!("fmi2DoStep: currentCommunicationPoint {current} differs from the FMU time {} by more than {tol:e} s; nothing done", self.time));
            return Status::Error;
        }
        let mut end = current + h;
        if let Some(stop) = self.experiment.stop_time {
            if end > stop + tol {
                self.logger.error(&format!("fmi2DoStep: a step from {current} to {end} would pass the stop time {stop}; nothing done"));
                return Status::Error;
            }
            end = end.min(stop);
        }
        let t0 = self.time;
        let mut log = Log::default();
        let r = self.model.do_step(&self.values, t0, end, &mut log);
        self.flush(log);
        match r {
            Ok(()) => {
                self.time = end;
                self.model.write_outputs(&mut self.values);
                Status::Ok
            }
            Err(StepError::Discard(e)) => {
                self.phase = Phase::StepFailed;
                self.logger.discard(&format!(
                    "fmi2DoStep from t = {t0} to {end} discarded: {e}; last successful time {t0}"
                ));
                Status::Discard
            }
            Err(StepError::Error(e)) => {
                self.fail(&format!("fmi2DoStep from t = {t0} to {end} failed: {e}"))
            }
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        self.log_call(|| "fmi2Terminate()".to_owned());
        if !self.require("fmi2Terminate", &[Phase::StepComplete, Phase::StepFailed]) {
            return Status::Error;
        }
        let mut log = Log::default();
        self.model.terminate(&mut log);
        self.flush(log);
        self.phase = Phase::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the just-instantiated state (fresh model, start values, the
    /// logging settings of fmi2Instantiate).
    pub fn reset(&mut self) -> Status {
        self.log_call(|| "fmi2Reset()".to_owned());
        match M::instantiate(&self.ctx) {
            Ok(m) => self.model = m,
            Err(e) => return self.fail(&format!("fmi2Reset: {e}")),
        }
        let _ = self.logger.set_debug_logging(self.logging_on, &[]);
        self.values = Values::from_start(&M::info().variables);
        self.experiment = Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        };
        self.time = 0.0;
        self.model_ready = false;
        self.phase = Phase::Instantiated;
        Status::Ok
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): true only after fmi2Terminate. A discarded
    /// step is not a termination: the master may restore a state and retry.
    pub fn terminated_status(&self) -> bool {
        self.phase == Phase::Terminated
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}
