//! kneesim: the 3D dynamic knee model of Shin, Chaudhari & Andriacchi (2007), solved as a
//! residual DAE with SUNDIALS IDA (the `ida` crate). Knows no FMI: the FMU is `fmus/knee`.
//!
//! Layers, each knowing only the ones below it (see ARCHITECTURE.md):
//! `model` (data) → `physics` (tissues, bodies, residual) → `sim` (runs, on `ida`) →
//! `study` (the paper's validation, sweeps and Monte Carlo, as reports) → `output` (CSV, JSON, plots) →
//! `vkt` (virtual knee tests) → `calibrate` (soft tissue fitted to published laxity tests
//! through `vkt`). `from_osim` builds a model file from an OpenSim .osim read by the `osim`
//! crate.
pub mod calibrate;
pub mod from_osim;
pub mod fuzz;
pub mod model;
pub mod output;
pub mod physics;
pub mod sim;
pub mod study;
pub mod vkt;
