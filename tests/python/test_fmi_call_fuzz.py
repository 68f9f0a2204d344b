"""The FMI call-sequence fuzzer (fmi_call_fuzz.py) on both FMUs, a few hundred seeded
sequences in the suite (10⁴ on demand: see the script's docstring). Each sequence runs in a
forked child, so a crash is counted; none may crash, hang, or have an illegal call accepted."""
import fmi_call_fuzz as fz

SEQUENCES = 150


def check(path, seed):
    s = fz.fuzz(path, SEQUENCES, seed)
    print(fz.line(s))
    assert s["sequences"] == SEQUENCES and s["calls"] > 10 * SEQUENCES
    assert s["crashes"] == [], s["crashes"][:10]
    assert s["hangs"] == [], s["hangs"][:10]
    assert s["errors"] == [], s["errors"][:10]
    assert s["accepted_illegal"] == [], s["accepted_illegal"][:10]


def test_call_sequences_never_crash_the_knee_fmu(knee_fmu):
    check(knee_fmu, seed=1)


def test_call_sequences_never_crash_the_muscle_fmu(muscle_fmu):
    check(muscle_fmu, seed=2)
