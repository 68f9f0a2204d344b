//! Static equilibrium before impact: damped Newton (Levenberg-Marquardt, forward-difference
//! Jacobian, faer LU) on the 13 generalized forces
//! at rest, plus, when the model asks for it, the quadriceps pretension as a 14th unknown
//! held by the condition "knee flexion = initial flexion".
use nalgebra::{Matrix3, Vector3};

use super::dynamics::KneeSystem;
use super::frames::{exp_map, grood_suntay, matrix_quat, quat_matrix};
use super::levenberg_marquardt::{self as lm, LmFailure, LmIterate, LmSettings, max_norm};
use super::loads::Loads;
use super::state::*;

/// Why the equilibrium was not found.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
pub enum EquilibriumError {
    #[error(
        "static equilibrium: no convergence after {iterations} Newton iterations (residual norm {residual:.3e}, worst equation `{worst}`)"
    )]
    NoConvergence {
        iterations: usize,
        residual: f64,
        worst: String,
    },
    #[error("static equilibrium: singular Jacobian at iteration {iteration}")]
    Singular { iteration: usize },
    #[error(
        "static equilibrium: non-finite residual at iteration {iteration} (equation `{equation}`)"
    )]
    NonFinite { iteration: usize, equation: String },
}

/// The solved equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    pub y: Vec<f64>,
    pub quadriceps_pretension: f64,
    /// Max-norm of the generalized-force residual (N, N m) at the solution.
    pub residual_norm: f64,
    pub flexion_error: f64,
    pub iterations: usize,
}

/// Names of the equilibrium equations, for messages.
pub const EQUATION_NAMES: [&str; 14] = [
    "femur slide force",
    "femur moment x",
    "femur moment y",
    "femur moment z",
    "tibia moment x",
    "tibia moment y",
    "tibia moment z",
    "patella force x",
    "patella force y",
    "patella force z",
    "patella moment x",
    "patella moment y",
    "patella moment z",
    "flexion condition",
];

/// Weight of the flexion condition in the merit function (N per rad).
const FLEXION_WEIGHT: f64 = 1000.0;

fn apply(y0: &[f64], x: &[f64]) -> Vec<f64> {
    let mut y = y0.to_vec();
    y[S] += x[0];
    let rot = |q: usize, i: usize, y: &mut Vec<f64>| {
        let r: Matrix3<f64> =
            exp_map(&Vector3::new(x[i], x[i + 1], x[i + 2])) * quat_matrix(&y0[q..q + 4]);
        y[q..q + 4].copy_from_slice(&matrix_quat(&r));
    };
    rot(QF, 1, &mut y);
    rot(QT, 4, &mut y);
    for j in 0..3 {
        y[PP + j] += x[7 + j];
    }
    rot(QP, 10, &mut y);
    for v in &mut y[N_POS..] {
        *v = 0.0;
    }
    y
}

/// Knee flexion (rad) of a state.
pub fn flexion(sys: &KneeSystem, y: &[f64]) -> f64 {
    let b = sys.bodies(y);
    let r = b.femur.rot.transpose() * b.tibia.rot;
    grood_suntay(
        &r,
        &(b.femur.rot.transpose() * (b.tibia.origin - b.femur.origin)),
    )
    .flexion
}

/// Generalized forces at rest (13), plus the flexion condition when `solve_t` (weighted).
fn equations(
    sys: &mut KneeSystem,
    y0: &[f64],
    x: &[f64],
    solve_t: bool,
    loads: &Loads,
    out: &mut Vec<f64>,
) {
    if solve_t {
        sys.quadriceps_pretension = x[13];
    }
    let y = apply(y0, x);
    let mut res = vec![0.0; N_STATE];
    sys.residual(&y, &vec![0.0; N_STATE], loads, &mut res);
    out.clear();
    out.extend_from_slice(&res[N_POS..]);
    if solve_t {
        out.push((flexion(sys, &y) - sys.knee.initial_flexion) * FLEXION_WEIGHT);
    }
}

/// Solves the equilibrium under constant `loads` from the guess `y0` (speeds ignored). Before
/// impact the cables are in their equilibrium mode (`cable_ref_length` empty: tension =
/// pretension); with reference lengths set, this is the static response to `loads`.
pub fn solve(
    sys: &mut KneeSystem,
    y0: &[f64],
    loads: &Loads,
    tol: f64,
    max_iter: usize,
) -> Result<Equilibrium, EquilibriumError> {
    let solve_t = sys.knee.solve_quadriceps_pretension;
    let n = if solve_t { 14 } else { 13 };
    let mut x = vec![0.0; n];
    if solve_t {
        x[13] = sys.quadriceps_pretension;
    }
    // Largest step per iteration: 2 mm, 0.05 rad, 200 N.
    let limits: Vec<f64> = (0..n)
        .map(|i| match i {
            0 | 7..=9 => 2e-3,
            13 => 200.0,
            _ => 0.05,
        })
        .collect();
    let fd_steps: Vec<f64> = (0..n).map(|j| if j == 13 { 1e-3 } else { 1e-7 }).collect();
    let settings = LmSettings {
        tolerance: tol,
        max_iterations: max_iter,
        max_tries: 30,
        step_limits: &limits,
        fd_steps: &fd_steps,
        differences: lm::Differences::Forward,
        stall: None,
    };
    let debug = std::env::var_os("KNEESIM_DEBUG_EQ").is_some();
    let trace = |it: &LmIterate| {
        if debug {
            eprintln!(
                "eq it {}: |e| {:.3e} worst {} x {:?}",
                it.iteration,
                it.norm,
                EQUATION_NAMES[it.worst],
                it.x.iter()
                    .map(|v| (v * 1e4).round() / 1e4)
                    .collect::<Vec<_>>()
            );
        }
    };
    let f = |x: &[f64], out: &mut Vec<f64>| equations(sys, y0, x, solve_t, loads, out);
    let x = match lm::solve(f, x, &settings, trace) {
        Ok(sol) => {
            let e = sol.residual;
            let y = apply(y0, &sol.x);
            let fe = if solve_t {
                e[13] / FLEXION_WEIGHT
            } else {
                flexion(sys, &y) - sys.knee.initial_flexion
            };
            let rn = max_norm(&e[..13]).0;
            return Ok(Equilibrium {
                y,
                quadriceps_pretension: sys.quadriceps_pretension,
                residual_norm: rn,
                flexion_error: fe,
                iterations: sol.iterations,
            });
        }
        Err(LmFailure::NonFinite {
            iteration,
            equation,
        }) => {
            return Err(EquilibriumError::NonFinite {
                iteration,
                equation: EQUATION_NAMES[equation].into(),
            });
        }
        Err(LmFailure::Singular { iteration }) => {
            return Err(EquilibriumError::Singular { iteration });
        }
        Err(LmFailure::NoConvergence { x, .. }) => x,
    };
    let mut e = Vec::new();
    equations(sys, y0, &x, solve_t, loads, &mut e);
    let (residual, worst) = max_norm(&e);
    Err(EquilibriumError::NoConvergence {
        iterations: max_iter,
        residual,
        worst: EQUATION_NAMES[worst].into(),
    })
}
