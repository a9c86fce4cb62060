#!/usr/bin/env python3
"""The run of tests/c/master.c through fmpy: the same calls in the same order, the same output.

    fmpy_master.py FMU_DIR STEP_SIZE [NAME=VALUE]...

FMU_DIR is the unzipped FMU the C master ran (the same library file). fmpy's FMU2Slave
instantiates, sets each parameter, sets up (no tolerance, start 0, no stop time),
initialises, takes 10 steps of STEP_SIZE from t = 0 (t = (k - 1) * STEP_SIZE, as the C
master computes it) saving the FMU state and its serialized form after step 5, replays
steps 6 to 10 from the saved state and from the deserialized one, frees both states,
terminates and frees the instance. Each output is printed after every step as
`PHASE STEP NAME VALUE` (a Real as its 16-hex-digit IEEE 754 bit pattern), in
modelDescription order: tests/tests/c_master.rs compares the two texts byte for byte.
A log message of any status but fmi2OK, or a failing call, ends the run with exit code 1.
"""

import ctypes
import struct
import sys

from fmpy import read_model_description
from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

STEPS = 10
SAVE_AFTER = 5
PROBLEMS = []


def _logger(_env, instance_name, status, category, message):
    name = instance_name.decode("utf-8", "replace") if instance_name else "?"
    cat = category.decode("utf-8", "replace") if category else "?"
    text = message.decode("utf-8", "replace") if message else ""
    print(f"[{name}] status {status} {cat}: {text}", file=sys.stderr)
    if status != 0:
        PROBLEMS.append(text)


def _callbacks():
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(_logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    # fmpy's proxy formats the variadic message before it reaches the Python logger.
    from fmpy.logging import addLoggerProxy

    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks


def _bits(x):
    return "%016x" % struct.unpack("<Q", struct.pack("<d", x))[0]


def _parameter(slave, variables, assignment):
    name, sep, text = assignment.partition("=")
    if not sep or name not in variables:
        sys.exit(f"fmpy_master: not NAME=VALUE of a declared variable: {assignment}")
    v = variables[name]
    if v.type == "Real":
        slave.setReal([v.valueReference], [float(text)])
    elif v.type == "Integer":
        slave.setInteger([v.valueReference], [int(text)])
    elif v.type == "Boolean" and text in ("true", "false"):
        slave.setBoolean([v.valueReference], [text == "true"])
    else:
        sys.exit(f"fmpy_master: {name}: only Real, Integer and Boolean (true/false) are set here")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    fmu_dir, h = argv[1], float(argv[2])
    md = read_model_description(fmu_dir)
    variables = {v.name: v for v in md.modelVariables}
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    reals = [v for v in outputs if v.type == "Real"]
    integers = [v for v in outputs if v.type == "Integer"]
    booleans = [v for v in outputs if v.type == "Boolean"]
    lines = []

    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=fmu_dir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="c_master",
    )
    callbacks = _callbacks()
    slave.instantiate(visible=False, callbacks=callbacks, loggingOn=False)
    for assignment in argv[3:]:
        _parameter(slave, variables, assignment)
    slave.setupExperiment(tolerance=None, startTime=0.0, stopTime=None)
    slave.enterInitializationMode()
    slave.exitInitializationMode()

    def record(phase, step):
        if reals:
            for v, x in zip(reals, slave.getReal([v.valueReference for v in reals])):
                lines.append(f"{phase} {step} {v.name} {_bits(x)}")
        if integers:
            for v, x in zip(integers, slave.getInteger([v.valueReference for v in integers])):
                lines.append(f"{phase} {step} {v.name} {x}")
        if booleans:
            for v, x in zip(booleans, slave.getBoolean([v.valueReference for v in booleans])):
                lines.append(f"{phase} {step} {v.name} {x}")

    def steps(phase, first, last):
        for k in range(first, last + 1):
            slave.doStep((k - 1) * h, h, noSetFMUStatePriorToCurrentPoint=False)
            record(phase, k)

    record("init", 0)
    steps("run", 1, SAVE_AFTER)
    saved = slave.getFMUstate()
    serialized = slave.serializeFMUstate(saved)
    steps("run", SAVE_AFTER + 1, STEPS)
    slave.setFMUstate(saved)
    steps("replay", SAVE_AFTER + 1, STEPS)
    restored = slave.deSerializeFMUstate(serialized)
    slave.setFMUstate(restored)
    steps("deserialized", SAVE_AFTER + 1, STEPS)
    slave.freeFMUstate(saved)
    slave.freeFMUstate(restored)
    slave.terminate()
    slave.freeInstance()

    if PROBLEMS:
        sys.exit("fmpy_master: the FMU logged: " + "; ".join(PROBLEMS))
    sys.stdout.write("".join(line + "\n" for line in lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
