//! The output channels: one table, in SI, that the CSV writer, the summary and the FMU
//! outputs all read. Display units (deg, mm, %) are for CSV and plots.
use std::sync::LazyLock;

use super::channel_sample::{
    CableQuantity as CQ, Contact, ContactQuantity as KQ, Coordinate, LigamentQuantity as LQ,
    Sample, Source,
};
use crate::model::{CABLE_NAMES, LIGAMENT_NAMES};
use crate::physics::{KneeSystem, Loads};

/// One output quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Structured name, e.g. `ligament.ACLa.force`.
    pub name: &'static str,
    /// SI unit: "N", "m", "rad", "1", "N.m", "m/s".
    pub unit: &'static str,
    pub description: &'static str,
    /// Unit and factor (SI × factor) used in CSV files and plots.
    pub display_unit: &'static str,
    pub display_factor: f64,
    /// What the value is.
    pub source: Source,
}

const DEG: (&str, f64) = ("deg", 180.0 / std::f64::consts::PI);
const MM: (&str, f64) = ("mm", 1e3);
const PCT: (&str, f64) = ("%", 100.0);
const SAME: (&str, f64) = ("", 1.0);

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

fn ch(
    name: String,
    unit: &'static str,
    description: String,
    display: (&'static str, f64),
    source: Source,
) -> Channel {
    let display_unit = if display.0.is_empty() {
        unit
    } else {
        display.0
    };
    Channel {
        name: leak(name),
        unit,
        description: leak(description),
        display_unit,
        display_factor: display.1,
        source,
    }
}

/// Names of the three contacts.
pub const CONTACT_NAMES: [&str; 3] = [
    Contact::Medial.name(),
    Contact::Lateral.name(),
    Contact::Patellofemoral.name(),
];

const AXES: [&str; 3] = ["x", "y", "z"];

static CHANNELS: LazyLock<Vec<Channel>> = LazyLock::new(|| {
    let mut c = Vec::new();
    let s = |x: &str| x.to_string();
    for (n, d, unit, src) in [
        (
            "impact_force",
            "downward impact force on the femoral slide",
            "N",
            Source::ImpactForce,
        ),
        (
            "posterior_force",
            "posterior force at the mid plateau (loads.posterior_point_tibia_mm)",
            "N",
            Source::PosteriorForce,
        ),
        (
            "valgus_moment",
            "external valgus moment on the tibia",
            "N.m",
            Source::ValgusMoment,
        ),
        (
            "internal_moment",
            "external internal-rotation moment on the tibia",
            "N.m",
            Source::InternalMoment,
        ),
    ] {
        c.push(ch(format!("load.{n}"), unit, s(d), SAME, src));
    }
    // The knee's Grood-Suntay coordinates.
    for (n, q, u, d, disp) in [
        (
            "flexion",
            Coordinate::Flexion,
            "rad",
            "knee flexion (Grood-Suntay, about the femoral z axis), positive = bending",
            DEG,
        ),
        (
            "adduction",
            Coordinate::Adduction,
            "rad",
            "knee adduction (varus) about the floating axis",
            DEG,
        ),
        (
            "internal_rotation",
            Coordinate::InternalRotation,
            "rad",
            "tibial internal rotation about the tibial y axis",
            DEG,
        ),
        (
            "anterior_translation",
            Coordinate::Anterior,
            "m",
            "anterior translation of the tibial origin (floating axis)",
            MM,
        ),
        (
            "superior_translation",
            Coordinate::Superior,
            "m",
            "superior translation of the tibial origin (tibial y axis)",
            MM,
        ),
        (
            "lateral_translation",
            Coordinate::Lateral,
            "m",
            "lateral translation of the tibial origin (femoral z axis)",
            MM,
        ),
    ] {
        c.push(ch(format!("knee.{n}"), u, s(d), disp, Source::Knee(q)));
    }
    for (i, a) in ["anterior", "superior", "lateral"].iter().enumerate() {
        c.push(ch(
            format!("patella.position_{}", AXES[i]),
            "m",
            format!("patella origin in the femur frame, {a}"),
            MM,
            Source::PatellaPosition(i),
        ));
    }
    for (n, q, d) in [
        (
            "flexion",
            Coordinate::Flexion,
            "patellar flexion relative to the femur",
        ),
        (
            "tilt",
            Coordinate::Adduction,
            "patellar tilt (rotation about the floating axis)",
        ),
        (
            "rotation",
            Coordinate::InternalRotation,
            "patellar rotation about its own y axis",
        ),
    ] {
        c.push(ch(
            format!("patella.{n}"),
            "rad",
            s(d),
            DEG,
            Source::PatellaRotation(q),
        ));
    }
    // The paper's 14 bundles come first in every model (KneeModel::new); others have no
    // channels.
    for (i, l) in LIGAMENT_NAMES.iter().enumerate() {
        for (n, q, u, d, disp) in [
            ("length", LQ::Length, "m", format!("{l} length"), MM),
            (
                "strain",
                LQ::Strain,
                "1",
                format!("{l} strain (L - L0)/L0"),
                PCT,
            ),
            (
                "relative_strain",
                LQ::RelativeStrain,
                "1",
                format!("{l} strain relative to the pre-impact length"),
                PCT,
            ),
            ("force", LQ::Force, "N", format!("{l} tension"), SAME),
        ] {
            c.push(ch(
                format!("ligament.{l}.{n}"),
                u,
                d,
                disp,
                Source::Ligament(i, q),
            ));
        }
    }
    c.push(ch(
        s("acl.relative_strain"),
        "1",
        s("mean relative strain of ACLa and ACLp (the paper's ACL strain)"),
        PCT,
        Source::AclRelativeStrain,
    ));
    for (i, m) in CABLE_NAMES.iter().enumerate() {
        for (n, q, u, d, disp) in [
            ("force", CQ::Force, "N", format!("{m} cable tension"), SAME),
            (
                "length",
                CQ::Length,
                "m",
                format!("{m} musculotendon (cable) length"),
                MM,
            ),
            (
                "velocity",
                CQ::Velocity,
                "m/s",
                format!("{m} lengthening velocity"),
                SAME,
            ),
        ] {
            c.push(ch(
                format!("muscle.{m}.{n}"),
                u,
                d,
                disp,
                Source::Cable(i, q),
            ));
        }
    }
    for k in Contact::ALL {
        let (n, frame, on) = (k.name(), k.frame(), k.acts_on());
        let mut put = |what: &str, u, d: String, disp, q| {
            c.push(ch(
                format!("contact.{n}.{what}"),
                u,
                d,
                disp,
                Source::Contact(k, q),
            ));
        };
        put(
            "force",
            "N",
            format!("{n} contact force magnitude"),
            SAME,
            KQ::Force,
        );
        put(
            "penetration",
            "m",
            format!("{n} penetration depth"),
            MM,
            KQ::Penetration,
        );
        put(
            "area",
            "m2",
            format!("{n} loaded cartilage area (mesh contact; 0 for analytic surfaces)"),
            ("mm2", 1e6),
            KQ::Area,
        );
        put(
            "peak_pressure",
            "N/m2",
            format!("{n} peak cartilage pressure (mesh contact; 0 for analytic surfaces)"),
            ("MPa", 1e-6),
            KQ::PeakPressure,
        );
        for (i, a) in AXES.iter().enumerate() {
            put(
                &format!("force_{a}"),
                "N",
                format!("{n} contact force on the {on}, {frame} frame {a}"),
                SAME,
                KQ::ForceComponent(i),
            );
        }
        for (i, a) in AXES.iter().enumerate() {
            put(
                &format!("point_{a}"),
                "m",
                format!("{n} contact point, {frame} frame {a}"),
                MM,
                KQ::PointComponent(i),
            );
        }
    }
    c.push(ch(
        s("slide.position"),
        "m",
        s("femoral slide displacement from the equilibrium, up positive"),
        MM,
        Source::SlidePosition,
    ));
    c.push(ch(
        s("slide.velocity"),
        "m/s",
        s("femoral slide velocity, up positive"),
        SAME,
        Source::SlideVelocity,
    ));
    c.push(ch(
        s("rig.spin_moment"),
        "N.m",
        s("moment of the spin-holding spring at the lower spherical joint"),
        SAME,
        Source::SpinMoment,
    ));
    c
});

/// Every output channel, in value order.
pub fn channels() -> &'static [Channel] {
    &CHANNELS
}

/// Index of a channel by name.
pub fn channel_index(name: &str) -> Option<usize> {
    CHANNELS.iter().position(|c| c.name == name)
}

/// Fills `out` (length `channels().len()`) with the values at state `y`, each read from its
/// channel's [`Source`]. `ligament_pre` are the ligament lengths at the pre-impact
/// equilibrium; `s0` the slide position there.
pub fn values(
    sys: &KneeSystem,
    y: &[f64],
    loads: &Loads,
    ligament_pre: &[f64],
    s0: f64,
    out: &mut [f64],
) {
    let sample = Sample::at(sys, y, loads, ligament_pre, s0);
    for (slot, c) in out.iter_mut().zip(CHANNELS.iter()) {
        *slot = sample.read(c.source);
    }
}
