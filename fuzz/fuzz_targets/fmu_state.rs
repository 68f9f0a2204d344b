//! fmi2DeSerializeFMUstate bytes of KneeLanding -> deserialize, validate, set the state, read
//! the outputs, take one step. Must never panic; the corpus is replayed by
//! fmus/knee/tests/fuzz_corpus_knee.rs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    kneelanding_fmu::fuzz::fmu_state(data);
});
