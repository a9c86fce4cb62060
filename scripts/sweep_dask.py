#!/usr/bin/env python3
"""Parameter sweeps of a castfmu scene on Dask distributed: one machine or a cluster.

    .venv/bin/python scripts/sweep_dask.py SCENE --param KEY=v1,v2,... [--param ...]
        [--preset P] [--local N | --scheduler ADDRESS] --out DIR [--resume]

The cartesian product of the --param values (the last --param varies fastest), each
point one run of the scene's FMU (Casting.fmu, or Bifilm.fmu for `model = "bifilm"`)
through fmpy's `simulate_fmu`, with the scene's keys as start values
(scripts/castfmu_scene.py: every scene key is the FMU parameter of the same name,
enumeration words as the codes the description lists), then the point's values.

Where it runs: a LocalCluster of N worker processes (default: the machine's cores), or
any Dask scheduler by address (`--scheduler tcp://host:8786`: dask-ssh, dask-jobqueue,
a Kubernetes cluster, ...). The FMU is shipped to every worker through a worker plugin
(the FMU's bytes, unzipped once into each worker's local directory, also on workers
that join or restart later): nothing is assumed on a shared disk. The workers need
Python with fmpy and distributed, as scripts/setup.sh installs them.

Writes DIR/sweep.csv, one row per run, as runs finish (so in finishing order; `run` is
the point's index in the product): `run`, the parameters, the scene's summary outputs at
the end of the run (Casting.fmu: every `casting.*` output; Bifilm.fmu: every scalar
output), `time` (the end reached), `wall_s`, `worker`, `status` (ok, failed: the FMU
refused or could not step, lost: the workers running it died) and `error` (the FMU's
logged message). Numbers as Python's repr: the shortest text that reads back to the
same double, so a row is the run's values bit for bit. A failing run does not stop the
others. `--resume` keeps the rows of an earlier DIR/sweep.csv whose status is ok or
failed and runs the rest. A casting run ends at `time.end`, or at the first
communication point where the casting is fully solid when `time.stop_when_solid`
(what `castfmu run` does); the communication step is the scene's `output.interval`.

    .venv/bin/python scripts/sweep_dask.py scenes/a356-porosity-025.toml --preset fast \\
        --param porosity.d0=1.5e-6,3e-6,6e-6 --param porosity.alpha=1,4 --out out/dask-025
"""

import argparse
import csv
import difflib
import hashlib
import itertools
import math
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import enum_codes, load_scene, start_values  # noqa: E402

# model -> (FMU file, preset parameter, end-time key of the scene)
MODELS = {
    "casting": ("Casting.fmu", "preset", "time.end"),
    "bifilm": ("Bifilm.fmu", "numerics.preset", "run.end"),
}
PRESETS = ("fast", "balanced", "accurate")
STATUSES = ("ok", "failed", "lost")
# Rows with these statuses are done: --resume does not run them again.
DONE = ("ok", "failed")
TAIL_COLUMNS = ("time", "wall_s", "worker", "status", "error")


class SweepError(Exception):
    """Bad input: a message naming the flag or key and what would be right."""


# --- the sweep's definition (client side) ------------------------------------------


def parse_param(text, variables, fmu_name):
    """`KEY=v1,v2,...` -> (key, [value texts]); KEY must be a parameter of the FMU."""
    key, sep, values = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SweepError(f"--param {text!r}: write KEY=v1,v2,... (e.g. --param porosity.d0=2e-6,3e-6)")
    v = variables.get(key)
    if v is None or v.causality != "parameter":
        names = [n for n, w in variables.items() if w.causality == "parameter"]
        close = difflib.get_close_matches(key, names, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise SweepError(f"--param {key}: not a parameter of {fmu_name}{hint}")
    items = [item.strip() for item in values.split(",")]
    if not values.strip() or any(not item for item in items):
        raise SweepError(f"--param {key}: empty value in {values!r}; give one or more values, comma-separated")
    for item in items:
        typed_value(v, item)  # refuse what cannot be typed now, before any run
    return key, items


def typed_value(variable, text):
    """A value text as the FMU variable's type. Values of the right type but outside the
    parameter's range go to the FMU, which refuses them in that run's row."""
    key = variable.name
    if variable.type == "Real":
        try:
            return float(text)
        except ValueError:
            raise SweepError(f"--param {key}: `{text}` is not a number (Real parameter)") from None
    if variable.type == "Integer":
        codes = enum_codes(variable.description)
        if text in codes:
            return codes[text]
        try:
            return int(text)
        except ValueError:
            legal = f"one of {', '.join(codes)} or its code" if codes else "an integer"
            raise SweepError(f"--param {key}: `{text}` is not {legal}") from None
    if variable.type == "Boolean":
        words = {"true": True, "false": False, "1": True, "0": False}
        if text.lower() not in words:
            raise SweepError(f"--param {key}: `{text}` is not true or false (Boolean parameter)")
        return words[text.lower()]
    raise SweepError(f"--param {key}: parameters of type {variable.type} cannot be swept")


class Sweep:
    """The scene, its FMU and the points: everything the client decides."""

    def __init__(self, scene_path, params, preset=None, fmu_dir=None, stop=None, interval=None):
        from fmpy import read_model_description

        self.scene_path = Path(scene_path)
        if not self.scene_path.is_file():
            raise SweepError(f"scene file `{scene_path}` does not exist")
        scene = load_scene(self.scene_path)
        model = scene.pop("model", "casting")
        if model not in MODELS:
            raise SweepError(
                f"{scene_path}: model = {model!r}: the sweep runs one FMU, model = \"casting\" or \"bifilm\""
                + (" (a coupled scene's chain: scripts/fmpy_chain.py)" if model == "couple" else "")
            )
        self.model = model
        fmu_name, preset_key, end_key = MODELS[model]
        self.fmu_path = Path(fmu_dir or ROOT / "target" / "fmu") / fmu_name
        if not self.fmu_path.is_file():
            raise SweepError(f"{self.fmu_path} is missing: run `cargo run --release -p castfmu -- pack` first")
        md = read_model_description(str(self.fmu_path))
        self.guid = md.guid
        variables = {v.name: v for v in md.modelVariables}
        if preset is not None:
            if preset not in PRESETS:
                raise SweepError(f"--preset {preset}: one of {', '.join(PRESETS)}")
            scene[preset_key] = preset
        try:
            self.base, _ = start_values(scene, md)
        except ValueError as e:
            raise SweepError(f"{scene_path}: {e}") from None
        self.keys, lists = [], []
        for text in params:
            key, items = parse_param(text, variables, fmu_name)
            if key in self.keys:
                raise SweepError(f"--param {key} is given twice; give all its values in one list")
            self.keys.append(key)
            lists.append(items)
        if not self.keys:
            raise SweepError("no --param: give at least one KEY=v1,v2,... to sweep")
        self.types = {k: variables[k] for k in self.keys}
        self.points = [list(p) for p in itertools.product(*lists)]
        self.stop = float(stop if stop is not None else scene.get(end_key, 100.0))
        exp = md.defaultExperiment
        default_step = exp.stepSize if exp is not None and exp.stepSize else 1.0
        self.interval = float(interval or scene.get("output.interval", default_step))
        if not (math.isfinite(self.stop) and self.stop > 0 and math.isfinite(self.interval) and self.interval > 0):
            raise SweepError(f"stop time {self.stop} and interval {self.interval} must be finite and > 0")
        when_solid = variables.get("time.stop_when_solid")
        self.stop_when_solid = model == "casting" and bool(
            self.base.get("time.stop_when_solid", when_solid is not None and when_solid.start == "true")
        )
        self.outputs = [
            v.name
            for v in md.modelVariables
            if v.causality == "output" and "[" not in v.name and (model != "casting" or v.name.startswith("casting."))
        ]
        self.columns = ["run", *self.keys, *self.outputs, *TAIL_COLUMNS]

    def start_values(self, point):
        values = dict(self.base)
        for key, text in zip(self.keys, point):
            values[key] = typed_value(self.types[key], text)
        return values

    def identity(self, point):
        """What makes two rows the same point: the typed values, exactly."""
        return tuple(repr(typed_value(self.types[k], t)) for k, t in zip(self.keys, point))


# --- one run (worker side) -----------------------------------------------------------


def fmu_directory(local_directory, digest):
    return os.path.join(local_directory, f"castfmu-{digest[:16]}")


def make_plugin(fmu_path):
    """A worker plugin holding the FMU's bytes: every worker, also one that joins or
    restarts later, writes and unzips it into its own local directory."""
    from distributed.diagnostics.plugin import WorkerPlugin

    data = Path(fmu_path).read_bytes()
    digest = hashlib.sha256(data).hexdigest()

    class ShipFmu(WorkerPlugin):
        name = f"castfmu-{digest[:16]}"

        def __init__(self):
            self.data, self.digest, self.file_name = data, digest, Path(fmu_path).name

        def setup(self, worker):
            from fmpy import extract

            target = fmu_directory(worker.local_directory, self.digest)
            if os.path.isfile(os.path.join(target, "modelDescription.xml")):
                return
            os.makedirs(target, exist_ok=True)
            archive = os.path.join(target, self.file_name)
            with open(archive, "wb") as f:
                f.write(self.data)
            extract(archive, os.path.join(target, "unzipped"))

    return ShipFmu(), digest


def run_point(digest, guid, values, stop, interval, outputs, stop_when_solid):
    """One run on a worker: fmpy's simulate_fmu on the unzipped FMU. Returns the
    summary outputs at the end (name -> value), the end time, the wall time, the
    worker's name, the status and the error text."""
    import numpy as np
    from distributed import get_worker
    from fmpy import read_model_description, simulate_fmu

    worker = get_worker()
    unzipdir = os.path.join(fmu_directory(worker.local_directory, digest), "unzipped")
    if not os.path.isfile(os.path.join(unzipdir, "modelDescription.xml")):
        raise RuntimeError(f"worker {worker.name}: the FMU was not shipped to {unzipdir}")
    messages = []

    def logger(component, instance_name, status, category, message):
        if status != 0:  # warnings and errors: what a failing row reports
            text = message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message)
            messages.append(text)

    md = read_model_description(unzipdir)
    if md.guid != guid:
        raise RuntimeError(f"worker {worker.name}: the FMU in {unzipdir} is {md.guid}, the sweep's is {guid}")
    solid_vr = next((v.valueReference for v in md.modelVariables if v.name == "casting.fully_solid"), None)
    stop_when_solid = stop_when_solid and solid_vr is not None

    def step_finished(t, recorder):
        # castfmu run's end: the first communication point where the casting is solid.
        return not (stop_when_solid and recorder.fmu.getBoolean([solid_vr])[0])
    wall = time.perf_counter()
    try:
        result = simulate_fmu(
            unzipdir,
            stop_time=stop,
            output_interval=interval,
            start_values=values,
            output=outputs,
            logger=logger,
            step_finished=step_finished,
        )
    except Exception as e:  # the FMU's refusal (FMICallException) or fmpy's
        # The FMU's logged messages first (they name the parameter), then fmpy's call.
        error = "; ".join(messages[-3:] + [str(e)])
        return {}, math.nan, time.perf_counter() - wall, worker.name, "failed", error
    wall = time.perf_counter() - wall
    last = result[-1]
    summary = {}
    for name in outputs:
        value = last[name]
        summary[name] = bool(value) if isinstance(value, np.bool_) else value.item() if hasattr(value, "item") else value
    return summary, float(last["time"]), wall, worker.name, "ok", ""


# --- the table ---------------------------------------------------------------------


def cell(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def read_done(csv_path, sweep):
    """Rows of an earlier sweep.csv that are done, by point identity; refuses a table
    of another sweep (other columns)."""
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header != sweep.columns:
            raise SweepError(
                f"--resume: {csv_path} has other columns than this sweep (another scene, FMU or --param keys); "
                "use another --out or remove it"
            )
        done = {}
        status_at = header.index("status")
        for row in reader:
            if len(row) != len(header):
                continue  # a row cut short by a crash: run again
            if row[status_at] in DONE:
                point = row[1 : 1 + len(sweep.keys)]
                done[sweep.identity(point)] = row
    return done


class Progress:
    """A text progress bar on stderr: runs done, failed, elapsed and estimated time."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.done, self.failed, self.stream = total, 0, 0, stream
        self.start = time.perf_counter()
        self.tty = stream.isatty()

    def update(self, status):
        self.done += 1
        self.failed += status != "ok"
        elapsed = time.perf_counter() - self.start
        eta = elapsed / self.done * (self.total - self.done)
        width = 30
        filled = int(width * self.done / max(self.total, 1))
        line = (
            f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} runs"
            f", {self.failed} not ok, {elapsed:.0f} s, ~{eta:.0f} s left"
        )
        self.stream.write(("\r" + line) if self.tty else line + "\n")
        if self.tty and self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def connect(local, scheduler):
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    n = local or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def run_sweep(sweep, out_dir, local=None, scheduler=None, resume=False, progress_stream=sys.stderr):
    """Runs the points not yet done and writes DIR/sweep.csv row by row. Returns the
    rows written by this call (dicts by column)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    csv_path = out_dir / "sweep.csv"
    done = {}
    if csv_path.exists():
        if not resume:
            raise SweepError(f"{csv_path} exists: pass --resume to continue that sweep, or choose another --out")
        done = read_done(csv_path, sweep)
    todo = [(k, p) for k, p in enumerate(sweep.points) if sweep.identity(p) not in done]
    with open(csv_path.with_suffix(".csv.tmp"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(sweep.columns)
        for row in done.values():
            writer.writerow(row)
    os.replace(csv_path.with_suffix(".csv.tmp"), csv_path)
    print(
        f"{len(sweep.points)} runs of {sweep.fmu_path.name} ({sweep.scene_path}), {len(done)} already done, "
        f"{len(todo)} to run",
        file=progress_stream,
    )
    if not todo:
        return []
    import cloudpickle
    from distributed import as_completed

    if __name__ != "__main__":
        # Imported (tests): ship this module's functions by value, the workers need not import it.
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    client, cluster = connect(local, scheduler)
    written = []
    try:
        plugin, digest = make_plugin(sweep.fmu_path)
        client.register_plugin(plugin)
        futures = {}
        for k, point in todo:
            future = client.submit(
                run_point,
                digest,
                sweep.guid,
                sweep.start_values(point),
                sweep.stop,
                sweep.interval,
                sweep.outputs,
                sweep.stop_when_solid,
                key=f"castfmu-run-{digest[:8]}-{k}",
                pure=False,
            )
            futures[future] = (k, point)
        bar = Progress(len(todo), progress_stream)
        with open(csv_path, "a", newline="") as f:
            writer = csv.writer(f)
            for future in as_completed(futures):
                k, point = futures[future]
                try:
                    summary, t_end, wall, worker, status, error = future.result()
                except Exception as e:  # KilledWorker and the like: the run's workers died
                    summary, t_end, wall, worker, status, error = {}, math.nan, math.nan, "", "lost", f"{type(e).__name__}: {e}"
                row = {"run": k, **dict(zip(sweep.keys, point)), **summary}
                row.update(time=t_end, wall_s=wall, worker=worker, status=status, error=error)
                writer.writerow([cell(row.get(c, "")) for c in sweep.columns])
                f.flush()
                written.append(row)
                bar.update(status)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", type=Path)
    parser.add_argument("--param", action="append", default=[], metavar="KEY=v1,v2,...", help="a parameter and its values")
    parser.add_argument("--preset", help="fast, balanced or accurate (the scene's preset otherwise)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--local", type=int, metavar="N", help="a LocalCluster of N worker processes [default: the cores]")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://head:8786")
    parser.add_argument("--out", type=Path, required=True, help="directory of sweep.csv")
    parser.add_argument("--resume", action="store_true", help="keep the done rows of DIR/sweep.csv, run the rest")
    parser.add_argument("--fmu-dir", type=Path, help="where Casting.fmu and Bifilm.fmu are [default: target/fmu]")
    parser.add_argument("--stop", type=float, help="end time (s) [default: the scene's time.end or run.end]")
    parser.add_argument("--interval", type=float, help="communication step (s) [default: the scene's output.interval]")
    args = parser.parse_args(argv)
    if args.local is not None and args.local < 1:
        parser.error(f"--local {args.local}: give the number of workers, 1 or more")
    try:
        sweep = Sweep(args.scene, args.param, args.preset, args.fmu_dir, args.stop, args.interval)
        wall = time.perf_counter()
        rows = run_sweep(sweep, args.out, args.local, args.scheduler, args.resume)
    except SweepError as e:
        sys.exit(f"sweep_dask: {e}")
    wall = time.perf_counter() - wall
    bad = sum(r["status"] != "ok" for r in rows)
    print(f"{len(rows)} runs in {wall:.1f} s wall, {bad} not ok; wrote {args.out / 'sweep.csv'}")


if __name__ == "__main__":
    main()
