//! The state vector of the DAE and the body poses and velocities it describes.
//!
//! y = [s, q_f(4), q_t(4), p_p(3), q_p(4) | ṡ, ω_f(3), ω_t(3), v_p(3), ω_p(3)] (29 entries):
//! s the vertical slide displacement of the upper spherical joint, q_* world-from-body unit
//! quaternions [w, x, y, z], p_p the patella origin in the world, ω_* body-frame angular
//! velocities, v_p the patella origin velocity in the world. The world frame: y vertical up,
//! x anterior, z lateral, origin at the initial knee.
use nalgebra::{Matrix3, Vector3};

use super::frames::quat_matrix;
use super::knee::BodyId;

pub const N_POS: usize = 16;
pub const N_VEL: usize = 13;
pub const N_STATE: usize = N_POS + N_VEL;

pub const S: usize = 0;
pub const QF: usize = 1;
pub const QT: usize = 5;
pub const PP: usize = 9;
pub const QP: usize = 12;
pub const SD: usize = 16;
pub const WF: usize = 17;
pub const WT: usize = 20;
pub const VP: usize = 23;
pub const WP: usize = 26;

/// The name of entry `i` of y, in plain words (for solver messages), e.g. "tibia quaternion
/// x (q_t[1])" or "patella velocity z (v_p[2])".
pub fn component_name(i: usize) -> String {
    const GROUPS: [(usize, &str, &str, &[&str]); 10] = [
        (S, "slide position", "s", &[""]),
        (QF, "femur quaternion", "q_f", &["w", "x", "y", "z"]),
        (QT, "tibia quaternion", "q_t", &["w", "x", "y", "z"]),
        (PP, "patella position", "p_p", &["x", "y", "z"]),
        (QP, "patella quaternion", "q_p", &["w", "x", "y", "z"]),
        (SD, "slide speed", "s'", &[""]),
        (WF, "femur angular velocity", "w_f", &["x", "y", "z"]),
        (WT, "tibia angular velocity", "w_t", &["x", "y", "z"]),
        (VP, "patella velocity", "v_p", &["x", "y", "z"]),
        (WP, "patella angular velocity", "w_p", &["x", "y", "z"]),
    ];
    GROUPS
        .iter()
        .find(|(start, .., axes)| (*start..start + axes.len()).contains(&i))
        .map_or_else(
            || format!("unknown {i} (the state has {N_STATE})"),
            |(start, what, sym, axes)| match axes[i - start] {
                "" => format!("{what} ({sym})"),
                axis => format!("{what} {axis} ({sym}[{}])", i - start),
            },
        )
}

/// Fixed rig geometry in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigFrame {
    /// Upper spherical joint centre at s = 0.
    pub hip0: Vector3<f64>,
    /// Lower spherical joint centre (ground).
    pub ankle: Vector3<f64>,
}

/// Pose and velocity of one rigid body: x_world = origin + rot · x_body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    pub origin: Vector3<f64>,
    pub rot: Matrix3<f64>,
    /// World-frame angular velocity.
    pub omega: Vector3<f64>,
    /// A reference point on the body and its world velocity.
    pub ref_point: Vector3<f64>,
    pub ref_velocity: Vector3<f64>,
}

impl BodyState {
    pub fn point(&self, body_point: &Vector3<f64>) -> Vector3<f64> {
        self.origin + self.rot * body_point
    }
    pub fn velocity_at(&self, world_point: &Vector3<f64>) -> Vector3<f64> {
        self.ref_velocity + self.omega.cross(&(world_point - self.ref_point))
    }
}

/// All three bodies at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bodies {
    pub femur: BodyState,
    pub tibia: BodyState,
    pub patella: BodyState,
    /// The upper spherical joint centre (world).
    pub hip: Vector3<f64>,
}

impl Bodies {
    /// Poses and velocities from y; `hip_body` and `ankle_body` are the joint centres in the
    /// femur and tibia frames.
    pub fn from_state(
        y: &[f64],
        rig: &RigFrame,
        hip_body: &Vector3<f64>,
        ankle_body: &Vector3<f64>,
    ) -> Self {
        let rf = quat_matrix(&y[QF..QF + 4]);
        let rt = quat_matrix(&y[QT..QT + 4]);
        let rp = quat_matrix(&y[QP..QP + 4]);
        let hip = rig.hip0 + Vector3::y() * y[S];
        let wf = rf * Vector3::new(y[WF], y[WF + 1], y[WF + 2]);
        let wt = rt * Vector3::new(y[WT], y[WT + 1], y[WT + 2]);
        let wp = rp * Vector3::new(y[WP], y[WP + 1], y[WP + 2]);
        let pp = Vector3::new(y[PP], y[PP + 1], y[PP + 2]);
        Bodies {
            femur: BodyState {
                origin: hip - rf * hip_body,
                rot: rf,
                omega: wf,
                ref_point: hip,
                ref_velocity: Vector3::y() * y[SD],
            },
            tibia: BodyState {
                origin: rig.ankle - rt * ankle_body,
                rot: rt,
                omega: wt,
                ref_point: rig.ankle,
                ref_velocity: Vector3::zeros(),
            },
            patella: BodyState {
                origin: pp,
                rot: rp,
                omega: wp,
                ref_point: pp,
                ref_velocity: Vector3::new(y[VP], y[VP + 1], y[VP + 2]),
            },
            hip,
        }
    }

    pub fn get(&self, b: BodyId) -> &BodyState {
        match b {
            BodyId::Femur => &self.femur,
            BodyId::Tibia => &self.tibia,
            BodyId::Patella => &self.patella,
        }
    }
}
