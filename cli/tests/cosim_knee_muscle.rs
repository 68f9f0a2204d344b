//! The example co-simulation examples/cosim/knee_muscle.toml (KneeLanding.fmu + HillMuscle.fmu,
//! both exported by `kneesim fmu export`) runs, and its coupling holds: the
//! force the knee received is the muscle FMU's output at the communication point the
//! ordering implies, and the muscle received the knee's musculotendon length.
use crate::builder;

use fmi2::cosim::run_system_into;
use fmi2::model_description::Value;
use fmi2::run::Collected;
use std::path::{Path, PathBuf};

fn export(root: &Path, muscle: bool) {
    let out = root.join(if muscle {
        "HillMuscle.fmu"
    } else {
        "KneeLanding.fmu"
    });
    let mut cmd = builder::kneesim();
    cmd.args(["fmu", "export", "-o"]).arg(&out);
    if muscle {
        cmd.arg("--muscle");
    }
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A copy of the repository layout the example expects: FMUs at the root, the example
/// system files under examples/cosim/.
fn layout() -> (tempfile::TempDir, PathBuf) {
    let root = tempfile::Builder::new()
        .prefix("knee muscle ")
        .tempdir()
        .unwrap();
    export(root.path(), false);
    export(root.path(), true);
    let ex = root.path().join("examples/cosim");
    std::fs::create_dir_all(&ex).unwrap();
    for f in ["knee_muscle.toml", "knee_cable_only.toml"] {
        std::fs::copy(
            builder::repo_root().join("examples/cosim").join(f),
            ex.join(f),
        )
        .unwrap();
    }
    (root, ex)
}

/// Run a system file, keeping its rows in memory.
fn collect(system: &Path) -> Collected {
    let mut rows = Collected::default();
    run_system_into(system, None, &mut rows).unwrap();
    rows
}

fn col(r: &Collected, name: &str) -> Vec<f64> {
    let c = r
        .names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no signal {name}"));
    r.rows
        .iter()
        .map(|row| {
            if let Value::Real(x) = row[c] {
                x
            } else {
                panic!("{name} is not Real")
            }
        })
        .collect()
}

#[test]
fn knee_muscle_example_couples_force_and_length_per_ordering() {
    let (_root, ex) = layout();
    let r = collect(&ex.join("knee_muscle.toml"));
    assert_eq!(r.times.len(), 1101);
    let received = col(&r, "knee.input.cable.quadriceps.force");
    let produced = col(&r, "muscle.muscle.force");
    let knee_length = col(&r, "knee.muscle.quadriceps.length");
    let muscle_length = col(&r, "muscle.input.mt_length");
    // Gauss-Seidel, muscle first: the knee receives the muscle force of the same point
    for k in 0..r.times.len() {
        assert_eq!(received[k], produced[k], "t = {}", r.times[k]);
    }
    // ... and the muscle, stepping first, the knee's length of the previous point
    for k in 0..r.times.len() - 1 {
        assert_eq!(
            muscle_length[k + 1],
            knee_length[k],
            "t = {}",
            r.times[k + 1]
        );
    }
    // the muscle pulls: its force is positive through the landing
    let mean = produced.iter().sum::<f64>() / produced.len() as f64;
    assert!(mean > 50.0, "mean muscle force {mean} N");

    // the same landing with the passive cable alone. The knee's equilibrium holds the inputs
    // set before initialization (issue 14): the muscle's force at t = 0 is taken up by the
    // solved pretension, so both knees rest until the impact at 10 ms (before, the muscle
    // moved the knee there: 25.00 -> 23.47 deg and a hump in the ACL strain), and they part
    // during the landing, where the muscle's force follows its own dynamics.
    let c = collect(&ex.join("knee_cable_only.toml"));
    let strain = |res: &Collected| col(res, "knee.acl.relative_strain");
    let pre = |res: &Collected| -> f64 {
        let n = res.times.iter().filter(|&&t| t < 0.01).count();
        strain(res)[..n].iter().map(|v| v.abs()).fold(0.0, f64::max)
    };
    let peak = |res: &Collected| strain(res).iter().cloned().fold(f64::MIN, f64::max);
    let (with_muscle, cable_only) = (pre(&r), pre(&c));
    let (peak_muscle, peak_cable) = (peak(&r), peak(&c));
    eprintln!(
        "largest pre-impact |ACL relative strain|: muscle-driven {with_muscle:e}, cable-only {cable_only:e}; peaks {peak_muscle:.5} and {peak_cable:.5}"
    );
    for (what, v) in [("cable-only", cable_only), ("muscle-driven", with_muscle)] {
        assert!(v < 1e-6, "the {what} knee must rest before impact: {v}");
    }
    assert!(
        (peak_muscle - peak_cable).abs() > 1e-4,
        "{peak_muscle} vs {peak_cable}"
    );
}

#[test]
fn knee_muscle_jacobi_feeds_the_previous_points_force() {
    let (_root, ex) = layout();
    let text = std::fs::read_to_string(ex.join("knee_muscle.toml")).unwrap();
    let jacobi = text
        .replace("ordering = \"gauss-seidel\"", "ordering = \"jacobi\"")
        .replace("stop = 0.11", "stop = 0.01");
    assert_ne!(jacobi, text);
    let path = ex.join("jacobi.toml");
    std::fs::write(&path, jacobi).unwrap();
    let r = collect(&path);
    let received = col(&r, "knee.input.cable.quadriceps.force");
    let produced = col(&r, "muscle.muscle.force");
    let knee_length = col(&r, "knee.muscle.quadriceps.length");
    let muscle_length = col(&r, "muscle.input.mt_length");
    assert_eq!(r.times.len(), 101);
    for k in 0..r.times.len() - 1 {
        assert_eq!(received[k + 1], produced[k], "t = {}", r.times[k + 1]);
        assert_eq!(
            muscle_length[k + 1],
            knee_length[k],
            "t = {}",
            r.times[k + 1]
        );
    }
}
