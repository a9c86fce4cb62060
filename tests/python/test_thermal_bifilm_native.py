"""A thermal bifilm scene through Bifilm.fmu in fmpy equals the native `castfmu run`
bit for bit, its thermal outputs included (the same `IefgmSimulation::advance` and
output function on the same communication grid; the CSV round trip is exact).

The scene: the soft disk's box (coarse, 20 x 40) with heat — the right wall 100 K
above the liquid, a 0.02 s pre-heat — so the temperature, its buoyancy and the
heat-balance outputs all move.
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

CASTFMU = ROOT / "target" / "release" / "castfmu"
SCENE = """
model = "bifilm"
[mesh]
nx = 20
ny = 40
[solid]
rings = 3
youngs_modulus = 3000.0
[coupling]
mode = "elastic"
scheme = "implicit"
[physics]
thermal = true
[thermal]
preheat = 0.02
[thermal.right]
kind = "fixed"
temperature = 650.0
[numerics]
preset = "fast"
[run]
end = 0.01
[output]
interval = 0.002
"""
COLUMNS = [
    "solid.centroid_y",
    "solid.velocity_y",
    "fluid.max_speed",
    "solid.temperature",
    "thermal.heat_content",
    "thermal.wall_heat_flow_right",
    "thermal.advected_heat",
    "thermal.balance_residual",
]


def test_fmpy_thermal_bifilm_equals_native_run(bifilm_fmu, tmp_path):
    scene_path = tmp_path / "thermal.toml"
    scene_path.write_text(SCENE)
    out = tmp_path / "native"
    build = [str(CASTFMU)] if CASTFMU.is_file() else ["cargo", "run", "--release", "-q", "-p", "castfmu", "--"]
    subprocess.run(build + ["run", str(scene_path), "--out", str(out)], check=True, cwd=ROOT)
    native = read_csv(str(out / "history.csv"))

    scene = load_scene(scene_path)
    md = read_model_description(str(bifilm_fmu))
    values, skipped = start_values(scene, md)
    assert set(skipped) <= {"model", "output.interval"}, skipped
    result = simulate_fmu(
        str(bifilm_fmu),
        stop_time=float(native["time"][-1]),
        output_interval=float(scene["output.interval"]),
        start_values=values,
        output=COLUMNS,
    )
    assert len(result) == len(native), (len(result), len(native))
    for name in COLUMNS:
        np.testing.assert_array_equal(result[name], native[name], err_msg=name)
    # the heat moved: the hot wall heats the liquid; the disk, 5 mm from it, is still
    # at T0 (the heat penetrates sqrt(alpha t) = 0.7 mm in 0.03 s) to SUPG's 1e-5 K
    assert native["thermal.wall_heat_flow_right"][-1] > 0.0
    assert native["thermal.heat_content"][-1] > native["thermal.heat_content"][0]
    assert abs(native["solid.temperature"][-1] - 550.0) < 1e-3
    assert np.all(native["thermal.balance_residual"] < 1e-9)
