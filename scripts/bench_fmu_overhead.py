#!/usr/bin/env python3
"""What running the A356 plate through Casting.fmu in fmpy costs against the native solver.

Native: the median wall time of the balanced preset from `castfmu bench plate` (the
solver alone, communication step 2 s). FMU: the same plate, same presets and
communication step, stepped by fmpy (a) with `simulate_fmu` as a user calls it
(unzip, load, instantiate, record the outputs) and (b) the stepping loop alone
(fmi2DoStep + fmi2GetReal of the probe outputs). Medians over --repeats runs.

    .venv/bin/python scripts/bench_fmu_overhead.py
"""

import argparse
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import load_scene, start_values  # noqa: E402

SCENE = ROOT / "scenes" / "a356-plate-thermal.toml"
FMU = ROOT / "target" / "fmu" / "Casting.fmu"
STEP = 2.0
STOP = 516.0  # the balanced plate is fully solid at 514 s: the next point of the 2 s grid


def native_median():
    out = subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "castfmu", "--", "bench", "plate"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    row = re.search(r"^balanced\s+\S+\s+\S+\s+\S+\s+(\S+)", out, re.MULTILINE)
    if row is None:
        sys.exit("no balanced row in `castfmu bench plate`:\n" + out)
    return float(row.group(1)), out


def loop_only(values, md):
    tmp = extract(str(FMU))
    try:
        vrs = {v.name: v for v in md.modelVariables}
        slave = FMU2Slave(guid=md.guid, unzipDirectory=tmp,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
        slave.instantiate()
        for name, value in values.items():
            v = vrs[name]
            if v.type == "Real":
                slave.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                slave.setBoolean([v.valueReference], [bool(value)])
        outputs = [v.valueReference for v in md.modelVariables
                   if v.causality == "output" and v.type == "Real"]
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        t, wall = 0.0, time.perf_counter()
        n = round(STOP / STEP)
        for k in range(n):
            slave.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
            slave.getReal(outputs)
        wall = time.perf_counter() - wall
        slave.terminate()
        slave.freeInstance()
        return wall
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    md = read_model_description(str(FMU))
    values, _ = start_values(load_scene(SCENE), md)
    native, table = native_median()
    full, loop = [], []
    for _ in range(args.repeats):
        wall = time.perf_counter()
        simulate_fmu(str(FMU), stop_time=STOP, output_interval=STEP, start_values=values)
        full.append(time.perf_counter() - wall)
        loop.append(loop_only(values, md))
    full_m, loop_m = statistics.median(full), statistics.median(loop)
    print(table)
    print(f"plate, balanced preset, to {STOP:g} s in {STEP:g} s communication steps "
          f"(medians of {args.repeats}):")
    print(f"  native solver (castfmu bench plate)   {native:8.3f} s")
    print(f"  fmpy stepping loop (doStep + getReal) {loop_m:8.3f} s   ratio {loop_m / native:5.3f}")
    print(f"  fmpy simulate_fmu (unzip, load, ...)  {full_m:8.3f} s   ratio {full_m / native:5.3f}")


if __name__ == "__main__":
    main()
