//! The entry point of the `fmu_state` cargo-fuzz target in fuzz/ and of its corpus replay
//! test: fmi2DeSerializeFMUstate's bytes, through the same export layer the C function
//! calls. Must never panic.
use crate::knee_fmu::KneeLandingFmu;
use fmi2::export::{Fmi2Model, Instance, Status};
use std::cell::RefCell;

thread_local! {
    /// One initialized instance (an equilibrium costs milliseconds), reused across inputs.
    static INSTANCE: RefCell<Option<Instance<KneeLandingFmu>>> = const { RefCell::new(None) };
}

fn fresh() -> Instance<KneeLandingFmu> {
    let guid = &KneeLandingFmu::info().guid;
    let mut i = Instance::instantiate("fuzz", true, guid, None, false, Box::new(|_, _, _| {}))
        .expect("the knee instantiates");
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

/// Deserializes `data` as a KneeLanding state; an accepted state is set, the outputs read
/// and one 0.1 ms step taken (which may be discarded, never panic). Returns whether the
/// state was accepted by fmi2DeSerializeFMUstate.
pub fn fmu_state(data: &[u8]) -> bool {
    INSTANCE.with(|cell| {
        let mut slot = cell.borrow_mut();
        let inst = slot.get_or_insert_with(fresh);
        let Ok(state) = inst.deserialize_fmu_state(data) else {
            return false;
        };
        if inst.set_fmu_state(&state) == Status::Ok {
            let n = KneeLandingFmu::info().variables.len() as u32;
            let vrs: Vec<u32> = (0..n).collect();
            let mut out = vec![0.0; vrs.len()];
            let _ = inst.get_real(&vrs, &mut out);
            let t = inst.time();
            let _ = inst.do_step(t, 1e-4);
        } else {
            // a state that could not be set leaves the instance in the Error phase
            *inst = fresh();
        }
        true
    })
}

/// Seeds of the `fmu_state` target, named as `fmi2::fuzz::replay_corpus` expects: real
/// states serialized at several times (built-in profile playing before, during and after
/// the impact peak; host inputs held), then corrupted copies that deserialization must
/// reject (truncated, foreign GUID, missing or extra values, a reversed or mismatched
/// impact profile, a short y, a zero tolerance, a time before the start).
pub fn state_seeds() -> Vec<(String, Vec<u8>)> {
    use serde_json::{Value, json};
    let guid = &KneeLandingFmu::info().guid;
    let vars = &KneeLandingFmu::info().variables;
    let builtin = vars.expect_vr("loads.use_builtin_impact_profile");
    let impact = vars.expect_vr("input.impact_force");
    let mut seeds = Vec::new();
    for (label, use_builtin) in [("profile", true), ("held", false)] {
        let mut i = Instance::<KneeLandingFmu>::instantiate(
            "seeds",
            true,
            guid,
            None,
            false,
            Box::new(|_, _, _| {}),
        )
        .expect("the knee instantiates");
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.set_boolean(&[builtin], &[use_builtin]), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        if !use_builtin {
            assert_eq!(i.set_real(&[impact], &[100.0]), Status::Ok);
        }
        let mut t = 0.0;
        for stop in [0.0, 0.005, 0.02, 0.06] {
            while t < stop - 1e-12 {
                assert_eq!(i.do_step(t, 1e-3), Status::Ok, "seed step at {t}");
                t = i.time();
            }
            let s = i.get_fmu_state();
            let bytes = i.serialize_fmu_state(&s).expect("a state serializes");
            seeds.push((
                format!("valid_{label}_{:03}ms.json", (stop * 1e3).round()),
                bytes,
            ));
        }
    }
    let base: Value = serde_json::from_slice(&seeds[2].1).expect("a seed is JSON");
    let edit = |name: &str, f: &dyn Fn(&mut Value)| {
        let mut v = base.clone();
        f(&mut v);
        (
            format!("reject_{name}.json"),
            serde_json::to_vec(&v).expect("JSON"),
        )
    };
    let profile = "/model/session/loads/Profile/impact";
    let mut rejects = vec![
        edit("guid", &|v| {
            v["guid"] = json!("{00000000-0000-0000-0000-000000000000}")
        }),
        edit("empty_booleans", &|v| v["values"]["booleans"] = json!([])),
        edit("extra_real", &|v| {
            v["values"]["reals"]
                .as_array_mut()
                .expect("reals")
                .push(json!(1.0))
        }),
        edit("short_y", &|v| {
            v["model"]["session"]["y"].as_array_mut().expect("y").pop();
        }),
        edit("zero_tolerance", &|v| {
            v["model"]["session"]["rtol"] = json!(0.0)
        }),
        edit("time_before_start", &|v| v["time"] = json!(-1.0)),
        edit("reversed_profile", &|v| {
            let p = v.pointer_mut(profile).expect("the profile");
            p["time_s"].as_array_mut().expect("time_s").reverse();
        }),
        edit("mismatched_profile", &|v| {
            let p = v.pointer_mut(profile).expect("the profile");
            p["force_n"].as_array_mut().expect("force_n").truncate(3);
        }),
        edit("negative_impact_start", &|v| {
            v.pointer_mut("/model/session/loads/Profile/start")
                .map(|s| *s = json!(-0.5))
                .expect("the impact start");
        }),
    ];
    let whole = &seeds[2].1;
    rejects.push((
        "reject_truncated.json".into(),
        whole[..whole.len() / 2].to_vec(),
    ));
    rejects.push(("reject_empty.json".into(), Vec::new()));
    seeds.extend(rejects);
    seeds
}
