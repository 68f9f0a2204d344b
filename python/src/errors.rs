//! The Python exceptions and the one gate every call into the knee goes through: the GIL is
//! released while the knee runs, and a panic becomes a `KneesimError`, never an unwinding
//! across into the interpreter.
use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    kneesim,
    KneesimError,
    PyException,
    "Any error of kneesim; the message is the same as the command line's."
);
create_exception!(
    kneesim,
    ModelError,
    KneesimError,
    "A model file, model dict or parameter key/value the knee cannot use."
);
create_exception!(
    kneesim,
    SimulationError,
    KneesimError,
    "A run that could not start or finish (equilibrium, solver)."
);
create_exception!(
    kneesim,
    StudyError,
    KneesimError,
    "A study (Monte Carlo, sweep, virtual test) that could not run."
);

/// What went wrong on the Rust side, by the exception it becomes.
#[derive(Debug)]
pub enum Failure {
    Model(String),
    Simulation(String),
    Study(String),
}

impl Failure {
    fn into_py_err(self) -> PyErr {
        match self {
            Failure::Model(m) => ModelError::new_err(m),
            Failure::Simulation(m) => SimulationError::new_err(m),
            Failure::Study(m) => StudyError::new_err(m),
        }
    }
}

impl From<kneesim::model::ModelError> for Failure {
    fn from(e: kneesim::model::ModelError) -> Self {
        Failure::Model(e.to_string())
    }
}

impl From<kneesim::sim::SimError> for Failure {
    fn from(e: kneesim::sim::SimError) -> Self {
        Failure::Simulation(e.to_string())
    }
}

impl From<kneesim::study::montecarlo::MonteCarloError> for Failure {
    fn from(e: kneesim::study::montecarlo::MonteCarloError) -> Self {
        Failure::Study(e.to_string())
    }
}

impl From<kneesim::study::StudyError> for Failure {
    fn from(e: kneesim::study::StudyError) -> Self {
        Failure::Study(e.to_string())
    }
}

impl From<kneesim::vkt::VktError> for Failure {
    fn from(e: kneesim::vkt::VktError) -> Self {
        Failure::Study(e.to_string())
    }
}

/// Runs `f` without the GIL; its error becomes the matching exception, a panic a
/// `KneesimError` naming it.
pub fn detached<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> Result<T, Failure> + Send,
) -> PyResult<T> {
    match py.detach(|| catch_unwind(AssertUnwindSafe(f))) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(e.into_py_err()),
        Err(p) => {
            let why = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".into());
            Err(KneesimError::new_err(format!(
                "internal error (please report): {why}"
            )))
        }
    }
}
