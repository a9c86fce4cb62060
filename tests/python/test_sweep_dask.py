"""scripts/sweep_dask.py: parameter sweeps on Dask distributed (issue 17).

1. Four runs of the thermal plate on a LocalCluster of two workers: a row per run, each
   equal bit for bit to a single fmpy run of the same point (`simulate_fmu` of the
   packed FMU in this process, with the scene's start values): the worker runs the same
   FMU binary through the same calls, and the CSV holds repr(float), which reads back to
   the same double.
2. A bad parameter value (a negative heat-transfer coefficient) fails alone: its row
   says `failed` with the FMU's message naming the parameter, the others are ok.
3. --resume keeps the rows already done (byte for byte) and runs only the new points.
4. A worker killed in the middle of a run leaves a complete table: the scheduler runs
   the task again on a live (or restarted) worker, which gets the FMU through the
   plugin, and the row equals the single run.
5. Bifilm.fmu from a bifilm scene's `model`; bad input is refused before any run,
   naming the key and what would be right.
"""

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "sweep_dask.py"
PYTHON = sys.executable
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import load_scene, start_values  # noqa: E402

PLATE = ROOT / "scenes" / "a356-plate-thermal.toml"
POROUS = ROOT / "scenes" / "a356-porosity-025.toml"
DISK = ROOT / "scenes" / "bifilm-rigid-disk.toml"
STOP = 20.0  # s of the plate: a few seconds of wall per run at the fast preset


def sweep(out, *args, scene=PLATE, check=True):
    cmd = [PYTHON, str(SCRIPT), str(scene), "--out", str(out), *args]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    if check and done.returncode != 0:
        pytest.fail(f"{cmd} failed:\n{done.stdout}\n{done.stderr}")
    return done


def read_rows(out):
    with open(Path(out) / "sweep.csv", newline="") as f:
        return list(csv.DictReader(f))


def single_run(fmu, scene, values, stop, interval, outputs):
    """The fmpy single run of one point: the scene's start values, then the point's."""
    md = read_model_description(str(fmu))
    start, _ = start_values(load_scene(scene), md)
    start.update(values)
    result = simulate_fmu(str(fmu), stop_time=stop, output_interval=interval, start_values=start, output=outputs)
    return result[-1]


def assert_row_equals_single_run(row, fmu, scene, values, interval):
    outputs = [c for c in row if c.startswith(("casting.", "solid.", "fluid.", "flow.", "coupling.", "solver."))]
    assert outputs, row
    last = single_run(fmu, scene, values, float(row["time"]), interval, outputs)
    for name in outputs:
        expected = last[name]
        if isinstance(expected, (bool, np.bool_)):
            assert row[name] == ("true" if expected else "false"), name
        else:
            got = float(row[name])
            # Bit for bit: the same double (NaN only where the FMU answers NaN).
            assert got == expected or (np.isnan(got) and np.isnan(expected)), (name, got, expected)


def test_four_runs_on_two_workers_equal_single_fmpy_runs(casting_fmu, tmp_path):
    out = tmp_path / "four"
    done = sweep(
        out,
        "--local", "2",
        "--preset", "fast",
        "--stop", str(STOP),
        "--param", "boundary.bottom.htc=1500,3000",
        "--param", "initial.temperature=950,960",
        "--fmu-dir", str(casting_fmu.parent),
    )
    assert "4 runs" in done.stdout, done.stdout
    rows = read_rows(out)
    assert sorted(int(r["run"]) for r in rows) == [0, 1, 2, 3]
    assert all(r["status"] == "ok" and r["error"] == "" for r in rows), rows
    # The product: the last --param fastest.
    by_run = {int(r["run"]): r for r in rows}
    assert [(by_run[k]["boundary.bottom.htc"], by_run[k]["initial.temperature"]) for k in range(4)] == [
        ("1500", "950"), ("1500", "960"), ("3000", "950"), ("3000", "960")
    ]
    # Both workers took part (two processes, four runs of equal cost).
    assert len({r["worker"] for r in rows}) == 2, [r["worker"] for r in rows]
    for r in rows:
        assert float(r["time"]) == STOP
        point = {"preset": 0, "boundary.bottom.htc": float(r["boundary.bottom.htc"]),
                 "initial.temperature": float(r["initial.temperature"])}
        assert_row_equals_single_run(r, casting_fmu, PLATE, point, 2.0)
    # The runs differ: the hotter melt holds more enthalpy at 20 s.
    assert float(by_run[1]["casting.enthalpy"]) > float(by_run[0]["casting.enthalpy"])


def test_a_bad_value_fails_alone_and_resume_runs_only_new_points(casting_fmu, tmp_path):
    out = tmp_path / "resume"
    common = ["--local", "2", "--preset", "fast", "--stop", "6", "--fmu-dir", str(casting_fmu.parent)]
    sweep(out, *common, "--param", "boundary.bottom.htc=-5,3000")
    rows = {r["boundary.bottom.htc"]: r for r in read_rows(out)}
    assert rows["3000"]["status"] == "ok", rows["3000"]
    bad = rows["-5"]
    assert bad["status"] == "failed", bad
    # The FMU's own message: the key, the value and the legal range.
    assert "boundary.bottom.htc" in bad["error"] and "-5" in bad["error"], bad["error"]
    before = (out / "sweep.csv").read_text()

    # Without --resume an existing table is not overwritten.
    again = sweep(out, *common, "--param", "boundary.bottom.htc=-5,3000", check=False)
    assert again.returncode != 0 and "--resume" in again.stderr, again.stderr

    done = sweep(out, *common, "--param", "boundary.bottom.htc=-5,3000,1500", "--resume")
    assert "2 already done, 1 to run" in done.stderr, done.stderr
    after = (out / "sweep.csv").read_text()
    assert after.startswith(before), "the rows already done are kept as they were"
    rows = read_rows(out)
    assert len(rows) == 3 and [r["boundary.bottom.htc"] for r in rows].count("1500") == 1
    assert_row_equals_single_run(
        next(r for r in rows if r["boundary.bottom.htc"] == "1500"),
        casting_fmu, PLATE, {"preset": 0, "boundary.bottom.htc": 1500.0}, 2.0,
    )
    # Another sweep's table is refused by --resume.
    other = sweep(out, *common, "--param", "initial.temperature=950", "--resume", check=False)
    assert other.returncode != 0 and "other columns" in other.stderr, other.stderr


def test_a_worker_killed_mid_sweep_leaves_a_complete_table(casting_fmu, tmp_path):
    from distributed import Client, LocalCluster

    out = tmp_path / "killed"
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    try:
        cmd = [PYTHON, str(SCRIPT), str(POROUS), "--out", str(out), "--scheduler", cluster.scheduler_address,
               "--preset", "fast", "--param", "porosity.alpha=1,2,4", "--fmu-dir", str(casting_fmu.parent)]
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # Wait until a run has been executing on a worker for a while, then kill that
        # worker's process (SIGKILL: no goodbye to the scheduler).
        victim, deadline = None, time.time() + 120
        while victim is None and time.time() < deadline and proc.poll() is None:
            busy = {w: tasks for w, tasks in client.processing().items() if tasks}
            if busy:
                worker, keys = next(iter(busy.items()))
                time.sleep(1.0)  # a run is ~5 s: inside simulate_fmu now
                if worker in client.processing() and set(keys) & set(client.processing()[worker]):
                    victim, killed_keys = client.run(os.getpid, workers=[worker])[worker], keys
            else:
                time.sleep(0.1)
        assert victim is not None, "no run was caught executing"
        os.kill(victim, signal.SIGKILL)
        stdout, stderr = proc.communicate(timeout=600)
        assert proc.returncode == 0, stderr
        # The killed run was given to a worker twice (processing, worker lost, processing).
        story = client.story(*killed_keys)
        assert sum(1 for event in story if event[2] == "processing") >= 2, story
    finally:
        client.close()
        cluster.close()
    rows = read_rows(out)
    assert sorted(r["porosity.alpha"] for r in rows) == ["1", "2", "4"], rows
    assert all(r["status"] == "ok" for r in rows), [(r["status"], r["error"]) for r in rows]
    killed = [r for r in rows if f"-{r['run']}" == killed_keys[0][-len(r["run"]) - 1:]]
    assert len(killed) == 1, (killed_keys, rows)
    # The run that was killed, run again elsewhere, equals the single fmpy run.
    assert_row_equals_single_run(killed[0], casting_fmu, POROUS,
                                 {"preset": 0, "porosity.alpha": float(killed[0]["porosity.alpha"])}, 2.0)


def test_a_bifilm_scene_sweeps_bifilm_fmu(bifilm_fmu, tmp_path):
    out = tmp_path / "disk"
    sweep(out, "--local", "1", "--preset", "fast", "--stop", "0.005", "--param", "solid.density=12000,14000",
          "--fmu-dir", str(bifilm_fmu.parent), scene=DISK)
    rows = sorted(read_rows(out), key=lambda r: int(r["run"]))
    assert [r["status"] for r in rows] == ["ok", "ok"], rows
    assert "solid.velocity_y" in rows[0] and "casting.enthalpy" not in rows[0]
    # The denser disk falls faster.
    assert float(rows[1]["solid.velocity_y"]) < float(rows[0]["solid.velocity_y"]) < 0.0
    interval = float(load_scene(DISK)["output.interval"])
    assert_row_equals_single_run(rows[1], bifilm_fmu, DISK, {"numerics.preset": 0, "solid.density": 14000.0}, interval)


@pytest.mark.parametrize(
    "param, needle",
    [
        ("boundary.bottom.htcc=1,2", "not a parameter of Casting.fmu; did you mean boundary.bottom.htc"),
        ("boundary.bottom.htc=1,abc", "`abc` is not a number"),
        ("boundary.bottom.kind=convective,cold", "`cold` is not one of insulated, fixed, convective"),
        ("boundary.bottom.htc=", "empty value"),
        ("boundary.bottom.htc", "write KEY=v1,v2"),
    ],
)
def test_bad_input_is_refused_before_any_run(casting_fmu, tmp_path, param, needle):
    done = sweep(tmp_path / "bad", "--param", param, "--fmu-dir", str(casting_fmu.parent), check=False)
    assert done.returncode != 0 and needle in done.stderr, done.stderr
    assert not (tmp_path / "bad" / "sweep.csv").exists()


def test_rows_equal_castfmu_sweep_bit_for_bit(casting_fmu, tmp_path):
    """The pore model's grid through `castfmu sweep` (native, to complete solidification)
    and through sweep_dask.py (Casting.fmu, to the first communication point fully
    solid): f_P and the largest porosity are the same doubles. `castfmu sweep` writes
    17 significant digits, which identify a double."""
    castfmu = ROOT / "target" / "release" / "castfmu"
    build = [str(castfmu)] if castfmu.is_file() else ["cargo", "run", "--release", "-q", "-p", "castfmu", "--"]
    scene = POROUS
    native_out = tmp_path / "native"
    subprocess.run(build + ["sweep", str(scene), "--d0", "1.5e-6,3e-6", "--preset", "fast", "--out", str(native_out)],
                   check=True, cwd=ROOT, capture_output=True)
    with open(native_out / "sweep.csv", newline="") as f:
        native = {float(r["d0 (µm)"]): r for r in csv.DictReader(f)}
    out = tmp_path / "dask"
    sweep(out, "--local", "2", "--preset", "fast", "--param", "porosity.d0=1.5e-6,3e-6",
          "--fmu-dir", str(casting_fmu.parent), scene=scene)
    rows = read_rows(out)
    assert len(rows) == 2 and all(r["status"] == "ok" for r in rows), rows
    for r in rows:
        n = next(v for d0, v in native.items() if abs(d0 - 1e6 * float(r["porosity.d0"])) < 1e-9)
        assert r["casting.fully_solid"] == "true"
        assert float(r["casting.porosity"]) == float(n["f_P"]), (r["casting.porosity"], n["f_P"])
        assert float(r["casting.max_porosity"]) == float(n["max porosity"])
        assert float(r["casting.porosity"]) > 0.0
