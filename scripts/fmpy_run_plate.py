#!/usr/bin/env python3
"""Run a castfmu scene through Casting.fmu in fmpy, the way an FMI user would.

Every key of a scene file is also an FMU parameter of the same dotted name
(`boundary.bottom.htc`, `alloy.k_l`, ...), so the scene's values become start values.
Writes the probe time series in fmpy's CSV layout (the layout `castfmu run` writes).

    .venv/bin/python scripts/fmpy_run_plate.py                      # the A356 plate
    .venv/bin/python scripts/fmpy_run_plate.py scenes/stefan.toml --stop 100 --out out/stefan-fmu.csv
"""

import argparse
import sys
import time
from pathlib import Path

from fmpy import read_model_description, simulate_fmu
from fmpy.util import write_csv

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import load_scene, start_values  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default=ROOT / "scenes" / "a356-plate-thermal.toml", type=Path)
    parser.add_argument("--fmu", default=ROOT / "target" / "fmu" / "Casting.fmu", type=Path)
    parser.add_argument("--stop", type=float, help="stop time (s) [default: the scene's time.end]")
    parser.add_argument("--interval", type=float, help="communication step (s) [default: the FMU's]")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "a356-plate-thermal-fmu" / "probes.csv")
    args = parser.parse_args()

    if not args.fmu.is_file():
        sys.exit(f"{args.fmu} is missing: run `cargo run --release -p castfmu -- pack` first")
    scene = load_scene(args.scene)
    md = read_model_description(str(args.fmu))
    start_values_, skipped = start_values(scene, md)
    if skipped:
        print("scene keys that are not FMU parameters (left to the FMU):", ", ".join(skipped))

    stop = args.stop if args.stop is not None else float(scene.get("time.end", 100.0))
    exp = md.defaultExperiment
    interval = args.interval or (exp.stepSize if exp is not None and exp.stepSize else 1.0)
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.name.startswith("probe.")]

    wall = time.perf_counter()
    result = simulate_fmu(
        str(args.fmu),
        stop_time=stop,
        output_interval=float(interval),
        start_values=start_values_,
        output=outputs or None,
    )
    wall = time.perf_counter() - wall

    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(str(args.out), result)
    print(f"simulated {result['time'][-1]:g} s in {wall:.2f} s wall through {args.fmu.name}")
    for name in result.dtype.names[1:]:
        print(f"  {name} at the end: {result[name][-1]:.6g}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
