"""Hydrogen porosity through Casting.fmu in fmpy (PHYSICS.md (2.5)-(2.12), issue 5).

1. The 0.25 cc/100g porous casting (scenes/a356-porosity-025.toml, fast preset)
   through fmpy equals the native `castfmu run` of the same scene: every column the
   native probes.csv shares with the FMU's outputs (the thermal and flow series and
   probe.porosity, probe.pore_diameter, casting.porosity) agrees to 1e-9 relative (the
   bound of the plate comparisons; the same deterministic step runs behind both), and
   the other porosity outputs are consistent: the probe starts at the nominal
   hydrogen, the casting ends with pores, 0 <= casting.porosity <= casting.max_porosity.
2. The bifilm feedback through fmpy's input table: with no inclusions (n0 = 0) the
   plate has no pore at all, and origins sent through the cumulative `origin.density`
   make pores.
3. A decreasing `origin.density` is refused through the C API with fmi2Error, the
   logged message naming the variable and the density already applied.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import load_scene, start_values  # noqa: E402

SCENE = ROOT / "scenes" / "a356-porosity-025.toml"
CASTFMU = ROOT / "target" / "release" / "castfmu"
POROSITY = (
    "probe.porosity",
    "probe.pore_diameter",
    "probe.hydrogen",
    "casting.porosity",
    "casting.max_porosity",
    "casting.pore_hydrogen",
)
# Columns the native probes.csv of a porous scene has (master/src/run/casting.rs SERIES and
# PORE_SERIES); at least these are compared.
NATIVE = (
    "probe.T",
    "probe.liquid_fraction",
    "casting.solid_fraction",
    "probe.v",
    "probe.porosity",
    "probe.pore_diameter",
    "casting.porosity",
)


def fmu_values(md):
    values, _ = start_values(load_scene(SCENE), md)
    values["preset"] = 0  # fast, as the native run's --preset
    return values


def test_fmpy_porous_casting_equals_native_run(casting_fmu, tmp_path):
    out = tmp_path / "native"
    build = [str(CASTFMU)] if CASTFMU.is_file() else ["cargo", "run", "--release", "-q", "-p", "castfmu", "--"]
    subprocess.run(build + ["run", str(SCENE), "--preset", "fast", "--out", str(out)], check=True, cwd=ROOT)
    native = read_csv(str(out / "probes.csv"))

    md = read_model_description(str(casting_fmu))
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    values = fmu_values(md)
    assert values.get("physics.porosity") is True
    common = [n for n in native.dtype.names if n in outputs]
    assert set(NATIVE) <= set(common), common
    result = simulate_fmu(
        str(casting_fmu),
        stop_time=float(native["time"][-1]),
        output_interval=float(load_scene(SCENE)["output.interval"]),
        start_values=values,
        output=sorted(set(common) | set(POROSITY)),
    )
    assert len(result) == len(native), (len(result), len(native))
    for name in common:
        np.testing.assert_allclose(result[name], native[name], rtol=1e-9, atol=1e-15, err_msg=name)
    assert native["casting.solid_fraction"][-1] == 1.0
    # The melt starts at the nominal hydrogen: cc/100g -> mass fraction -> cc/100g
    # round-trips to a few ulp.
    c0 = load_scene(SCENE)["alloy.h.c0"]
    assert abs(result["probe.hydrogen"][0] - c0) < 1e-12 * c0
    for name in POROSITY:
        assert np.all(np.isfinite(result[name])), name
        assert np.all(result[name] >= 0.0), name
    assert result["casting.porosity"][-1] > 0.0
    assert result["casting.pore_hydrogen"][-1] > 0.0
    assert np.all(result["casting.porosity"] <= result["casting.max_porosity"])


def short_plate(casting_fmu, stop_time=160.0):
    """The porous casting without inclusions, 160 s (the window solidifies by then)."""
    md = read_model_description(str(casting_fmu))
    values = fmu_values(md)
    values["porosity.n0"] = 0.0
    return dict(
        filename=str(casting_fmu),
        stop_time=stop_time,
        output_interval=4.0,
        start_values=values,
        output=list(POROSITY),
    )


def origin_input(times, densities, x=0.011, y=0.056):
    """fmpy's input table: the point and the cumulative origin density (1/m3)."""
    table = np.array(
        [(t, x, y, d) for t, d in zip(times, densities)],
        dtype=[("time", np.float64), ("origin.x", np.float64), ("origin.y", np.float64), ("origin.density", np.float64)],
    )
    return table


def test_origins_sent_through_the_input_make_the_only_pores(casting_fmu):
    args = short_plate(casting_fmu)
    without = simulate_fmu(**args)
    # n0 = 0: no inclusion, no pore, however supersaturated the melt.
    assert np.all(without["casting.porosity"] == 0.0)
    assert np.all(without["casting.pore_hydrogen"] == 0.0)
    # 1e11 per m3 sent in two parts before the cell is mushy.
    with_origins = simulate_fmu(**args, input=origin_input([0.0, 8.0, 8.0, 20.0, 20.0], [0.0, 0.0, 5e10, 5e10, 1e11]))
    assert with_origins["casting.porosity"][-1] > 0.0
    assert with_origins["casting.pore_hydrogen"][-1] > 0.0
    # One cell holds every pore: the casting's largest fraction is that cell's.
    assert with_origins["casting.max_porosity"][-1] > with_origins["casting.porosity"][-1]


def test_a_decreasing_origin_density_is_an_fmi_error_naming_it(casting_fmu):
    messages = []

    def logger(component, instance_name, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    args = short_plate(casting_fmu, stop_time=40.0)
    with pytest.raises(Exception):
        simulate_fmu(
            **args,
            input=origin_input([0.0, 8.0, 8.0, 12.0, 12.0], [0.0, 0.0, 1e11, 1e11, 5e10]),
            debug_logging=True,
            logger=logger,
        )
    refusal = [m for m in messages if "origin.density" in m and "already been added" in m]
    assert refusal, messages[-5:]
    assert "1e11" in refusal[0], refusal[0]
