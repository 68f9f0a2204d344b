//! Model-file bytes -> parse, shape check, validation and the pre-impact equilibrium, as
//! `kneesim simulate --model FILE` does. Must never panic; the corpus is replayed by
//! fmus/knee/tests/fuzz_corpus_knee.rs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    kneesim::fuzz::model_file(data);
});
