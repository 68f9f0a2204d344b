//! The test fixture: femur fixed (its frame is the world), Grood-Suntay flexion prescribed,
//! the tibia's other five DOF and the patella's six free, all found as one static
//! equilibrium of the same forces (`physics::forces::evaluate`) as the drop-landing rig.
//!
//! Unknowns (11): tibial adduction and internal rotation (rad), the tibial origin in the
//! femur frame (m), the patella origin (m) and a rotation vector of the patella (rad) about
//! a base pose. Equations (11): the net force on the tibia, its moments about the floating
//! axis and the tibial y axis (the generalized forces of adduction and internal rotation,
//! moments about the tibial origin), the net force and moment on the patella. The moment
//! about the femoral z axis is the fixture's reaction that holds the flexion.
//!
//! Set-up, different from the drop rig and documented here: gravity is off (bench tests
//! report laxity from the unloaded pose); the drop rig's spin spring is off (the femur is
//! clamped, there is no free spin mode); the quadriceps cable pulls with a constant small
//! tension (`FixtureOptions::quadriceps_n`, default 20 N) only to seat the patella; the
//! hamstring and gastrocnemius cables are off by default, as in cadaver laxity tests.
use nalgebra::{Matrix3, Vector3};

use super::VktError;
use super::solve::{LmOptions, LmSolution, solve};
use crate::model::LoadedModel;
use crate::physics::Loads;
use crate::physics::forces::{ForceContext, ForceReport, Wrenches, evaluate};
use crate::physics::frames::{exp_map, jcs_rotation};
use crate::physics::knee::KneeModel;
use crate::physics::state::{Bodies, BodyState};

/// Number of unknowns (and equations).
pub const N_UNKNOWNS: usize = 11;

/// Labels of the equations, for messages.
pub const EQUATION_NAMES: [&str; N_UNKNOWNS] = [
    "tibia force x",
    "tibia force y",
    "tibia force z",
    "tibia adduction moment",
    "tibia internal moment",
    "patella force x",
    "patella force y",
    "patella force z",
    "patella moment x",
    "patella moment y",
    "patella moment z",
];

/// Moments enter the equations divided by this length, so that every equation is in N.
const MOMENT_ARM_M: f64 = 0.03;

/// How the fixture loads the knee besides the test load.
#[derive(Debug, Clone, PartialEq)]
pub struct FixtureOptions {
    /// Constant quadriceps tension that seats the patella (N).
    pub quadriceps_n: f64,
    /// Hamstring and gastrocnemius cables at their model pretensions (off by default).
    pub muscles: bool,
    /// Simulate the extensor mechanism (patella, patellar tendon, quadriceps). When false the
    /// quadriceps is unloaded and the tendon bundles are removed, so the patella exerts
    /// nothing on the tibia and only the 5 tibial unknowns are solved.
    pub patella: bool,
    /// Equilibrium tolerance on each equation (N; moments as N at 30 mm).
    pub tolerance: f64,
    /// A stalled solve below this residual is accepted (N; see `solve::LmOptions`).
    pub stall_tolerance: f64,
    pub max_iterations: usize,
}

impl Default for FixtureOptions {
    fn default() -> Self {
        Self {
            quadriceps_n: 20.0,
            muscles: false,
            patella: true,
            tolerance: 1e-6,
            stall_tolerance: 1e-2,
            max_iterations: 200,
        }
    }
}

/// External load on the tibia (N, N m): the drawer force at the model's posterior-force point
/// (the mid plateau), the moments about the tibial origin.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BenchLoad {
    /// Along the tibia's anterior axis (negative = posterior drawer).
    pub anterior_force: f64,
    /// About the tibia's posterior axis (−x): positive = valgus.
    pub valgus_moment: f64,
    /// About the tibia's long axis: positive = internal rotation.
    pub internal_moment: f64,
    /// Along the tibia's long axis toward the femur (compressive preload).
    pub compression: f64,
}

/// Pose of the tibia and patella relative to the fixed femur.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KneePose {
    pub flexion: f64,
    pub adduction: f64,
    pub internal: f64,
    /// Tibial origin in the femur frame (m).
    pub tibia_origin: Vector3<f64>,
    pub patella_origin: Vector3<f64>,
    pub patella_rot: Matrix3<f64>,
}

impl KneePose {
    /// The pose `x` (unknowns) away from this one.
    pub fn moved(&self, x: &[f64]) -> Self {
        Self {
            flexion: self.flexion,
            adduction: self.adduction + x[0],
            internal: self.internal + x[1],
            tibia_origin: self.tibia_origin + Vector3::new(x[2], x[3], x[4]),
            patella_origin: self.patella_origin + Vector3::new(x[5], x[6], x[7]),
            patella_rot: exp_map(&Vector3::new(x[8], x[9], x[10])) * self.patella_rot,
        }
    }

    pub fn tibia_rot(&self) -> Matrix3<f64> {
        jcs_rotation(self.flexion, self.adduction, self.internal)
    }

    /// The three bodies at rest in this pose (femur frame = world).
    pub fn bodies(&self, knee: &KneeModel) -> Bodies {
        let at_rest = |origin: Vector3<f64>, rot: Matrix3<f64>| BodyState {
            origin,
            rot,
            omega: Vector3::zeros(),
            ref_point: origin,
            ref_velocity: Vector3::zeros(),
        };
        Bodies {
            femur: at_rest(Vector3::zeros(), Matrix3::identity()),
            tibia: at_rest(self.tibia_origin, self.tibia_rot()),
            patella: at_rest(self.patella_origin, self.patella_rot),
            hip: knee.hip,
        }
    }
}

/// One solved equilibrium.
#[derive(Debug, Clone)]
pub struct Solved {
    pub pose: KneePose,
    pub report: ForceReport,
    /// Max-norm of the equations (N).
    pub residual_norm: f64,
    pub iterations: usize,
    /// Moment the fixture applies to the tibia about the femoral z axis to hold the flexion
    /// (N m; positive = toward extension).
    pub holding_moment: f64,
}

/// The femur-fixed test fixture around one knee.
#[derive(Debug, Clone)]
pub struct Fixture {
    pub knee: KneeModel,
    pub options: FixtureOptions,
    /// Ligament stiffnesses (N/m) of the knee to settle from before blending into this one
    /// (the intact knee for a cut one; see `continuation`).
    pub settle_from: Option<Vec<f64>>,
    identity: Matrix3<f64>,
}

impl Fixture {
    /// Builds the fixture from a model file: gravity and the drop rig's spin spring are set
    /// to zero (see the module docs); everything else is the model as given.
    pub fn new(lm: &LoadedModel, options: FixtureOptions) -> Result<Self, VktError> {
        let mut lm = lm.clone();
        lm.set_param("rig.gravity_m_per_s2", 0.0)?;
        lm.set_param("rig.spin_spring_n_m_per_rad", 0.0)?;
        let mut f = Self {
            knee: KneeModel::new(&lm),
            options,
            settle_from: None,
            identity: Matrix3::identity(),
        };
        if !f.options.patella {
            f.options.quadriceps_n = 0.0;
            f.remove_tendon();
        }
        Ok(f)
    }

    fn remove_tendon(&mut self) {
        for l in self
            .knee
            .ligaments
            .iter_mut()
            .filter(|l| l.origin_body == crate::physics::knee::BodyId::Patella)
        {
            l.strands.iter_mut().for_each(|s| s.law.set_stiffness(0.0));
        }
    }

    /// Settles this knee by starting from `base` (same geometry, other ligament stiffnesses,
    /// e.g. the intact knee) and blending the stiffnesses into this knee's.
    pub fn settling_from(mut self, base: &LoadedModel) -> Self {
        let mut base = Self {
            knee: KneeModel::new(base),
            ..self.clone()
        };
        if !self.options.patella {
            base.remove_tendon();
        }
        self.settle_from = Some(
            base.knee
                .ligaments
                .iter()
                .flat_map(|l| l.strands.iter().map(|s| s.law.stiffness()))
                .collect(),
        );
        self
    }

    /// A copy whose ligament stiffnesses are `(1 − t) · from + t · this knee's`.
    pub fn blended(&self, from: &[f64], t: f64) -> Self {
        let mut f = self.clone();
        let strands = f
            .knee
            .ligaments
            .iter_mut()
            .flat_map(|l| l.strands.iter_mut());
        for (s, &k0) in strands.zip(from) {
            s.law.set_stiffness((1.0 - t) * k0 + t * s.law.stiffness());
        }
        f.settle_from = None;
        f
    }

    /// The imaging pose (full extension) with flexion `flexion`: tibia turned about the femoral
    /// origin, patella at its rest pose. A starting guess only.
    /// Both contacts are pressed 0.3 mm in: the penalty law k δ² has no stiffness at δ = 0,
    /// so a just-touching guess hides the contacts from the first Newton step. The patella
    /// is slid along the trochlear groove (turned about its axis) until the patellar tendon
    /// is just taut (its bundles are slack at the imaging pose), so that the quadriceps
    /// tension is held from the first step.
    pub fn guess(&self, flexion: f64) -> KneePose {
        let p = self.knee.patella_rest_position;
        let groove = self.knee.patellofemoral.trochlea.center;
        let radial = Vector3::new(p.x - groove.x, p.y - groove.y, 0.0).normalize();
        let mut pose = KneePose {
            flexion,
            adduction: 0.0,
            internal: 0.0,
            tibia_origin: Vector3::new(0.0, 3e-4, 0.0),
            patella_origin: p - radial * 3e-4,
            patella_rot: self.knee.patella_rest_rotation,
        };
        let base = pose;
        let tendon_strain = |pose: &KneePose| {
            let bd = pose.bodies(&self.knee);
            let tendon = self
                .knee
                .ligaments
                .iter()
                .filter(|l| l.origin_body == crate::physics::knee::BodyId::Patella);
            tendon
                .flat_map(|l| l.strands.iter())
                .map(|s| {
                    s.law
                        .strain((bd.patella.point(&s.origin) - bd.tibia.point(&s.insertion)).norm())
                })
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let slid = |phi: f64| {
            let r = crate::physics::frames::rot_z(phi);
            KneePose {
                patella_origin: groove + r * (base.patella_origin - groove),
                patella_rot: r * base.patella_rot,
                ..base
            }
        };
        // Bisection on the groove angle (positive = proximal) for a tendon strain of 0.5 %.
        let (mut lo, mut hi) = (0.0, 0.5);
        if tendon_strain(&slid(lo)) < 0.005 && tendon_strain(&slid(hi)) > 0.005 {
            for _ in 0..50 {
                let mid = 0.5 * (lo + hi);
                if tendon_strain(&slid(mid)) < 0.005 {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            pose = slid(lo);
        }
        pose
    }

    fn loads(&self, load: &BenchLoad) -> Loads {
        let mut l = Loads {
            posterior_force: -load.anterior_force,
            valgus_moment: load.valgus_moment,
            internal_moment: load.internal_moment,
            ..Loads::default()
        };
        if !self.options.muscles {
            for (i, c) in self.knee.cables.iter().enumerate().skip(1) {
                l.cable_extra_force[i] = -c.pretension;
            }
        }
        l
    }

    /// Every force at a pose, and the wrenches.
    pub fn forces(
        &self,
        pose: &KneePose,
        load: &BenchLoad,
        report: Option<&mut ForceReport>,
    ) -> Wrenches {
        let loads = self.loads(load);
        let ctx = ForceContext {
            knee: &self.knee,
            loads: &loads,
            cable_ref_length: None,
            quadriceps_pretension: self.options.quadriceps_n,
            tibia_rest: &self.identity,
        };
        let bd = pose.bodies(&self.knee);
        let mut w = evaluate(&ctx, &bd, report);
        let axial = bd.tibia.rot * Vector3::y() * load.compression;
        w.add(
            &bd,
            crate::physics::knee::BodyId::Tibia,
            &bd.tibia.origin,
            &axial,
        );
        w
    }

    /// The 11 equilibrium equations at a pose (N; moments divided by 30 mm).
    pub fn equations(&self, pose: &KneePose, load: &BenchLoad, out: &mut [f64]) {
        let w = self.forces(pose, load, None);
        let r = pose.tibia_rot();
        let e3 = r * Vector3::y();
        let e2 = e3.cross(&Vector3::z()).normalize();
        out[0..3].copy_from_slice(w.tibia_force.as_slice());
        out[3] = w.tibia_moment.dot(&e2) / MOMENT_ARM_M;
        out[4] = w.tibia_moment.dot(&e3) / MOMENT_ARM_M;
        out[5..8].copy_from_slice(w.patella_force.as_slice());
        for j in 0..3 {
            out[8 + j] = w.patella_moment[j] / MOMENT_ARM_M;
        }
    }

    fn solver_options(&self) -> LmOptions {
        // Largest step: 0.02 rad, 1 mm, 1 mm, 0.02 rad.
        let lim = [
            0.02, 0.02, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 0.02, 0.02, 0.02,
        ];
        let fd = [
            1e-6, 1e-6, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-6, 1e-6, 1e-6,
        ];
        LmOptions {
            tolerance: self.options.tolerance,
            stall_tolerance: self.options.stall_tolerance,
            stall_iterations: 15,
            max_iterations: self.options.max_iterations,
            step_limits: lim.to_vec(),
            fd_steps: fd.to_vec(),
        }
    }

    /// Solves the equilibrium under `load` from the guess `start` (its flexion is kept).
    pub fn solve(&self, start: &KneePose, load: &BenchLoad) -> Result<Solved, VktError> {
        // Without the extensor mechanism only the 5 tibial unknowns and equations remain.
        let n = if self.options.patella { N_UNKNOWNS } else { 5 };
        let full = |x: &[f64]| {
            let mut v = [0.0; N_UNKNOWNS];
            v[..n].copy_from_slice(x);
            v
        };
        let f = |x: &[f64], e: &mut [f64]| {
            let mut all = [0.0; N_UNKNOWNS];
            self.equations(&start.moved(&full(x)), load, &mut all);
            e.copy_from_slice(&all[..n]);
        };
        let mut opts = self.solver_options();
        opts.step_limits.truncate(n);
        opts.fd_steps.truncate(n);
        let LmSolution {
            x,
            residual_norm,
            iterations,
        } = solve(f, &vec![0.0; n], &EQUATION_NAMES[..n], &opts)?;
        let pose = start.moved(&full(&x));
        let mut report = ForceReport::default();
        let w = self.forces(&pose, load, Some(&mut report));
        Ok(Solved {
            pose,
            report,
            residual_norm,
            iterations,
            holding_moment: -w.tibia_moment.z,
        })
    }
}
