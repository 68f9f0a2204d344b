//! CSV and summary.json of the virtual tests.
use std::path::Path;

use serde_json::{Value, json};

use series::{Cell, Column, Writer};

use super::VktError;
use super::protocols::{TestKind, TestResult};
use super::record::{Kinematics, Sample};
use crate::model::LIGAMENT_NAMES;
use crate::sim::CONTACT_NAMES;

fn io_err(path: &Path, e: impl std::fmt::Display) -> VktError {
    VktError::Output {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// The CSV columns (docs/outputs.md): the knee and branch, the ramped load, then the
/// kinematics, their change from the unloaded pose, the ligaments, contacts, quadriceps,
/// patella and fixture, in SI under the landing run's channel names.
pub fn csv_columns(kind: &TestKind) -> Vec<Column> {
    let (load, unit, _) = kind.load_column();
    let mut c = vec![
        Column::new("knee", ""),
        Column::new("branch", ""),
        Column::new(load, unit),
    ];
    c.extend(KINEMATICS.iter().map(|(n, u)| Column::new(*n, *u)));
    c.extend(
        KINEMATICS[1..]
            .iter()
            .map(|(n, u)| Column::new(format!("{n}_change"), *u)),
    );
    let per = |pattern: &str, unit: &str, names: &[&str]| -> Vec<Column> {
        names
            .iter()
            .map(|n| Column::new(pattern.replace('*', n), unit))
            .collect()
    };
    c.extend(per("ligament.*.force", "N", &LIGAMENT_NAMES));
    c.extend(per("ligament.*.strain", "1", &LIGAMENT_NAMES));
    c.extend(per("contact.*.force", "N", &CONTACT_NAMES));
    c.extend(per("contact.*.penetration", "m", &CONTACT_NAMES));
    c.push(Column::new("muscle.quadriceps.force", "N"));
    c.extend(per("patella.position_*", "m", &["x", "y", "z"]));
    c.push(Column::new("fixture.holding_moment", "N.m"));
    c.push(Column::new("equilibrium.residual_norm", "N"));
    c.push(Column::new("equilibrium.iterations", ""));
    c
}

/// The knee's Grood-Suntay kinematics: channel name and SI unit.
const KINEMATICS: [(&str, &str); 6] = [
    ("knee.flexion", "rad"),
    ("knee.adduction", "rad"),
    ("knee.internal_rotation", "rad"),
    ("knee.anterior_translation", "m"),
    ("knee.superior_translation", "m"),
    ("knee.lateral_translation", "m"),
];

/// A sample's kinematics in SI, in [`KINEMATICS`] order.
fn kinematics_si(k: &Kinematics) -> [f64; 6] {
    [
        k.flexion_deg.to_radians(),
        k.adduction_deg.to_radians(),
        k.internal_rotation_deg.to_radians(),
        k.anterior_mm * 1e-3,
        k.superior_mm * 1e-3,
        k.lateral_mm * 1e-3,
    ]
}

/// A sample's numbers in SI, in [`csv_columns`] order after the knee and branch.
fn row(kind: &TestKind, s: &Sample) -> Vec<f64> {
    let mut v = vec![s.load * kind.load_column().2];
    v.extend(kinematics_si(&s.kinematics));
    v.extend(&kinematics_si(&s.relative)[1..]);
    v.extend(&s.ligament_force_n);
    v.extend(&s.ligament_strain);
    v.extend(s.contact_force_n);
    v.extend(s.contact_depth_mm.map(|d| d * 1e-3));
    v.push(s.quadriceps_n);
    v.extend(s.patella_mm.map(|p| p * 1e-3));
    v.extend([s.holding_moment_nm, s.residual_norm_n, s.iterations as f64]);
    v
}

/// Writes every sample of every result to one CSV with the one CSV writer of kneesim.
pub fn write_csv(path: &Path, results: &[TestResult]) -> Result<(), VktError> {
    let Some(first) = results.first() else {
        return Ok(());
    };
    let err = |e: series::SeriesError| io_err(path, e);
    let w = Writer::create(path, &csv_columns(&first.kind)).map_err(err)?;
    write_rows(w, results).map_err(err)
}

/// The same CSV as [`write_csv`], as text (for callers that keep it in memory).
pub fn csv_text(results: &[TestResult]) -> Result<String, VktError> {
    let Some(first) = results.first() else {
        return Ok(String::new());
    };
    let mut buf = Vec::new();
    let label = "virtual test CSV";
    let err = |e: series::SeriesError| io_err(Path::new(label), e);
    let w = Writer::new(&mut buf, label, &csv_columns(&first.kind)).map_err(err)?;
    write_rows(w, results).map_err(err)?;
    String::from_utf8(buf).map_err(|e| io_err(Path::new(label), e))
}

fn write_rows<W: std::io::Write>(
    mut w: Writer<W>,
    results: &[TestResult],
) -> Result<(), series::SeriesError> {
    for r in results {
        for b in &r.branches {
            for s in &b.samples {
                let values = row(&r.kind, s);
                let mut cells = vec![Cell::Text(&r.knee), Cell::Text(&b.name)];
                cells.extend(values.iter().map(|x| Cell::Real(*x)));
                w.row(&cells)?;
            }
        }
    }
    w.finish().map(|_| ())
}

fn forces(s: &Sample) -> Value {
    let m: serde_json::Map<String, Value> = LIGAMENT_NAMES
        .iter()
        .zip(&s.ligament_force_n)
        .map(|(n, f)| (n.to_string(), json!(round(*f))))
        .collect();
    Value::Object(m)
}

fn round(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

/// Key figures of one knee's result; `intact` is the unloaded pose of the first (intact)
/// knee, so that a cut knee's drawer is also given from where the intact knee rests.
pub fn key_figures(r: &TestResult, intact: &Kinematics) -> Value {
    let last = |name: &str| r.branch(name).and_then(|b| b.samples.last());
    let end = |name: &str, f: &dyn Fn(&Sample) -> f64| last(name).map(|s| round(f(s)));
    let at_end = |name: &str| {
        last(name).map(
            |s| json!({ "load": s.load, "relative": s.relative, "ligament_force_n": forces(s) }),
        )
    };
    match r.kind {
        TestKind::Drawer { .. } => json!({
            "anterior_translation_mm": end("anterior", &|s| s.relative.anterior_mm),
            "anterior_from_intact_rest_mm": end("anterior", &|s| s.kinematics.anterior_mm - intact.anterior_mm),
            "total_ap_laxity_mm": end("anterior", &|s| s.kinematics.anterior_mm).zip(end("posterior", &|s| s.kinematics.anterior_mm)).map(|(a, p)| round(a - p)),
            "rest_offset_from_intact_mm": Some(round(r.reference.anterior_mm - intact.anterior_mm)),
            "posterior_translation_mm": end("posterior", &|s| s.relative.anterior_mm),
            "acl_force_n": end("anterior", &|s| s.ligament("ACLa") + s.ligament("ACLp")),
            "coupled_internal_rotation_deg": end("anterior", &|s| s.relative.internal_rotation_deg),
            "at_max_anterior": at_end("anterior"),
            "at_max_posterior": at_end("posterior"),
        }),
        TestKind::VarusValgus { .. } => json!({
            "valgus_rotation_deg": end("valgus", &|s| -s.relative.adduction_deg),
            "varus_rotation_deg": end("varus", &|s| s.relative.adduction_deg),
            "total_laxity_deg": end("valgus", &|s| -s.relative.adduction_deg).zip(end("varus", &|s| s.relative.adduction_deg)).map(|(a, b)| round(a + b)),
            "at_max_valgus": at_end("valgus"),
            "at_max_varus": at_end("varus"),
        }),
        TestKind::InternalExternal { .. } => json!({
            "internal_rotation_deg": end("internal", &|s| s.relative.internal_rotation_deg),
            "external_rotation_deg": end("external", &|s| -s.relative.internal_rotation_deg),
            "total_laxity_deg": end("internal", &|s| s.relative.internal_rotation_deg).zip(end("external", &|s| -s.relative.internal_rotation_deg)).map(|(a, b)| round(a + b)),
            "at_max_internal": at_end("internal"),
            "at_max_external": at_end("external"),
        }),
        TestKind::PassiveFlexion { .. } => {
            let b = &r.branches[0].samples;
            let pick: Vec<Value> = b
                .iter()
                .filter(|s| (s.load / 15.0 - (s.load / 15.0).round()).abs() < 1e-6)
                .map(|s| json!({ "flexion_deg": s.load, "internal_rotation_deg": round(s.kinematics.internal_rotation_deg), "adduction_deg": round(s.kinematics.adduction_deg), "anterior_mm": round(s.kinematics.anterior_mm), "ligament_force_n": forces(s) }))
                .collect();
            json!({
                "internal_rotation_change_deg": b.last().map(|s| round(s.relative.internal_rotation_deg)),
                "adduction_change_deg": b.last().map(|s| round(s.relative.adduction_deg)),
                "anterior_change_mm": b.last().map(|s| round(s.relative.anterior_mm)),
                "every_15_deg": pick,
            })
        }
    }
}

/// summary.json: the test, both knees' key figures, and the cut/intact ratios.
pub fn summary(results: &[TestResult], extra: Value) -> Value {
    let intact = results.first().map(|r| r.reference).unwrap_or_default();
    let knees: Vec<Value> = results
        .iter()
        .map(|r| json!({ "knee": r.knee, "max_residual_n": r.max_residual(), "reference_pose": r.reference, "figures": key_figures(r, &intact) }))
        .collect();
    let mut cmp = serde_json::Map::new();
    if let [a, b] = results {
        let (fa, fb) = (key_figures(a, &intact), key_figures(b, &intact));
        if let (Value::Object(ma), Value::Object(mb)) = (&fa, &fb) {
            for (k, va) in ma {
                if let (Some(x), Some(y)) = (va.as_f64(), mb.get(k).and_then(Value::as_f64)) {
                    let ratio = if x.abs() > 1e-12 {
                        json!(round(y / x))
                    } else {
                        Value::Null
                    };
                    cmp.insert(
                        k.clone(),
                        json!({ a.knee.as_str(): x, b.knee.as_str(): y, "ratio": ratio }),
                    );
                }
            }
        }
    }
    json!({
        "test": results.first().map(|r| r.kind),
        "load": results.first().map(|r| r.kind.load_label()),
        "units": "degrees, mm, N, N m; translations and rotations relative to the unloaded equilibrium",
        "knees": knees,
        "comparison": cmp,
        "setup": extra,
    })
}

/// Writes summary.json.
pub fn write_json(path: &Path, v: &Value) -> Result<(), VktError> {
    let text = serde_json::to_string_pretty(v).map_err(|e| io_err(path, e))?;
    std::fs::write(path, text + "\n").map_err(|e| io_err(path, e))
}
