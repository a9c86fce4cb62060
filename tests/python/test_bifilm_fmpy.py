"""Bifilm.fmu in fmpy, the reference Python FMI master: it validates, loads and runs."""

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

# A quick configuration: the fast preset on an 11 x 21 box, a 37-particle disk.
QUICK = {"numerics.preset": 0, "mesh.nx": 11, "mesh.ny": 21, "solid.rings": 3}


def test_validate_reports_no_problem(bifilm_fmu):
    problems = validate_fmu(str(bifilm_fmu))
    assert problems == [], "fmpy validate found:\n" + "\n".join(problems)


def test_description_is_cosimulation_bifilm_with_the_far_field_grid(bifilm_fmu):
    md = read_model_description(str(bifilm_fmu))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "Bifilm"
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    # farfield.u, farfield.v and farfield.T on 11 x 21 points
    assert len(inputs) == 3 * 11 * 21
    assert {v.name for v in inputs} >= {"farfield.u[1,1]", "farfield.v[11,21]", "farfield.T[6,11]"}
    names = {v.name for v in md.modelVariables if v.causality == "output"}
    assert {"solid.centroid_y", "solid.velocity_y", "solid.area_change", "solver.substeps"} <= names


def test_a_short_run_falls_and_stays_finite(bifilm_fmu):
    result = simulate_fmu(
        str(bifilm_fmu),
        stop_time=0.01,
        output_interval=0.002,
        start_values=QUICK,
        output=["solid.centroid_y", "solid.velocity_y", "solid.area_change", "solver.substeps"],
    )
    assert len(result) == 6
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    # the disk (rho_s 12000 in rho_f 8800) starts to fall
    assert result["solid.velocity_y"][-1] < 0.0
    assert result["solid.centroid_y"][-1] < result["solid.centroid_y"][0]
    assert result["solver.substeps"][-1] >= 5
