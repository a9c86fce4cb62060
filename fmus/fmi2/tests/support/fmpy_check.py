"""Drives the example FMU (tests/fmpy.rs packs it) through fmpy, a real FMI master.

argv: the FMU directory (binaries/, modelDescription.xml, documentation/) and the
path of the .fmu to write. Prints one line per check and "ALL OK" at the end.
"""
import math
import os
import sys
import zipfile

from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

directory, fmu = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
    for root, _, files in os.walk(directory):
        for f in files:
            path = os.path.join(root, f)
            z.write(path, os.path.relpath(path, directory))

problems = validate_fmu(fmu)
assert not problems, problems
print("validate: no problems")

# fmpy's simulate: start values, default experiment, unload at the end.
h = 30.0
result = simulate_fmu(fmu, stop_time=100.0, output_interval=1.0, start_values={"surface.h": h})
tau = 0.5 * 900.0 / (h * 0.01)
error = max(abs(T - (300.0 + 300.0 * math.exp(-t / tau))) for t, T in zip(result["time"], result["body.T"]))
# Exact exponential per sub-step: rounding only (~200 sub-steps, each ~1e-13 K).
assert error < 1e-9, error
print(f"simulate: {len(result)} rows, max |T - analytic| = {error:.3g} K")

md = read_model_description(fmu)
unzipped = extract(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
for cycle in range(20):
    # FMU2Slave loads the library; freeInstance unloads it again.
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="cooling", instanceName=f"c{cycle}")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1.0)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    s.doStep(1.0, 2.5)
    first = s.getReal([vr["body.T"], vr["body.Q"]])
    s.setFMUstate(s.deSerializeFMUstate(blob))
    s.doStep(1.0, 2.5)
    again = s.getReal([vr["body.T"], vr["body.Q"]])
    assert first == again, (first, again)
    try:
        s.doStep(10.0, 1.0)  # wrong communication point
        raise AssertionError("wrong communication point accepted")
    except Exception as e:
        assert "status 3" in str(e), e
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1.0)
    s.terminate()
    s.freeInstance()
print("20 load/instantiate/serialize/reset/free/unload cycles: continuation equal")
print("ALL OK")
