//! Impact-profile CSV bytes -> parse and checks (`--impact FILE`, `loads.impact.csv`), then
//! the profile evaluated. Must never panic; the corpus is replayed by
//! fmus/knee/tests/fuzz_corpus_knee.rs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    kneesim::fuzz::impact_csv(data);
});
