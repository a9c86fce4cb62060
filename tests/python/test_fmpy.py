"""Casting.fmu in fmpy, the reference Python FMI master: it validates, loads and runs."""

import math

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv, write_csv
from fmpy.validation import validate_fmu


def test_validate_reports_no_problem(casting_fmu):
    problems = validate_fmu(str(casting_fmu))
    assert problems == [], "fmpy validate found:\n" + "\n".join(problems)


def test_description_is_cosimulation_casting(casting_fmu):
    md = read_model_description(str(casting_fmu))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None
    assert md.coSimulation.modelIdentifier == "Casting"
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert not md.coSimulation.needsExecutionTool
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert outputs, "the FMU declares outputs"
    for v in md.modelVariables:
        if v.type == "Real" and v.causality in ("output", "parameter"):
            assert v.unit is not None or v.declaredType is not None or v.description, v.name


def _short_run(fmu, stop_time, step):
    return simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        stop_time=stop_time,
        output_interval=step,
        validate=True,
    )


def test_short_simulation_gives_finite_outputs(casting_fmu, tmp_path):
    md = read_model_description(str(casting_fmu))
    # A few communication steps of the default experiment (or 10 s).
    exp = md.defaultExperiment
    stop = 10.0
    step = exp.stepSize if exp is not None and exp.stepSize else 1.0
    step = min(float(step), stop / 4)
    result = _short_run(casting_fmu, stop, step)
    assert math.isclose(result["time"][-1], stop, rel_tol=0, abs_tol=1e-9 * stop)
    assert len(result) >= 5
    for name in result.dtype.names:
        column = result[name]
        assert np.all(np.isfinite(column)), f"{name} has non-finite values"

    # fmpy's own CSV round trip works on the Real scalar outputs (the layout castfmu
    # run writes). Left out: booleans (written as `False`, which fmpy's reader cannot
    # parse) and names with commas such as `window.T[0,1]` (its reader splits the
    # header on every comma; castfmu's CSV writer refuses such names).
    reals = [
        n for n in result.dtype.names[1:] if result.dtype[n] == np.float64 and "," not in n
    ]
    assert reals
    csv = tmp_path / "fmpy.csv"
    write_csv(str(csv), result, columns=reals)
    back = read_csv(str(csv))
    assert list(back.dtype.names) == ["time"] + reals
    for name in back.dtype.names:
        assert np.array_equal(back[name], result[name]), name


def test_two_runs_are_identical(casting_fmu):
    # The model is deterministic: a second instance in the same process (fmpy unloads
    # and reloads the library) gives bit-identical results.
    a = _short_run(casting_fmu, 4.0, 1.0)
    b = _short_run(casting_fmu, 4.0, 1.0)
    for name in a.dtype.names:
        assert np.array_equal(a[name], b[name]), name
