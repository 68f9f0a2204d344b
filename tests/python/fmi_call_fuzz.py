"""A bounded, seeded fuzzer of FMI 2.0 call sequences (fmpy's low-level FMU2Slave).

Each sequence is a random walk over the co-simulation state machine: mostly legal calls
(setupExperiment, start values, initialization, doStep with random inputs, getters, FMU
state get/set/serialize, reset, terminate) and, with some probability, illegal ones (a call
in the wrong state, an unknown value reference, setting an output, a non-positive or NaN
step, a step from the wrong time, garbage or truncated serialized states). Each sequence
runs in a forked child process, so a crash (signal) or a hang is counted, not fatal. For
speed, a child runs a batch of sequences (the FMU's library is loaded once, in the parent,
before the fork); a batch that crashes or hangs is run again one sequence per child, so every
finding names its sequence. An illegal call that returns fmi2OK is counted as "accepted
illegal".

    python tests/python/fmi_call_fuzz.py --sequences 10000 --seed 1 KneeLanding.fmu HillMuscle.fmu

prints one line per FMU and exits non-zero if anything was found. tests/python/
test_fmi_call_fuzz.py runs a few hundred sequences of both FMUs in the suite.
"""
import argparse
import ctypes
import json
import math
import os
import random
import select
import signal
import sys
import time

import fmpy
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

# fmi2StatusKind
LAST_SUCCESSFUL_TIME = 2
TERMINATED = 3
BAD_VR = 987654321
SEQUENCE_TIMEOUT_S = 60.0
ILLEGAL_PROBABILITY = 0.2
REALS = [0.0, 1.0, -1.0, 0.5, 100.0, -250.0, 1294.0, 1e6, -1e6, 1e12, 1e300, float("nan"), float("inf"), -float("inf"), 5e-324]


def quiet_callbacks():
    """fmpy's callbacks without the printing logger (illegal calls log thousands of lines)."""
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: None)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return cb


CALLBACKS = quiet_callbacks()


class Target:
    """The variables of one FMU, from its modelDescription."""

    def __init__(self, path):
        self.path = str(path)
        self.md = fmpy.read_model_description(self.path)
        self.unzipdir = fmpy.extract(self.path)
        # Loaded once here: every forked child inherits the mapping instead of loading it.
        so = os.path.join(self.unzipdir, "binaries", "linux64", self.md.coSimulation.modelIdentifier + ".so")
        self.library = ctypes.CDLL(so)
        de = self.md.defaultExperiment
        self.step = float(de.stepSize) if de is not None and de.stepSize else 1e-3
        real = [v for v in self.md.modelVariables if v.type == "Real"]
        self.inputs = [v.valueReference for v in real if v.causality == "input"]
        self.parameters = [v.valueReference for v in real if v.causality == "parameter" and v.variability in ("fixed", "tunable")]
        self.outputs = [v.valueReference for v in real if v.causality == "output"]
        self.known = {v.valueReference for v in real}
        cs = self.md.coSimulation
        self.can_state = bool(cs.canGetAndSetFMUstate)
        self.can_serialize = bool(cs.canSerializeFMUstate)


class Walk:
    """One sequence: the state machine the FMU must be in, the calls made, the findings."""

    def __init__(self, target, rng):
        self.t = target
        self.rng = rng
        self.state = "instantiated"
        self.time = 0.0
        self.calls = 0
        self.accepted_illegal = []
        self.states = []
        self.serialized = None
        self.fmu = FMU2Slave(guid=target.md.guid, unzipDirectory=target.unzipdir,
                             modelIdentifier=target.md.coSimulation.modelIdentifier, instanceName="fuzz")
        self.fmu.instantiate(callbacks=CALLBACKS)

    def call(self, name, f, legal):
        """Make one call; returns its status (0 OK ... 4 fatal)."""
        self.calls += 1
        try:
            f()
            status = 0
        except FMICallException as e:
            status = e.status
        if status == 0 and not legal:
            self.accepted_illegal.append(f"{name} in state {self.state}")
        if status >= 3:
            self.state = "error" if status == 3 else "fatal"
        return status

    def value(self):
        return self.rng.choice(REALS) if self.rng.random() < 0.5 else self.rng.uniform(-2000.0, 2000.0)

    def legal_calls(self):
        s, t, r = self.state, self.t, self.rng
        c = []
        if s == "instantiated":
            c.append(("setupExperiment", lambda: self.fmu.setupExperiment(startTime=0.0), None))
            c.append(("enterInitializationMode", self.fmu.enterInitializationMode, "init"))
        if s in ("instantiated", "init") and t.parameters:
            vr = r.choice(t.parameters)
            v = self.value()
            c.append((f"setReal(parameter {vr}={v})", lambda vr=vr, v=v: self.fmu.setReal([vr], [v]), None))
        if s in ("instantiated", "init", "step") and t.inputs:
            vr = r.choice(t.inputs)
            v = self.value()
            c.append((f"setReal(input {vr}={v})", lambda vr=vr, v=v: self.fmu.setReal([vr], [v]), None))
        if s == "init":
            c.append(("exitInitializationMode", self.fmu.exitInitializationMode, "step"))
        if s in ("init", "step", "discarded", "terminated") and t.outputs:
            vrs = r.sample(t.outputs, min(len(t.outputs), r.randint(1, 4)))
            c.append((f"getReal({vrs})", lambda vrs=vrs: self.fmu.getReal(vrs), None))
        if s == "step":
            h = t.step * r.choice([1.0, 1.0, 0.5, 2.0, 10.0])
            c.append((f"doStep({self.time}, {h})", lambda h=h: self.fmu.doStep(self.time, h), ("advance", h)))
            c.append(("terminate", self.fmu.terminate, "terminated"))
        if s == "discarded":
            c.append(("getBooleanStatus(terminated)", lambda: self.fmu.getBooleanStatus(TERMINATED), None))
            c.append(("getRealStatus(lastSuccessfulTime)", lambda: self.fmu.getRealStatus(LAST_SUCCESSFUL_TIME), None))
            c.append(("terminate", self.fmu.terminate, "terminated"))
        if t.can_state and s in ("instantiated", "init", "step", "terminated") and len(self.states) < 4:
            c.append(("getFMUstate", self.get_state, None))
        if t.can_state and self.step_states() and s == "step":
            c.append(("setFMUstate", self.set_state, None))
        if t.can_serialize and self.step_states() and s == "step":
            c.append(("serialize+deSerializeFMUstate", self.roundtrip_state, None))
        if s != "fatal":
            c.append(("reset", self.fmu.reset, "reset"))
        return c

    def illegal_calls(self):
        s, t, r = self.state, self.t, self.rng
        c = [
            ("getReal(unknown vr)", lambda: self.fmu.getReal([BAD_VR])),
            ("setReal(unknown vr)", lambda: self.fmu.setReal([BAD_VR], [1.0])),
        ]
        if t.outputs:
            vr = r.choice(t.outputs)
            if vr not in t.inputs and vr not in t.parameters:
                c.append((f"setReal(output {vr})", lambda vr=vr: self.fmu.setReal([vr], [1.0])))
        if s != "step":
            c.append(("doStep outside step mode", lambda: self.fmu.doStep(self.time, t.step)))
        if s != "init":
            c.append(("exitInitializationMode outside initialization", self.fmu.exitInitializationMode))
        if s != "instantiated":
            c.append(("enterInitializationMode twice", self.fmu.enterInitializationMode))
            c.append(("setupExperiment after instantiation", lambda: self.fmu.setupExperiment(startTime=0.0)))
        if s == "step":
            h = r.choice([0.0, -t.step, float("nan"), float("inf")])
            c.append((f"doStep(h={h})", lambda h=h: self.fmu.doStep(self.time, h)))
            off = r.choice([1.0, -1.0, 1000.0]) * max(t.step, 1e-3)
            c.append(("doStep from a wrong time", lambda off=off: self.fmu.doStep(self.time + off, t.step)))
        if t.can_serialize and s in ("instantiated", "init", "step", "terminated"):
            garbage = bytes(r.getrandbits(8) for _ in range(r.choice([0, 1, 7, 64, 4096])))
            c.append(("deSerializeFMUstate(garbage)", lambda g=garbage: self.track(self.fmu.deSerializeFMUstate(g))))
            if self.serialized:
                cut = self.serialized[: r.randrange(len(self.serialized))]
                c.append(("deSerializeFMUstate(truncated)", lambda c=cut: self.track(self.fmu.deSerializeFMUstate(c))))
        return c

    def track(self, state):
        self.states.append((state, None, None))

    def step_states(self):
        return [s for s in self.states if s[1] == "step"]

    def get_state(self):
        self.states.append((self.fmu.getFMUstate(), self.state, self.time))

    def set_state(self):
        handle, _, t = self.rng.choice(self.step_states())
        self.fmu.setFMUstate(handle)
        self.time = t

    def roundtrip_state(self):
        handle, mode, t = self.rng.choice(self.step_states())
        data = self.fmu.serializeFMUstate(handle)
        self.serialized = data
        self.states.append((self.fmu.deSerializeFMUstate(data), mode, t))

    def one(self):
        if self.state in ("error", "fatal"):
            # only a reset leaves the error state; a fatal instance is only freed
            if self.state == "error":
                if self.call("reset", self.fmu.reset, True) == 0:
                    self.after("reset")
            return self.state != "fatal"
        if self.rng.random() < ILLEGAL_PROBABILITY:
            name, f = self.rng.choice(self.illegal_calls())
            self.call(name, f, legal=False)
            return True
        name, f, effect = self.rng.choice(self.legal_calls())
        status = self.call(name, f, legal=True)
        if status == 2 and name.startswith("doStep"):
            self.state = "discarded"
        elif status <= 1:
            self.after(effect)
        return True

    def after(self, effect):
        if effect == "reset":
            self.state, self.time = "instantiated", 0.0
        elif isinstance(effect, tuple):
            self.time += effect[1]
        elif effect:
            self.state = effect

    def close(self):
        if self.state != "fatal":
            for handle, _, _ in self.states:
                try:
                    self.fmu.freeFMUstate(handle)
                except FMICallException:
                    pass
            self.fmu.freeInstance()


def run_sequence(target, seed, length):
    """Child side: one sequence; returns its counts."""
    rng = random.Random(seed)
    w = Walk(target, rng)
    for _ in range(length):
        if not w.one():
            break
    w.close()
    return {"calls": w.calls, "accepted_illegal": w.accepted_illegal}


def guarded(target, seed, length):
    """One sequence; a harness or fmpy exception is reported, not a crash."""
    try:
        return run_sequence(target, seed, length)
    except Exception as e:
        return {"calls": 0, "accepted_illegal": [], "error": f"{type(e).__name__}: {e}"}


def in_child(target, seeds, length):
    """Run sequences in one forked child; returns one result per seed, or a single
    {"crash"} / {"hang"} / {"error"} result for the whole batch."""
    r, wfd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        out = [guarded(target, seed, length) for seed in seeds]
        data = json.dumps(out).encode()
        while data:
            data = data[os.write(wfd, data):]
        os.close(wfd)
        os._exit(0)
    os.close(wfd)
    data, deadline = b"", time.monotonic() + SEQUENCE_TIMEOUT_S * len(seeds)
    while True:
        left = deadline - time.monotonic()
        ready, _, _ = select.select([r], [], [], max(left, 0))
        if not ready:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            os.close(r)
            return [{"hang": True, "calls": 0, "accepted_illegal": []}]
        chunk = os.read(r, 1 << 16)
        if not chunk:
            break
        data += chunk
    os.close(r)
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return [{"crash": signal.Signals(os.WTERMSIG(status)).name, "calls": 0, "accepted_illegal": []}]
    if not data or os.WEXITSTATUS(status) != 0:
        return [{"error": f"child exit status {os.WEXITSTATUS(status)}", "calls": 0, "accepted_illegal": []}]
    return json.loads(data)


def run_cases(target, cases, length):
    """(case, result) for each case: a batch in one child, or one child per case when the
    batch as a whole crashed, hung or failed."""
    outs = in_child(target, cases, length)
    if len(outs) == len(cases):
        return list(zip(cases, outs))
    return [(case, in_child(target, [case], length)[0]) for case in cases]


def fuzz(path, sequences, seed, length=30, batch=25):
    """Run `sequences` sequences of `path`, `batch` per child process; returns a summary."""
    target = Target(path)
    s = {"fmu": os.path.basename(str(path)), "sequences": 0, "calls": 0, "crashes": [], "hangs": [], "errors": [], "accepted_illegal": []}
    cases = [seed * 1_000_003 + i for i in range(sequences)]
    results = []
    for k in range(0, sequences, batch):
        results += run_cases(target, cases[k:k + batch], length)
    for case, out in results:
        s["sequences"] += 1
        s["calls"] += out["calls"]
        if "crash" in out:
            s["crashes"].append((case, out["crash"]))
        if out.get("hang"):
            s["hangs"].append(case)
        if "error" in out:
            s["errors"].append((case, out["error"]))
        s["accepted_illegal"] += [(case, a) for a in out["accepted_illegal"]]
    return s


def line(s):
    return (f"{s['fmu']}: {s['sequences']} sequences, {s['calls']} calls, {len(s['crashes'])} crashes, "
            f"{len(s['hangs'])} hangs, {len(s['errors'])} harness errors, {len(s['accepted_illegal'])} illegal calls accepted")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("fmus", nargs="+")
    p.add_argument("--sequences", type=int, default=300)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--length", type=int, default=30, help="calls per sequence")
    p.add_argument("--batch", type=int, default=25, help="sequences per child process")
    a = p.parse_args(argv)
    found = False
    for f in a.fmus:
        s = fuzz(f, a.sequences, a.seed, a.length, a.batch)
        print(line(s), flush=True)
        for kind in ("crashes", "hangs", "errors", "accepted_illegal"):
            for x in s[kind][:10]:
                print(f"  {kind}: {x}")
        found |= bool(s["crashes"] or s["hangs"] or s["errors"] or s["accepted_illegal"])
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
