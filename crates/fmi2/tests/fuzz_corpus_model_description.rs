//! Replays the seed corpus of the modelDescription fuzz target (fuzz/corpus/
//! model_description/) through the entry point the target calls: no file may panic, every
//! `valid_*` file (real modelDescriptions and harmless mutations) is accepted and every
//! `reject_*` file (hostile identifiers, start outside [min, max], NaN inputs, broken
//! structure or XML) is rejected.
use std::path::Path;

#[test]
fn corpus_replay_model_description() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/model_description");
    let r = fmi2::fuzz::replay_corpus(&dir, fmi2::fuzz::model_description);
    eprintln!("{r:?}");
    assert!(r.valid >= 7 && r.rejected >= 20, "{r:?}");
}
