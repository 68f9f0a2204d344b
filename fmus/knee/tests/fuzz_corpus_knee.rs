//! Replays the seed corpora of the knee's fuzz targets (fuzz/corpus/model_file, impact_csv,
//! fmu_state) through the entry points the targets call: no file may panic, every `valid_*`
//! file is accepted and every `reject_*` file (the absurd inputs of issue 14: extra vector
//! elements, a zero-length ligament, 1e308 coordinates, 1e9 s runs, negative or reversed
//! profile times, tampered FMU states) is rejected.
use std::path::{Path, PathBuf};

fn corpus(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/corpus")
        .join(target)
}

#[test]
fn corpus_replay_model_file() {
    let r = fmi2::fuzz::replay_corpus(&corpus("model_file"), kneesim::fuzz::model_file);
    eprintln!("model_file: {r:?}");
    assert!(r.valid >= 2 && r.rejected >= 12, "{r:?}");
}

#[test]
fn corpus_replay_impact_csv() {
    let r = fmi2::fuzz::replay_corpus(&corpus("impact_csv"), kneesim::fuzz::impact_csv);
    eprintln!("impact_csv: {r:?}");
    assert!(r.valid >= 3 && r.rejected >= 10, "{r:?}");
}

#[test]
fn corpus_replay_fmu_state() {
    // The seeds are made from this build (a state names the FMU's GUID, which changes with
    // its model), so they are checked in memory; fuzz/corpus/fmu_state holds the same seeds
    // for cargo-fuzz (written by `write_fmu_state_seeds`) and whatever the fuzzer added:
    // those only have to pass without a panic.
    let seeds = kneelanding_fmu::fuzz::state_seeds();
    let (mut valid, mut rejected) = (0, 0);
    for (name, bytes) in &seeds {
        let accepted = kneelanding_fmu::fuzz::fmu_state(bytes);
        let want = name.starts_with("valid_");
        assert_eq!(accepted, want, "{name}: accepted = {accepted}");
        if want { valid += 1 } else { rejected += 1 }
    }
    assert!(
        valid >= 8 && rejected >= 10,
        "{valid} valid, {rejected} rejected"
    );
    let dir = corpus("fmu_state");
    for f in std::fs::read_dir(&dir).unwrap().flatten() {
        let bytes = std::fs::read(f.path()).unwrap();
        let _ = kneelanding_fmu::fuzz::fmu_state(&bytes);
    }
}

/// Writes the fmu_state seeds into fuzz/corpus/fmu_state (run after the model or the state
/// format changes: `cargo test -p kneesim-fmu-knee --test integration -- --ignored
/// write_fmu_state_seeds`).
#[test]
#[ignore = "writes into the source tree"]
fn write_fmu_state_seeds() {
    let dir = corpus("fmu_state");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in kneelanding_fmu::fuzz::state_seeds() {
        std::fs::write(
            dir.join(
                name.replacen("valid_", "state_", 1)
                    .replacen("reject_", "state_bad_", 1),
            ),
            bytes,
        )
        .unwrap();
    }
}
