//! The declared range of `initial.flexion` is the range that works: every flexion in it,
//! every half degree from its min to its max, solves the pre-impact equilibrium (the knee held
//! at that flexion by the solved quadriceps pretension) through the FMU's own parameter path.
use fmi2::export::{Fmi2Model, Instance, Kind, Status};
use kneelanding_fmu::knee_fmu::KneeLandingFmu;

fn declared_range() -> (f64, f64) {
    let vars = &KneeLandingFmu::info().variables;
    let v = vars.get(vars.expect_vr("initial.flexion")).unwrap();
    match v.kind {
        Kind::Real {
            min: Some(lo),
            max: Some(hi),
            ..
        } => (lo, hi),
        ref k => panic!("initial.flexion has no declared range: {k:?}"),
    }
}

#[test]
fn every_initial_flexion_in_the_declared_range_solves_its_equilibrium() {
    let (lo, hi) = declared_range();
    let vars = &KneeLandingFmu::info().variables;
    let (flexion, out) = (
        vars.expect_vr("initial.flexion"),
        vars.expect_vr("knee.flexion"),
    );
    let n = (2.0 * (hi - lo).to_degrees()).round() as usize;
    let mut failed = Vec::new();
    for k in 0..=n {
        let target = (lo + (hi - lo) * k as f64 / n as f64).min(hi);
        let mut i = Instance::<KneeLandingFmu>::instantiate(
            "sweep",
            true,
            &KneeLandingFmu::info().guid,
            None,
            false,
            Box::new(|_, _, _| {}),
        )
        .unwrap();
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.set_real(&[flexion], &[target]), Status::Ok);
        if i.exit_initialization_mode() != Status::Ok {
            failed.push(target.to_degrees());
            continue;
        }
        let mut x = [0.0];
        assert_eq!(i.get_real(&[out], &mut x), Status::Ok);
        eprintln!(
            "initial flexion {:.1} deg: equilibrium at {:.4} deg",
            target.to_degrees(),
            x[0].to_degrees()
        );
        assert!((x[0] - target).abs() < 1e-6, "{} vs {target}", x[0]);
    }
    assert!(failed.is_empty(), "no equilibrium at {failed:?} deg");
}
