//! The output channels: one table, in SI, that the CSV writer, the summary and the FMU
//! outputs all read. Display units (deg, mm, %) are for CSV and plots.
use std::sync::LazyLock;

use crate::model::{CABLE_NAMES, LIGAMENT_NAMES};
use crate::physics::forces::ForceReport;
use crate::physics::frames::grood_suntay;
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
    }
}

/// Names of the three contacts.
pub const CONTACT_NAMES: [&str; 3] = ["medial", "lateral", "patellofemoral"];

static CHANNELS: LazyLock<Vec<Channel>> = LazyLock::new(|| {
    let mut c = Vec::new();
    let s = |x: &str| x.to_string();
    c.push(ch(
        s("load.impact_force"),
        "N",
        s("downward impact force on the femoral slide"),
        SAME,
    ));
    c.push(ch(
        s("load.posterior_force"),
        "N",
        s("posterior force at the mid plateau (loads.posterior_point_tibia_mm)"),
        SAME,
    ));
    c.push(ch(
        s("load.valgus_moment"),
        "N.m",
        s("external valgus moment on the tibia"),
        SAME,
    ));
    c.push(ch(
        s("load.internal_moment"),
        "N.m",
        s("external internal-rotation moment on the tibia"),
        SAME,
    ));
    for (n, u, d, disp) in [
        (
            "flexion",
            "rad",
            "knee flexion (Grood-Suntay, about the femoral z axis), positive = bending",
            DEG,
        ),
        (
            "adduction",
            "rad",
            "knee adduction (varus) about the floating axis",
            DEG,
        ),
        (
            "internal_rotation",
            "rad",
            "tibial internal rotation about the tibial y axis",
            DEG,
        ),
        (
            "anterior_translation",
            "m",
            "anterior translation of the tibial origin (floating axis)",
            MM,
        ),
        (
            "superior_translation",
            "m",
            "superior translation of the tibial origin (tibial y axis)",
            MM,
        ),
        (
            "lateral_translation",
            "m",
            "lateral translation of the tibial origin (femoral z axis)",
            MM,
        ),
    ] {
        c.push(ch(format!("knee.{n}"), u, s(d), disp));
    }
    for (n, u, d, disp) in [
        (
            "position_x",
            "m",
            "patella origin in the femur frame, anterior",
            MM,
        ),
        (
            "position_y",
            "m",
            "patella origin in the femur frame, superior",
            MM,
        ),
        (
            "position_z",
            "m",
            "patella origin in the femur frame, lateral",
            MM,
        ),
        (
            "flexion",
            "rad",
            "patellar flexion relative to the femur",
            DEG,
        ),
        (
            "tilt",
            "rad",
            "patellar tilt (rotation about the floating axis)",
            DEG,
        ),
        (
            "rotation",
            "rad",
            "patellar rotation about its own y axis",
            DEG,
        ),
    ] {
        c.push(ch(format!("patella.{n}"), u, s(d), disp));
    }
    for l in LIGAMENT_NAMES {
        c.push(ch(
            format!("ligament.{l}.length"),
            "m",
            format!("{l} length"),
            MM,
        ));
        c.push(ch(
            format!("ligament.{l}.strain"),
            "1",
            format!("{l} strain (L - L0)/L0"),
            PCT,
        ));
        c.push(ch(
            format!("ligament.{l}.relative_strain"),
            "1",
            format!("{l} strain relative to the pre-impact length"),
            PCT,
        ));
        c.push(ch(
            format!("ligament.{l}.force"),
            "N",
            format!("{l} tension"),
            SAME,
        ));
    }
    c.push(ch(
        s("acl.relative_strain"),
        "1",
        s("mean relative strain of ACLa and ACLp (the paper's ACL strain)"),
        PCT,
    ));
    for m in CABLE_NAMES {
        c.push(ch(
            format!("muscle.{m}.force"),
            "N",
            format!("{m} cable tension"),
            SAME,
        ));
        c.push(ch(
            format!("muscle.{m}.length"),
            "m",
            format!("{m} musculotendon (cable) length"),
            MM,
        ));
        c.push(ch(
            format!("muscle.{m}.velocity"),
            "m/s",
            format!("{m} lengthening velocity"),
            SAME,
        ));
    }
    for k in CONTACT_NAMES {
        let frame = if k == "patellofemoral" {
            "femur"
        } else {
            "tibia"
        };
        let on = if k == "patellofemoral" {
            "patella"
        } else {
            "femur"
        };
        c.push(ch(
            format!("contact.{k}.force"),
            "N",
            format!("{k} contact force magnitude"),
            SAME,
        ));
        c.push(ch(
            format!("contact.{k}.penetration"),
            "m",
            format!("{k} penetration depth"),
            MM,
        ));
        c.push(ch(
            format!("contact.{k}.area"),
            "m2",
            format!("{k} loaded cartilage area (mesh contact; 0 for analytic surfaces)"),
            ("mm2", 1e6),
        ));
        c.push(ch(
            format!("contact.{k}.peak_pressure"),
            "N/m2",
            format!("{k} peak cartilage pressure (mesh contact; 0 for analytic surfaces)"),
            ("MPa", 1e-6),
        ));
        for a in ["x", "y", "z"] {
            c.push(ch(
                format!("contact.{k}.force_{a}"),
                "N",
                format!("{k} contact force on the {on}, {frame} frame {a}"),
                SAME,
            ));
        }
        for a in ["x", "y", "z"] {
            c.push(ch(
                format!("contact.{k}.point_{a}"),
                "m",
                format!("{k} contact point, {frame} frame {a}"),
                MM,
            ));
        }
    }
    c.push(ch(
        s("slide.position"),
        "m",
        s("femoral slide displacement from the equilibrium, up positive"),
        MM,
    ));
    c.push(ch(
        s("slide.velocity"),
        "m/s",
        s("femoral slide velocity, up positive"),
        SAME,
    ));
    c.push(ch(
        s("rig.spin_moment"),
        "N.m",
        s("moment of the spin-holding spring at the lower spherical joint"),
        SAME,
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

/// Fills `out` (length `channels().len()`) with the values at state `y`. `ligament_pre` are
/// the ligament lengths at the pre-impact equilibrium; `s0` the slide position there.
pub fn values(
    sys: &KneeSystem,
    y: &[f64],
    loads: &Loads,
    ligament_pre: &[f64],
    s0: f64,
    out: &mut [f64],
) {
    let mut rep = ForceReport::default();
    let b = sys.bodies(y);
    sys.wrenches_on(&b, loads, Some(&mut rep));
    let rf_t = b.femur.rot.transpose();
    let mut o = out.iter_mut();
    let mut put = |v: f64| {
        if let Some(slot) = o.next() {
            *slot = v;
        }
    };
    put(loads.impact_force);
    put(loads.posterior_force);
    put(loads.valgus_moment);
    put(loads.internal_moment);
    let j = grood_suntay(
        &(rf_t * b.tibia.rot),
        &(rf_t * (b.tibia.origin - b.femur.origin)),
    );
    for v in [
        j.flexion,
        j.adduction,
        j.internal_rotation,
        j.anterior,
        j.superior,
        j.lateral,
    ] {
        put(v);
    }
    let pj = grood_suntay(
        &(rf_t * b.patella.rot),
        &(rf_t * (b.patella.origin - b.femur.origin)),
    );
    let pp = rf_t * (b.patella.origin - b.femur.origin);
    for v in [
        pp.x,
        pp.y,
        pp.z,
        pj.flexion,
        pj.adduction,
        pj.internal_rotation,
    ] {
        put(v);
    }
    let mut acl = 0.0;
    // The paper's 14 bundles come first (KneeModel::new); bundles it lacks have no channels.
    for (i, &pre) in ligament_pre.iter().enumerate().take(LIGAMENT_NAMES.len()) {
        let len = rep.ligament_length[i];
        let rel = (len - pre) / pre;
        if i < 2 {
            acl += 0.5 * rel;
        }
        put(len);
        put(rep.ligament_strain[i]);
        put(rel);
        put(rep.ligament_force[i]);
    }
    put(acl);
    for i in 0..rep.cable_force.len() {
        put(rep.cable_force[i]);
        put(rep.cable_length[i]);
        put(rep.cable_velocity[i]);
    }
    for (k, c) in rep.contacts.iter().enumerate() {
        let (rot, origin) = if k == 2 {
            (rf_t, b.femur.origin)
        } else {
            (b.tibia.rot.transpose(), b.tibia.origin)
        };
        let f = rot * c.force_vector;
        let p = rot * (c.point - origin);
        for v in [
            c.force,
            c.depth,
            c.area,
            c.peak_pressure,
            f.x,
            f.y,
            f.z,
            p.x,
            p.y,
            p.z,
        ] {
            put(v);
        }
    }
    put(y[crate::physics::state::Block::Slide.at()] - s0);
    put(y[crate::physics::state::Block::SlideRate.at()]);
    put(rep.spin_moment);
}
