"""scripts/fmpy_chain.py (the chain in Python, through fmpy) equals `castfmu couple`.

Both masters drive the same Casting.fmu and Bifilm.fmu binaries (copied to one
directory first, so that a rebuild while the test runs cannot give them different
ones) with the same sequence of FMI calls: the same parameters in the same order, the
same communication points (the same float arithmetic of the step planning), the same
window placements, reads, far-field writes, state saves and origin requests. So every
value agrees bit for bit; the test's bound is the 1e-9 relative of the other
native-vs-fmpy tests, and it prints how many values are bit-identical.

The absolute floor is the smallest normal double (2.2e-308): a value that is exactly 0
in one file must be 0 (or a subnormal) in the other. A larger floor would hide the
very differences the test is for: the quantities that are legitimately tiny here
(velocities of 1e-16 m/s in the still liquid, segregation of 1e-17 at the start, a
hydrogen balance of 2e-16) are round-off of the same computation in both masters, so
an ulp of difference there says that the two masters did not make the same calls.

Scenes: the coupled tracer scene itself, and three made from it that reach the rest of
the algorithm: "rollback" (Bifilm.fmu's numerics.max_substeps makes it discard the
0.05 s step: rollback, halving, growing back; fixed-point passes with Gauss-Seidel;
feedback "opened" and "none", a bifilm held at once, one cut by the chain's end),
"jacobi" (Jacobi with fixed-point passes) and "floor" (discarded down to
master.min_step: the run fails, and both say why in the same words).
"""

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import FMU_DIR, ROOT

SCENES = ROOT / "scenes"
CASTFMU = Path(os.environ.get("CASTFMU_BIN", ROOT / "target" / "release" / "castfmu"))
RTOL = 1e-9
ATOL = sys.float_info.min
CSV_FILES = ("casting.csv", "casting-reference.csv")
# Timings are the only keys of summary.json that may differ.
TIMING_KEYS = {"wall_time", "units_time", "exchange_time", "state_time", "setup_time", "master_share"}


def castfmu_command():
    if CASTFMU.is_file():
        return [str(CASTFMU)]
    return ["cargo", "run", "--release", "-q", "-p", "castfmu", "--"]


# --- the scenes ---------------------------------------------------------------------------


def bounded_tracer(directory, max_substeps):
    """bifilm-tracer-melt.toml with numerics.max_substeps: a longer step is discarded."""
    text = (SCENES / "bifilm-tracer-melt.toml").read_text()
    line = f"max_substeps = {max_substeps}"
    if re.search(r"^\[numerics\]\s*$", text, flags=re.M):
        text = re.sub(r"^\[numerics\]\s*$", f"[numerics]\n{line}", text, count=1, flags=re.M)
    else:
        text += f"\n[numerics]\n{line}\n"
    path = directory / f"tracer-max-substeps-{max_substeps}.toml"
    path.write_text(text)
    return path


def bifilm_table(name, scene, y0, start, duration, **extra):
    lines = [
        "[[bifilm]]", f'name = "{name}"', f'scene = "{scene}"', "x0 = 0.008",
        f"y0 = {y0}", f"start = {start}", f"duration = {duration}",
    ]
    lines += [f"{k} = {json.dumps(v)}" for k, v in extra.items()]
    return "\n".join(lines) + "\n"


def coupled_scene(directory, name, master, bifilms):
    casting = SCENES / "a356-porosity-025.toml"
    master_lines = "\n".join(f"{k} = {json.dumps(v)}" for k, v in master.items())
    text = (
        f'model = "couple"\n\n[casting]\nscene = "{casting}"\npreset = "fast"\n\n'
        f"[master]\n{master_lines}\n\n" + "\n".join(bifilms)
    )
    path = directory / f"{name}.toml"
    path.write_text(text)
    return path


def variant_bifilms(tracer, bounded):
    """Five bifilms: bounded steps (or not), every feedback rule, held at once, cut."""
    return [
        bifilm_table("riser", bounded, 0.24, 20.0, 1.0, origin_density=2e11),
        bifilm_table("middle", bounded, 0.14, 20.0, 1.0, feedback="opened", origin_density=2e11),
        bifilm_table("chill", tracer, 0.02, 30.0, 8.0, origin_density=2e11),
        # where the mush from the chill already holds a bifilm: ended at once, no step
        bifilm_table("late", tracer, 0.02, 36.0, 1.0, origin_density=1e11),
        # still immersed at master.end
        bifilm_table("cut", tracer, 0.2, 39.0, 5.0, feedback="none"),
    ]


def make_scene(name, directory):
    """(scene path, the exit code both masters must give)."""
    tracer = SCENES / "bifilm-tracer-melt.toml"
    steps = {"step": 2.0, "immersed_step": 0.05, "min_step": 1e-4, "end": 40.0}
    if name == "tracer":
        return SCENES / "coupled-plate-tracer.toml", 0
    if name == "rollback":
        master = {"algorithm": "gauss-seidel", "iterations": 2, **steps}
        return coupled_scene(directory, name, master, variant_bifilms(tracer, bounded_tracer(directory, 10))), 0
    if name == "jacobi":
        master = {"algorithm": "jacobi", "iterations": 3, "tolerance": 1e-6, **steps}
        return coupled_scene(directory, name, master, variant_bifilms(tracer, tracer)), 0
    if name == "floor":
        master = {**steps, "min_step": 0.01, "end": 30.0}
        bifilm = bifilm_table("riser", bounded_tracer(directory, 1), 0.24, 20.0, 1.0, origin_density=2e11)
        return coupled_scene(directory, name, master, [bifilm]), 1
    raise ValueError(name)


# --- the runs -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fmu_dir(tmp_path_factory):
    """Both FMUs copied once: both masters of every scene use these same files."""
    directory = tmp_path_factory.mktemp("fmu")
    for name in ("Casting.fmu", "Bifilm.fmu"):
        source = FMU_DIR / name
        if not source.is_file():
            pytest.fail(f"{source} is missing: run `cargo run --release -p castfmu -- pack` first")
        shutil.copy2(source, directory / name)
    return directory


def run(command, expected_code):
    clock = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - clock
    assert done.returncode == expected_code, (
        f"{' '.join(command[:3])}... exited {done.returncode}:\n{done.stdout}\n{done.stderr}"
    )
    return wall


@pytest.fixture(scope="module", params=["tracer", "rollback", "jacobi", "floor"])
def runs(request, fmu_dir, tmp_path_factory):
    """Both masters on one scene: (scene name, castfmu's output dir, fmpy's)."""
    base = tmp_path_factory.mktemp(request.param)
    scene, code = make_scene(request.param, base)
    rust, fmpy = base / "rust", base / "fmpy"
    rust_wall = run(castfmu_command() + ["couple", str(scene), "--out", str(rust), "--fmu-dir", str(fmu_dir)], code)
    fmpy_wall = run(
        [sys.executable, str(ROOT / "scripts" / "fmpy_chain.py"), str(scene), "--out", str(fmpy),
         "--fmu-dir", str(fmu_dir)],
        code,
    )
    print(f"\n{request.param}: wall time castfmu couple {rust_wall:.2f} s, fmpy_chain.py {fmpy_wall:.2f} s")
    return request.param, rust, fmpy


# --- the comparisons ------------------------------------------------------------------------


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in row] for row in rows[1:]]


def relative_difference(a, b):
    """|a - b| / max(|a|, |b|), 0 for equal values (NaN equal to NaN)."""
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    scale = max(abs(a), abs(b))
    return math.inf if scale == 0.0 else abs(a - b) / scale


def agree(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= RTOL * max(abs(a), abs(b)) + ATOL


def compared_files(rust):
    bifilms = sorted(p.name for p in rust.glob("bifilm-*.csv"))
    assert bifilms, "castfmu couple wrote no bifilm CSV"
    return [*CSV_FILES, *bifilms]


def compare_csv(name, rust, fmpy):
    """The values that do not agree, and a line on the agreement."""
    r_header, r_rows = read(rust / name)
    p_header, p_rows = read(fmpy / name)
    # Every column the Rust master writes is an output of the same FMU: Python has it.
    missing = [c for c in r_header if c not in p_header]
    assert not missing, f"{name}: fmpy_chain.py lacks the columns {missing}"
    assert len(r_rows) == len(p_rows), f"{name}: {len(r_rows)} rows (castfmu) vs {len(p_rows)} (fmpy)"
    r_times = [row[0] for row in r_rows]
    assert r_times == [row[0] for row in p_rows], f"{name}: the communication points differ"
    p_index = {c: k for k, c in enumerate(p_header)}
    failures, worst, values, exact = [], 0.0, 0, 0
    for k, column in enumerate(r_header[1:], start=1):
        j = p_index[column]
        for t, a_row, b_row in zip(r_times, r_rows, p_rows):
            a, b = a_row[k], b_row[j]
            values += 1
            exact += a == b or (math.isnan(a) and math.isnan(b))
            worst = max(worst, relative_difference(a, b))
            if not agree(a, b):
                failures.append(f"{name} {column} at t = {t}: {a!r} (castfmu) vs {b!r} (fmpy)")
    line = (f"{name}: {len(r_rows)} rows x {len(r_header) - 1} shared columns, max relative difference "
            f"{worst:.3g}, {exact} of {values} values bit-identical")
    return failures, line


def data_files(directory):
    """The CSV files and summary.json (castfmu's pictures are not fmpy_chain.py's)."""
    return sorted(p.name for p in directory.iterdir() if p.suffix in (".csv", ".json"))


def test_the_same_files(runs):
    _, rust, fmpy = runs
    assert data_files(fmpy) == data_files(rust)


def test_every_shared_column_agrees(runs):
    scene, rust, fmpy = runs
    failures = []
    for name in compared_files(rust):
        bad, line = compare_csv(name, rust, fmpy)
        failures += bad
        print(f"{scene} {line}")
    assert not failures, f"{len(failures)} values differ, the first:\n" + "\n".join(failures[:20])


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def test_summary_agrees(runs):
    scene, rust, fmpy = runs
    r = without_timings(json.loads((rust / "summary.json").read_text()))
    p = without_timings(json.loads((fmpy / "summary.json").read_text()))
    assert p["status"] == r["status"]
    assert p["end_time"] == r["end_time"]
    for key, value in r["master"].items():
        assert p["master"][key] == value, f"master.{key}"
    for key, value in r["casting"].items():
        assert p["casting"][key] == value, f"casting.{key}"
    assert [b["name"] for b in p["bifilms"]] == [b["name"] for b in r["bifilms"]]
    for rb, pb in zip(r["bifilms"], p["bifilms"]):
        for key, value in rb.items():
            assert key in pb, f"bifilm {rb['name']}: no {key} in fmpy's summary"
            assert pb[key] == value, f"bifilm {rb['name']}: {key} = {pb[key]!r} (fmpy) vs {value!r} (castfmu)"
    # Whatever the Rust master adds later, the whole summary is the same.
    assert p == r


def test_each_scene_reaches_what_it_is_for(runs):
    """The comparisons above are only as good as the paths the scenes take."""
    scene, rust, _ = runs
    s = json.loads((rust / "summary.json").read_text())
    reasons = {b["name"]: b["end_reason"] for b in s["bifilms"]}
    if scene == "tracer":
        assert s["status"] == "completed"
        assert set(reasons.values()) == {"held by the dendrites", "immersion over"}
        assert s["casting"]["origins_sent"] == sum(b["origins"] for b in s["bifilms"]) > 0.0
    elif scene == "floor":
        assert s["status"].startswith("failed: the step from t = 20 s could not be completed")
    else:
        assert s["status"] == "completed"
        assert reasons["late"] == "held by the dendrites" and s["bifilms"][3]["steps"] == 0
        assert reasons["cut"] == "the chain ended"
        if scene == "rollback":
            assert s["master"]["rollbacks"] > 0 and s["master"]["smallest_step"] < 0.05
        else:
            assert s["master"]["algorithm"] == "Jacobi" and s["master"]["repeated_passes"] > 0
