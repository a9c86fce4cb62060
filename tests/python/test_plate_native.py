"""The A356 plate through Casting.fmu in fmpy equals the native `castfmu run`.

The FMU's fmi2DoStep and `castfmu run` call the same `CastingSimulation::advance` on the
same communication grid (the scene's output.interval), so the probe temperatures agree
to rounding; 1e-9 relative is the issue's bound (an fmpy communication point that
differs from the native one by an ulp changes the sub-step by an ulp, ~1e-16).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import load_scene, start_values  # noqa: E402

SCENE = ROOT / "scenes" / "a356-plate-thermal.toml"
CASTFMU = ROOT / "target" / "release" / "castfmu"


def test_fmpy_plate_equals_native_run(casting_fmu, tmp_path):
    out = tmp_path / "native"
    build = [str(CASTFMU)] if CASTFMU.is_file() else ["cargo", "run", "--release", "-q", "-p", "castfmu", "--"]
    subprocess.run(build + ["run", str(SCENE), "--out", str(out)], check=True, cwd=ROOT)
    native = read_csv(str(out / "probes.csv"))

    scene = load_scene(SCENE)
    md = read_model_description(str(casting_fmu))
    values, _ = start_values(scene, md)
    stop = float(native["time"][-1])
    result = simulate_fmu(
        str(casting_fmu),
        stop_time=stop,
        output_interval=float(scene["output.interval"]),
        start_values=values,
        output=["probe.T", "probe.liquid_fraction", "casting.solid_fraction"],
    )
    assert len(result) == len(native), (len(result), len(native))
    np.testing.assert_allclose(result["time"], native["time"], rtol=1e-12)
    for name in ("probe.T", "probe.liquid_fraction", "casting.solid_fraction"):
        np.testing.assert_allclose(result[name], native[name], rtol=1e-9, atol=1e-12, err_msg=name)
    # the run really solidified the plate (the comparison covers the whole history)
    assert native["casting.solid_fraction"][-1] == 1.0
