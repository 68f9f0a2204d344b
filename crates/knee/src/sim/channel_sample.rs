//! What the output channels read: the quantities of one state, evaluated once
//! ([`Sample::at`]), and the [`Source`] of each channel that picks its value out of them.
use nalgebra::{Matrix3, Vector3};

use crate::model::LIGAMENT_NAMES;
use crate::physics::forces::ForceReport;
use crate::physics::frames::{JointAngles, grood_suntay};
use crate::physics::state::Block;
use crate::physics::{KneeSystem, Loads};

/// One of the three contacts, in the order of [`ForceReport::contacts`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    Medial,
    Lateral,
    Patellofemoral,
}

impl Contact {
    pub const ALL: [Contact; 3] = [Contact::Medial, Contact::Lateral, Contact::Patellofemoral];

    pub const fn name(self) -> &'static str {
        match self {
            Contact::Medial => "medial",
            Contact::Lateral => "lateral",
            Contact::Patellofemoral => "patellofemoral",
        }
    }

    /// The body whose frame holds the contact's force and point: the femur for the
    /// patellofemoral contact, the tibia for the tibiofemoral ones.
    pub const fn frame(self) -> &'static str {
        match self {
            Contact::Patellofemoral => "femur",
            _ => "tibia",
        }
    }

    /// The body the reported force acts on.
    pub const fn acts_on(self) -> &'static str {
        match self {
            Contact::Patellofemoral => "patella",
            _ => "femur",
        }
    }
}

/// Knee (tibia in femur) or patella (in femur) coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    Flexion,
    Adduction,
    InternalRotation,
    Anterior,
    Superior,
    Lateral,
}

impl Coordinate {
    fn of(self, j: &JointAngles) -> f64 {
        match self {
            Coordinate::Flexion => j.flexion,
            Coordinate::Adduction => j.adduction,
            Coordinate::InternalRotation => j.internal_rotation,
            Coordinate::Anterior => j.anterior,
            Coordinate::Superior => j.superior,
            Coordinate::Lateral => j.lateral,
        }
    }
}

/// A quantity of one ligament bundle, of one muscle cable or of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LigamentQuantity {
    Length,
    Strain,
    RelativeStrain,
    Force,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CableQuantity {
    Force,
    Length,
    Velocity,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactQuantity {
    Force,
    Penetration,
    Area,
    PeakPressure,
    /// Force component `0..3` (x, y, z) in the contact's frame.
    ForceComponent(usize),
    /// Contact point component in the contact's frame.
    PointComponent(usize),
}

/// Where a channel's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    ImpactForce,
    PosteriorForce,
    ValgusMoment,
    InternalMoment,
    Knee(Coordinate),
    /// Patella origin in the femur frame, component `0..3`.
    PatellaPosition(usize),
    /// Patellar rotation relative to the femur (flexion, tilt = adduction, rotation =
    /// internal rotation).
    PatellaRotation(Coordinate),
    /// Bundle `i` of [`LIGAMENT_NAMES`].
    Ligament(usize, LigamentQuantity),
    /// Mean relative strain of ACLa and ACLp.
    AclRelativeStrain,
    /// Cable `i` of [`crate::model::CABLE_NAMES`].
    Cable(usize, CableQuantity),
    Contact(Contact, ContactQuantity),
    SlidePosition,
    SlideVelocity,
    SpinMoment,
}

/// The quantities of one state that the channels read.
pub(super) struct Sample<'a> {
    loads: &'a Loads,
    y: &'a [f64],
    ligament_pre: &'a [f64],
    s0: f64,
    report: ForceReport,
    knee: JointAngles,
    patella: JointAngles,
    patella_position: Vector3<f64>,
    /// Rotation into, and origin of, the frame of each contact.
    contact_frames: [(Matrix3<f64>, Vector3<f64>); 3],
}

fn bundle(name: &str) -> usize {
    LIGAMENT_NAMES
        .iter()
        .position(|n| *n == name)
        .expect("a bundle of LIGAMENT_NAMES")
}

impl<'a> Sample<'a> {
    /// Evaluates the forces at state `y`. `ligament_pre` are the ligament lengths at the
    /// pre-impact equilibrium; `s0` the slide position there.
    pub(super) fn at(
        sys: &KneeSystem,
        y: &'a [f64],
        loads: &'a Loads,
        ligament_pre: &'a [f64],
        s0: f64,
    ) -> Self {
        let mut report = ForceReport::default();
        let b = sys.bodies(y);
        sys.wrenches_on(&b, loads, Some(&mut report));
        let rf_t = b.femur.rot.transpose();
        let tibia = (b.tibia.rot.transpose(), b.tibia.origin);
        let femur = (rf_t, b.femur.origin);
        Sample {
            loads,
            y,
            ligament_pre,
            s0,
            report,
            knee: grood_suntay(
                &(rf_t * b.tibia.rot),
                &(rf_t * (b.tibia.origin - b.femur.origin)),
            ),
            patella: grood_suntay(
                &(rf_t * b.patella.rot),
                &(rf_t * (b.patella.origin - b.femur.origin)),
            ),
            patella_position: rf_t * (b.patella.origin - b.femur.origin),
            contact_frames: Contact::ALL.map(|c| match c {
                Contact::Patellofemoral => femur,
                _ => tibia,
            }),
        }
    }

    fn relative_strain(&self, i: usize) -> f64 {
        let pre = self.ligament_pre[i];
        (self.report.ligament_length[i] - pre) / pre
    }

    /// The value of `source` in SI.
    pub(super) fn read(&self, source: Source) -> f64 {
        let r = &self.report;
        match source {
            Source::ImpactForce => self.loads.impact_force,
            Source::PosteriorForce => self.loads.posterior_force,
            Source::ValgusMoment => self.loads.valgus_moment,
            Source::InternalMoment => self.loads.internal_moment,
            Source::Knee(c) => c.of(&self.knee),
            Source::PatellaPosition(a) => self.patella_position[a],
            Source::PatellaRotation(c) => c.of(&self.patella),
            Source::Ligament(i, q) => match q {
                LigamentQuantity::Length => r.ligament_length[i],
                LigamentQuantity::Strain => r.ligament_strain[i],
                LigamentQuantity::RelativeStrain => self.relative_strain(i),
                LigamentQuantity::Force => r.ligament_force[i],
            },
            Source::AclRelativeStrain => {
                0.5 * self.relative_strain(bundle("ACLa"))
                    + 0.5 * self.relative_strain(bundle("ACLp"))
            }
            Source::Cable(i, q) => match q {
                CableQuantity::Force => r.cable_force[i],
                CableQuantity::Length => r.cable_length[i],
                CableQuantity::Velocity => r.cable_velocity[i],
            },
            Source::Contact(k, q) => {
                let c = &r.contacts[k as usize];
                let (rot, origin) = &self.contact_frames[k as usize];
                match q {
                    ContactQuantity::Force => c.force,
                    ContactQuantity::Penetration => c.depth,
                    ContactQuantity::Area => c.area,
                    ContactQuantity::PeakPressure => c.peak_pressure,
                    ContactQuantity::ForceComponent(a) => (rot * c.force_vector)[a],
                    ContactQuantity::PointComponent(a) => (rot * (c.point - origin))[a],
                }
            }
            Source::SlidePosition => self.y[Block::Slide.at()] - self.s0,
            Source::SlideVelocity => self.y[Block::SlideRate.at()],
            Source::SpinMoment => r.spin_moment,
        }
    }
}
