"""Checks shared by the FMU tests (HillMuscle.fmu, KneeLanding.fmu), through fmpy's FMU2Slave.

Also runnable as a script: `python fmu_checks.py continue FMU STATE_FILE STEPS H INPUTS_JSON
OUTPUTS_JSON` restores a serialized FMU state in a fresh process and prints the outputs as
JSON (the cross-process state test).
"""
import json
import os
import subprocess
import sys
import threading
from ctypes import byref

import fmpy
import fmpy.validation
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.fmi2 import calloc, free, fmi2LastSuccessfulTime

try:
    from fmpy.logging import addLoggerProxy
except ImportError:  # pragma: no cover
    addLoggerProxy = None


class LogCapture:
    """fmi2CallbackFunctions whose logger records (status, category, message)."""

    def __init__(self):
        self.lines = []
        self._py = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._py
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(self.callbacks))

    def _log(self, env, name, status, category, message):
        self.lines.append((status, category.decode(), message.decode()))

    def errors(self):
        return [m for s, _, m in self.lines if s >= 2]


class Slave:
    """One instance of an unpacked FMU."""

    def __init__(self, unzipdir, name="inst", logging=False, guid=None, log=None):
        self.md = read_model_description(unzipdir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.log = log or LogCapture()
        self.fmu = FMU2Slave(guid=guid or self.md.guid, unzipDirectory=unzipdir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=logging, callbacks=self.log.callbacks)
        self.time = 0.0

    def init(self, start=0.0, stop=None, tolerance=None, params=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.fmu.enterInitializationMode()
        if params:
            self.set(params)
        self.fmu.exitInitializationMode()
        self.time = start
        return self

    def set(self, values):
        reals = {k: v for k, v in values.items() if not isinstance(v, bool)}
        bools = {k: v for k, v in values.items() if isinstance(v, bool)}
        if reals:
            self.fmu.setReal([self.vr[k] for k in reals], list(reals.values()))
        if bools:
            self.fmu.setBoolean([self.vr[k] for k in bools], list(bools.values()))

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def run(self, steps, h, inputs, outputs):
        """`steps` steps of `h`; inputs(t) -> dict set before each step; outputs after each."""
        rows = []
        for _ in range(steps):
            self.set(inputs(self.time))
            self.step(h)
            rows.append(self.get(outputs))
        return rows

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def unpack(fmu_path):
    return extract(str(fmu_path))


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def check_validate(fmu_path):
    problems = fmpy.validation.validate_fmu(str(fmu_path))
    assert problems == [], problems
    out = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", str(fmu_path)], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr
    return out.stdout.strip()


FMI2_HEADER = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "fmi2", "tests", "fmus", "include", "fmi2Functions.h")


def fmi2_cs_functions(header=FMI2_HEADER):
    """The common and co-simulation function names of the standard's fmi2Functions.h (the
    header the Rust function table is tested against), read from its section titles."""
    names, section, lines = {}, None, open(header).read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("/*****"):
            section = lines[i + 1].strip()
        elif line.startswith("#define fmi2") and "fmi2FullName(" in line:
            names.setdefault(section, set()).add(line.split()[1])
    return names["Common Functions"] | names["Functions for FMI2 for Co-Simulation"]


FMI2_CS_FUNCTIONS = fmi2_cs_functions()
assert len(FMI2_CS_FUNCTIONS) == 34, FMI2_CS_FUNCTIONS
# Besides the FMI 2.0 API, every kneesim FMU exports the list of its own archive files, which
# `kneesim fmu export` reads from the binary it packages.
PACKAGING_FUNCTIONS = {"kneesim_fmi2_package_file"}
ALLOWED_LIBS = ("linux-vdso.so", "libc.so", "libm.so", "libgcc_s.so", "ld-linux-x86-64.so")


def check_binary(unzipdir):
    """The .so needs only libc/libm/libgcc_s/the loader, exports exactly the FMI 2.0 CS API
    (and the packaging list) and is linked -z nodelete."""
    md = read_model_description(unzipdir)
    so = os.path.join(unzipdir, "binaries", "linux64", md.coSimulation.modelIdentifier + ".so")
    ldd = subprocess.run(["ldd", so], capture_output=True, text=True, check=True).stdout
    libs = [line.split()[0] for line in ldd.strip().splitlines()]
    assert libs and all(lib.startswith(ALLOWED_LIBS) or lib.startswith("/lib64/ld-linux") for lib in libs), ldd
    nm = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in nm.strip().splitlines() if line.split()[1] in "TtWw"}
    assert exported == FMI2_CS_FUNCTIONS | PACKAGING_FUNCTIONS, exported ^ (FMI2_CS_FUNCTIONS | PACKAGING_FUNCTIONS)
    dyn = subprocess.run(["readelf", "-d", so], capture_output=True, text=True, check=True).stdout
    assert "NODELETE" in dyn
    return libs


def max_relative_difference(a, b):
    """Largest |a - b| over all rows, relative to each column's largest |value|."""
    worst = 0.0
    for j in range(len(a[0])):
        scale = max(max(abs(r[j]) for r in a), 1e-300)
        worst = max(worst, max(abs(x[j] - y[j]) for x, y in zip(a, b)) / scale)
    return worst


def check_state_roundtrip(unzipdir, h, inputs, outputs, init=None):
    """State at 20 ms, run to 60 ms, set it back, run to 60 ms again, twice. Every restore of
    a state is the same computation (bit-identical); the run that saved the state did not
    restart its solver there, so it agrees with the restored runs within the integration
    tolerance: 3e-3 of each output's peak (the knee with its built-in profile measured
    1.5e-3; taking the state changed nothing)."""
    s = Slave(unzipdir).init(**(init or {}))
    n20, n40 = round(0.02 / h), round(0.04 / h)
    s.run(n20, h, inputs, outputs)
    state = s.fmu.getFMUstate()
    t20 = s.time
    first = s.run(n40, h, inputs, outputs)
    runs = []
    for _ in range(2):
        s.fmu.setFMUstate(state)
        s.time = t20
        runs.append(s.run(n40, h, inputs, outputs))
    s.fmu.freeFMUstate(state)
    s.free()
    assert runs[0] == runs[1]
    d = max_relative_difference(first, runs[0])
    assert d <= 3e-3, d
    return runs[0]


def check_serialized_state_in_fresh_process(unzipdir, fmu_path, tmp_path, h, inputs_spec, outputs, init=None):
    """Serialize at 20 ms here, set the state back here and continue to 60 ms; restore it in
    a new Python process and continue to 60 ms: identical."""
    from input_specs import make_inputs

    inputs = make_inputs(inputs_spec)
    s = Slave(unzipdir).init(**(init or {}))
    n20, n40 = round(0.02 / h), round(0.04 / h)
    s.run(n20, h, inputs, outputs)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    s.fmu.setFMUstate(state)
    s.fmu.freeFMUstate(state)
    here = s.run(n40, h, inputs, outputs)
    s.free()
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(bytes(blob))
    cmd = [sys.executable, __file__, "continue", str(fmu_path), str(state_file), str(n40), repr(h), json.dumps(inputs_spec), json.dumps(outputs)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    there = json.loads(out.stdout.strip().splitlines()[-1])
    assert [list(r) for r in here] == there
    return len(blob)


def check_memory_and_reset(unzipdir, h, steps, inputs, outputs, cycles=200, init=None, every=20):
    """`cycles` instantiate/simulate/free cycles, RSS sampled every `every` cycles; and reset
    reuse. Returns (RSS before, RSS after, least-squares slope in KiB per cycle). A leak
    of one instance per cycle (for the knee, an IDA memory: > 10 KiB) shows as a slope of
    that size; allocator steps (a few pages now and then) stay around 1 KiB/cycle."""
    def cycle():
        s = Slave(unzipdir).init(**(init or {}))
        r = s.run(steps, h, inputs, outputs)
        s.free()
        return r

    reference = cycle()
    for _ in range(20):  # warm-up: allocator pools, fmpy caches
        cycle()
    samples = [(0, rss_kib())]
    for i in range(1, cycles + 1):
        assert cycle() == reference
        if i % every == 0:
            samples.append((i, rss_kib()))
    n = len(samples)
    mx = sum(x for x, _ in samples) / n
    my = sum(y for _, y in samples) / n
    slope = sum((x - mx) * (y - my) for x, y in samples) / sum((x - mx) ** 2 for x, _ in samples)
    # Reset reuse: one instance, reset between runs, same results each time.
    s = Slave(unzipdir).init(**(init or {}))
    assert s.run(steps, h, inputs, outputs) == reference
    for _ in range(5):
        s.fmu.reset()
        s.init(**(init or {}))
        assert s.run(steps, h, inputs, outputs) == reference
    s.free()
    return samples[0][1], samples[-1][1], slope


def check_threads(unzipdir, h, steps, inputs_a, inputs_b, outputs, init=None):
    """Two instances in parallel threads, different inputs, each equal to its own single run."""
    def single(inputs, name):
        s = Slave(unzipdir, name=name).init(**(init or {}))
        r = s.run(steps, h, inputs, outputs)
        s.free()
        return r

    ref_a, ref_b = single(inputs_a, "a"), single(inputs_b, "b")
    assert ref_a != ref_b
    results = {}
    threads = [threading.Thread(target=lambda k=k, i=i: results.__setitem__(k, single(i, k))) for k, i in (("a", inputs_a), ("b", inputs_b))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results["a"] == ref_a and results["b"] == ref_b


def expect_status(fn, status):
    try:
        fn()
    except FMICallException as e:
        assert e.status == status, f"{e}"
        return
    raise AssertionError(f"expected status {status}, got OK")


def check_error_statuses(unzipdir, input_name, h):
    """NaN input, negative step, doStep before init, wrong GUID: status and log line."""
    s = Slave(unzipdir)
    expect_status(lambda: s.step(h), 3)
    assert s.log.errors()[-1] == "fmi2DoStep not allowed in phase Instantiated; allowed in: StepComplete"
    s.init()
    expect_status(lambda: s.set({input_name: float("nan")}), 3)
    assert f"fmi2SetReal: `{input_name}` = NaN at t = 0 is not a finite number; the call is ignored" == s.log.errors()[-1]
    expect_status(lambda: s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=-h), 3)
    assert s.log.errors()[-1] == f"fmi2DoStep: communicationStepSize {-h} at t = 0 must be positive and finite; nothing done"
    s.step(h)  # still usable after the rejected calls
    s.fmu.reset()
    s.init()
    s.step(h)
    s.free()
    log = LogCapture()
    try:
        Slave(unzipdir, guid="{00000000-0000-0000-0000-000000000000}", log=log)
        raise AssertionError("instantiated with a wrong GUID")
    except Exception as e:
        assert "Failed to instantiate" in str(e)
    assert log.errors()[-1].startswith("fmi2Instantiate: wrong GUID {00000000-0000-0000-0000-000000000000}"), log.errors()


def _continue_main(argv):
    fmu_path, state_file, steps, h, inputs_spec, outputs = argv
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from input_specs import make_inputs

    s = Slave(unpack(fmu_path))
    state = s.fmu.deSerializeFMUstate(open(state_file, "rb").read())
    s.fmu.setFMUstate(state)
    s.fmu.freeFMUstate(state)
    s.time = s.fmu.getRealStatus(fmi2LastSuccessfulTime)
    rows = s.run(int(steps), float(h), make_inputs(json.loads(inputs_spec)), json.loads(outputs))
    s.free()
    print(json.dumps([list(r) for r in rows]))


if __name__ == "__main__" and len(sys.argv) > 1 and sys.argv[1] == "continue":
    _continue_main(sys.argv[2:])
