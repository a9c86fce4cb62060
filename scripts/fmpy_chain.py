#!/usr/bin/env python3
"""The chain of `castfmu couple`, driven from Python through fmpy's FMU classes.

Runs a coupled scene (`model = "couple"`, docs/COUPLING.md) with the packed
Casting.fmu and Bifilm.fmu loaded by fmpy (`fmpy.fmi2.FMU2Slave`), by the algorithm of
castfmu's own master (master/src/couple/): the casting (and a reference casting that
gets no pore origins) steps with `master.step` while no bifilm is immersed and
`master.immersed_step` while one is, landing exactly on every immersion start and end
and on the end; Casting.fmu's tunable window is moved over each immersed bifilm's
domain, its `window.u/v` divided by `window.liquid_fraction` (the liquid's own
velocity, 0 where there is no liquid) are the bifilm's `farfield.u/v[i,j]`; a bifilm's
run ends when the liquid fraction at its centroid falls below
`freeze_liquid_fraction` or its `duration` is over, and it then becomes pore origins,
sent one per communication step through Casting.fmu's cumulative `origin.density`.
Gauss-Seidel or Jacobi ordering, optional fixed-point passes, every FMU state saved
before each step and restored on fmi2Discard with the planned step halved.

    .venv/bin/python scripts/fmpy_chain.py scenes/coupled-plate-tracer.toml --out out/chain-fmpy
    .venv/bin/python scripts/fmpy_chain.py SCENE.toml --out DIR --fmu-dir target/fmu --preset fast

Writes what `castfmu couple` writes, with the same column names: casting.csv,
casting-reference.csv (every Real scalar output of Casting.fmu), bifilm-NAME.csv (every
Real output of Bifilm.fmu, then chain.x, chain.y, chain.liquid_fraction,
chain.farfield_max_speed) and summary.json (the same keys). Both masters drive the same
FMU binaries with the same sequence of FMI calls, so the files agree bit for bit
(tests/python/test_fmpy_chain.py).

Parameters: as the Rust master, every parameter the FMU declares is set before
fmi2SetupExperiment, to the scene's value or else to the FMU's start value (the
registry default), in value-reference order (the registry's); the coupled scene's
presets override the scenes' own, and `farfield.enabled` is forced on for the bifilms.
Every variable is looked up by name in the modelDescription.
"""

import argparse
import ctypes
import ctypes.util
import json
import math
import shutil
import sys
import time
import tomllib
from collections import deque
from dataclasses import dataclass, field
from decimal import Decimal
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2FMUstate,
)

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from castfmu_scene import enum_codes, load_scene  # noqa: E402

# --- constants of the Rust master (master/src/couple/, core/src/exchange.rs) ---------

TIME_TOLERANCE = 1e-9  # times closer than this fraction of min_step are the same instant
NO_LIQUID = 1e-9  # below this liquid fraction a window point sends no velocity
DEFAULT_STEP = 1.0  # s, when neither the coupled nor the casting scene names a step
GRID_NX, GRID_NY = 11, 21
GRID_POINTS = GRID_NX * GRID_NY
WINDOW_FIELDS = ("window.T", "window.u", "window.v", "window.liquid_fraction", "window.porosity")
HYDROGEN = ("casting.dissolved_hydrogen", "casting.pore_hydrogen", "casting.fed_hydrogen")
CHAIN_COLUMNS = ("chain.x", "chain.y", "chain.liquid_fraction", "chain.farfield_max_speed")
PRESETS = ("fast", "balanced", "accurate")
ALGORITHMS = {"gauss-seidel": "GaussSeidel", "jacobi": "Jacobi"}
FEEDBACKS = ("frozen-in", "opened", "none")
FMI_DISCARD = 2
STATUS_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

# Rust's f64::hypot is the C library's hypot; Python's math.hypot is its own and may
# differ in the last bit. The far-field speed goes to a CSV column, so use the same.
_LIBM = ctypes.CDLL(ctypes.util.find_library("m"))
_LIBM.hypot.argtypes = [ctypes.c_double, ctypes.c_double]
_LIBM.hypot.restype = ctypes.c_double
hypot = _LIBM.hypot


def fmax(a, b):
    """Rust's f64::max: the other operand if one is NaN."""
    if a != a:
        return b
    if b != b:
        return a
    return a if a >= b else b


def rust_f(x):
    """Rust's `{}` of an f64 (its messages): shortest digits, no exponent, no `.0`."""
    if not math.isfinite(x):
        return {True: "inf", False: "-inf"}[x > 0] if x == x else "NaN"
    text = format(Decimal(repr(x)), "f")
    return text[:-2] if text.endswith(".0") else text


def clamp(x, lo, hi):
    """Rust's f64::clamp."""
    return lo if x < lo else hi if x > hi else x


class ChainError(Exception):
    """Ends the run: a scene error, a unit's failure, a step that cannot be halved."""


# --- the coupled scene ----------------------------------------------------------------


@dataclass
class MasterConfig:
    algorithm: str = "gauss-seidel"
    step: float = 0.0
    immersed_step: float = 0.01
    min_step: float = 1e-5
    iterations: int = 1
    tolerance: float = 1e-6
    end: float = 0.0
    reference: bool = True


class ModelConfig:
    """A model's configuration as the FMU gets it: every parameter the FMU declares,
    the scene's value or else its start value, typed; plus the scene's other keys."""

    def __init__(self, fmu_path, scene_path, overrides):
        if not Path(fmu_path).is_file():
            raise ChainError(
                f"{fmu_path} is missing: run `cargo run --release -p castfmu -- pack` first, "
                "or name the FMU in the scene (casting.fmu, bifilm.fmu)"
            )
        self.fmu_path = Path(fmu_path)
        self.md = read_model_description(str(fmu_path))
        self.scene = load_scene(scene_path)
        self.scene.update(overrides)
        self.parameters = [v for v in self.md.modelVariables if v.causality == "parameter"]
        self.parameters.sort(key=lambda v: v.valueReference)
        self.values = {v.name: typed(v, self.scene.get(v.name, v.start)) for v in self.parameters}

    def __getitem__(self, key):
        return self.values[key] if key in self.values else self.scene[key]

    def get(self, key, default=None):
        return self.values.get(key, self.scene.get(key, default))

    def word(self, key):
        """An enumeration parameter's value as its word (e.g. coupling.mode = "tracer")."""
        variable = next(v for v in self.parameters if v.name == key)
        codes = {code: word for word, code in enum_codes(variable.description).items()}
        return codes.get(self.values[key], str(self.values[key]))


def typed(variable, value):
    """A scene or start value as the FMU variable's type (enumeration words as codes)."""
    if variable.type == "Real":
        if isinstance(value, bool):
            raise ChainError(f"{variable.name} = {value!r}: a number is needed")
        return float(value)
    if variable.type == "Integer":
        if isinstance(value, str) and not value.lstrip("-").isdigit():
            codes = enum_codes(variable.description)
            if value not in codes:
                raise ChainError(f"{variable.name} = {value!r}: the FMU knows {sorted(codes)}")
            return codes[value]
        return int(value)
    if variable.type == "Boolean":
        if isinstance(value, str):
            return value == "true"
        return bool(value)
    raise ChainError(f"{variable.name}: parameters of type {variable.type} are not handled")


@dataclass
class BifilmSpec:
    name: str
    config: ModelConfig
    x0: float
    y0: float
    start: float
    duration: float
    freeze_liquid_fraction: float = 0.7
    feedback: str = "frozen-in"
    origin_density: float = 0.0
    opening_threshold: float = 0.05

    def size(self):
        return self.config["domain.width"], self.config["domain.height"]

    def centre(self):
        return [self.x0 + self.config["solid.centre_x"], self.y0 + self.config["solid.centre_y"]]


@dataclass
class CoupleScene:
    path: Path
    casting: ModelConfig
    master: MasterConfig
    bifilms: list


def check_keys(table, allowed, where):
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise ChainError(f"{where}: unknown key {unknown[0]!r}, expected one of {sorted(allowed)}")


def preset_word(name):
    if name not in PRESETS:
        raise ChainError(f"unknown preset `{name}`: use fast, balanced or accurate")
    return name


def load_couple_scene(path, preset, fmu_dir):
    """The coupled scene at `path` and the scenes it names, resolved and checked."""
    path = Path(path)
    with open(path, "rb") as f:
        file = tomllib.load(f)
    check_keys(file, {"model", "casting", "master", "bifilm"}, f"scene file `{path}`")
    if file.get("model") != "couple":
        raise ChainError(f"scene file `{path}`: model = {file.get('model')!r} is not a coupled scene")
    directory = path.parent
    part = file["casting"]
    check_keys(part, {"scene", "preset", "fmu"}, f"scene file `{path}` [casting]")
    casting_preset = preset or part.get("preset")
    overrides = {"preset": preset_word(casting_preset)} if casting_preset else {}
    casting_fmu = directory / part["fmu"] if "fmu" in part else Path(fmu_dir) / "Casting.fmu"
    casting = ModelConfig(casting_fmu, directory / part["scene"], overrides)

    master_table = file.get("master", {})
    check_keys(master_table, MasterConfig.__dataclass_fields__, f"scene file `{path}` [master]")
    master = MasterConfig(**master_table)
    for key in ("step", "immersed_step", "min_step", "tolerance", "end"):
        setattr(master, key, float(getattr(master, key)))
    master.iterations, master.reference = int(master.iterations), bool(master.reference)
    if master.step == 0.0:
        master.step = float(casting.scene.get("output.interval", DEFAULT_STEP))
    if master.end == 0.0:
        master.end = casting["time.end"]
    bifilms = [resolve_bifilm(b, directory, preset, fmu_dir, path) for b in file.get("bifilm", [])]
    scene = CoupleScene(path, casting, master, bifilms)
    try:
        validate(scene)
    except ChainError as e:
        raise ChainError(f"scene file `{path}`: {e}") from None
    return scene


BIFILM_KEYS = {
    "name", "scene", "preset", "fmu", "x0", "y0", "start", "duration",
    "freeze_liquid_fraction", "feedback", "origin_density", "opening_threshold",
}


def resolve_bifilm(part, directory, preset, fmu_dir, path):
    check_keys(part, BIFILM_KEYS, f"scene file `{path}` [[bifilm]]")
    overrides = {"farfield.enabled": True}  # the far field is the chain's point
    if preset or part.get("preset"):
        overrides["numerics.preset"] = preset_word(preset or part["preset"])
    fmu = directory / part["fmu"] if "fmu" in part else Path(fmu_dir) / "Bifilm.fmu"
    config = ModelConfig(fmu, directory / part["scene"], overrides)
    keys = {k: part[k] for k in BIFILM_KEYS - {"name", "scene", "preset", "fmu"} if k in part}
    for k in keys:
        if k != "feedback":
            keys[k] = float(keys[k])
    return BifilmSpec(name=part["name"], config=config, **keys)


def validate(scene):
    """The Rust master's checks (master/src/couple/scene.rs), with its messages' gist."""
    m = scene.master
    if m.algorithm not in ALGORITHMS:
        raise ChainError(f"master.algorithm = {m.algorithm!r}: use gauss-seidel or jacobi")
    for key in ("step", "immersed_step", "min_step", "end"):
        v = getattr(m, key)
        if not (math.isfinite(v) and v > 0.0):
            raise ChainError(f"master.{key} = {v} is not allowed: must be a finite time > 0 s")
    if m.min_step > min(m.immersed_step, m.step):
        raise ChainError(f"master.min_step = {m.min_step} s must not exceed master.step and master.immersed_step")
    if not 1 <= m.iterations <= 50:
        raise ChainError(f"master.iterations = {m.iterations} is not allowed: must be in [1, 50]")
    if not (math.isfinite(m.tolerance) and m.tolerance > 0.0):
        raise ChainError(f"master.tolerance = {m.tolerance} is not allowed: must be > 0")
    w, h = scene.casting["domain.width"], scene.casting["domain.height"]
    names = set()
    for b in scene.bifilms:
        if b.name in names:
            raise ChainError(f"bifilm name `{b.name}` is used twice: each bifilm needs its own name")
        names.add(b.name)
        check_bifilm(b, w, h, m.end)
        if b.feedback != "none" and b.origin_density > 0.0 and not scene.casting["physics.porosity"]:
            raise ChainError(
                f"bifilm `{b.name}` sends pore origins but the casting scene has physics.porosity = false"
            )


def check_bifilm(b, w, h, end):
    bw, bh = b.size()
    tol = 1e-12 * max(w, h)
    for key, v, hi in (("x0", b.x0, w - bw), ("y0", b.y0, h - bh)):
        if not (math.isfinite(v) and -tol <= v <= hi + tol):
            raise ChainError(f"bifilm `{b.name}` {key} = {v} m: its domain must lie in the casting, [0, {max(hi, 0.0)}] m")
    if not (math.isfinite(b.start) and 0.0 <= b.start < end):
        raise ChainError(f"bifilm `{b.name}` start = {b.start} s: must be in [0, {end}) s (master.end)")
    if not (math.isfinite(b.duration) and b.duration > 0.0):
        raise ChainError(f"bifilm `{b.name}` duration = {b.duration} s: must be > 0 s")
    if not 0.0 < b.freeze_liquid_fraction <= 1.0:
        raise ChainError(f"bifilm `{b.name}` freeze_liquid_fraction = {b.freeze_liquid_fraction}: must be in (0, 1]")
    if not (math.isfinite(b.origin_density) and b.origin_density >= 0.0):
        raise ChainError(f"bifilm `{b.name}` origin_density = {b.origin_density}: must be finite and >= 0")
    if not (math.isfinite(b.opening_threshold) and b.opening_threshold > 0.0):
        raise ChainError(f"bifilm `{b.name}` opening_threshold = {b.opening_threshold}: must be > 0")
    if b.feedback not in FEEDBACKS:
        raise ChainError(f"bifilm `{b.name}` feedback = {b.feedback!r}: use frozen-in, opened or none")


# --- FMU instances ----------------------------------------------------------------------

# The FMUs' log messages, per instance name (the last few: why a step was discarded).
_MESSAGES = {}


def _record_message(_env, instance_name, status, _category, message):
    if status == 0:
        return
    name = instance_name.decode("utf-8", "replace") if instance_name else ""
    text = message.decode("utf-8", "replace") if message else ""
    _MESSAGES.setdefault(name, deque(maxlen=8)).append(text)


def _callbacks():
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(_record_message)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    from fmpy.logging import addLoggerProxy

    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks


# One struct for every instance, alive as long as the process (an FMU keeps the pointer).
CALLBACKS = _callbacks()


def take_messages(name):
    return list(_MESSAGES.pop(name, ()))


class LoadedFmu:
    """An FMU unzipped once; its instances share the library (as the Rust importer's)."""

    def __init__(self, path, md):
        self.path = Path(path)
        self.md = md
        self.unzipdir = extract(str(path))
        self.vrs = {v.name: v.valueReference for v in md.modelVariables}

    def cleanup(self):
        shutil.rmtree(self.unzipdir, ignore_errors=True)


class UnitError(ChainError):
    def __init__(self, unit, call, status, messages=""):
        text = f"{unit}: {call} failed ({status})" + (f": {messages}" if messages else "")
        super().__init__(text)


class Unit:
    """An FMU instance of the chain: value references by name, a step, one saved state."""

    def __init__(self, fmu, name):
        self.name = name
        self.vrs = fmu.vrs
        self.slave = FMU2Slave(
            guid=fmu.md.guid,
            unzipDirectory=fmu.unzipdir,
            modelIdentifier=fmu.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.slave.instantiate(visible=False, callbacks=CALLBACKS, loggingOn=False)
        self.state = None

    def vr(self, variable):
        if variable not in self.vrs:
            raise ChainError(f"{self.name}: the FMU declares no variable `{variable}`")
        return self.vrs[variable]

    def _call(self, call, f, *args):
        try:
            return f(*args)
        except FMICallException as e:
            label = STATUS_LABELS[e.status] if 0 <= e.status < len(STATUS_LABELS) else str(e.status)
            raise UnitError(self.name, call, label, "; ".join(take_messages(self.name))) from None

    def set_parameters(self, config):
        """Every parameter, one call each, in value-reference order (the Rust master's)."""
        setters = {"Real": self.slave.setReal, "Integer": self.slave.setInteger, "Boolean": self.slave.setBoolean}
        for v in config.parameters:
            value = config.values[v.name]
            if v.type == "Boolean":
                value = 1 if value else 0
            self._call(f"fmi2Set of {v.name}", setters[v.type], [v.valueReference], [value])

    def initialize(self, start, vrs=(), values=()):
        self._call("fmi2SetupExperiment", self.slave.setupExperiment, None, start, None)
        self._call("fmi2EnterInitializationMode", self.slave.enterInitializationMode)
        self.set_reals(vrs, values)
        self._call("fmi2ExitInitializationMode", self.slave.exitInitializationMode)

    def set_reals(self, vrs, values):
        if len(vrs):
            self._call("fmi2SetReal", self.slave.setReal, list(vrs), list(values))

    def get_reals(self, vrs):
        return self._call("fmi2GetReal", self.slave.getReal, list(vrs))

    def get_boolean(self, vr):
        return self._call("fmi2GetBoolean", self.slave.getBoolean, [vr])[0] != 0

    def do_step(self, t, h):
        """(status, reason): "completed", "discarded" (fmi2Discard) or "failed"."""
        try:
            self.slave.doStep(t, h)
            return "completed", ""
        except FMICallException as e:
            messages = "; ".join(take_messages(self.name))
            if e.status == FMI_DISCARD:
                return "discarded", messages
            label = STATUS_LABELS[e.status] if 0 <= e.status < len(STATUS_LABELS) else str(e.status)
            return "failed", str(UnitError(self.name, "fmi2DoStep", label, messages))

    def save(self):
        """fmi2GetFMUstate into the unit's one slot: allocated once, then updated."""
        if self.state is None:
            self.state = fmi2FMUstate()
        self._call("fmi2GetFMUstate", self.slave.fmi2GetFMUstate, self.slave.component, ctypes.byref(self.state))

    def restore(self):
        if self.state is None:
            raise UnitError(self.name, "fmi2SetFMUstate", "no state saved")
        self._call("fmi2SetFMUstate", self.slave.fmi2SetFMUstate, self.slave.component, self.state)

    def free(self):
        """Frees the saved state and the instance (not the library: other instances and
        later ones share it), as the Rust importer's drop does."""
        if self.slave.component is None:
            return
        if self.state is not None:
            self.slave.fmi2FreeFMUstate(self.slave.component, ctypes.byref(self.state))
            self.state = None
        self.slave.fmi2FreeInstance(self.slave.component)
        self.slave.component = None


# --- the exchange through the window ------------------------------------------------------


@dataclass(frozen=True)
class Grid:
    """GRID_NX x GRID_NY points over [x0, x0 + width] x [y0, y0 + height], edges
    included, stored i + nx j (core/src/exchange.rs)."""

    x0: float
    y0: float
    width: float
    height: float
    nx: int = GRID_NX
    ny: int = GRID_NY

    def interpolate(self, values, x, y):
        """Bilinear at (x, y), clamped to the rectangle (NaN: the lower-left corner)."""
        i, fx = _cell((x - self.x0) / self.width, self.nx)
        j, fy = _cell((y - self.y0) / self.height, self.ny)
        k = i + self.nx * j
        a00, a10 = values[k], values[k + 1]
        a01, a11 = values[k + self.nx], values[k + self.nx + 1]
        return (1.0 - fy) * ((1.0 - fx) * a00 + fx * a10) + fy * ((1.0 - fx) * a01 + fx * a11)


def _cell(s, n):
    cells = float(n - 1)
    t = (0.0 if s != s else clamp(s, 0.0, 1.0)) * cells
    k = min(int(math.floor(t)), n - 2)
    return k, t - k


def grid_names(field_name):
    """`field[i,j]` names, 1-based, in storage order (i fastest)."""
    return [f"{field_name}[{i + 1},{j + 1}]" for j in range(GRID_NY) for i in range(GRID_NX)]


class CastingReferences:
    """The value references of Casting.fmu the chain uses, by name."""

    def __init__(self, unit):
        self.placement = [unit.vr(n) for n in ("window.x0", "window.y0", "window.width", "window.height")]
        self.fields = [unit.vr(n) for f in WINDOW_FIELDS for n in grid_names(f)]
        self.origin = [unit.vr("origin.x"), unit.vr("origin.y"), unit.vr("origin.density")]
        self.fully_solid = unit.vr("casting.fully_solid")


@dataclass
class WindowSample:
    grid: Grid
    temperature: list
    u: list  # superficial velocity
    v: list
    liquid_fraction: list
    porosity: list

    def interstitial(self):
        """The liquid's own velocity at every point, [u..., v...] (0 where no liquid)."""
        g = self.liquid_fraction
        u = [self.u[k] / g[k] if g[k] > NO_LIQUID else 0.0 for k in range(GRID_POINTS)]
        v = [self.v[k] / g[k] if g[k] > NO_LIQUID else 0.0 for k in range(GRID_POINTS)]
        return u + v

    def at(self, values, x, y):
        return self.grid.interpolate(values, x, y)


def place(casting, refs, grid):
    casting.set_reals(refs.placement, [grid.x0, grid.y0, grid.width, grid.height])


def sample(casting, refs, grid):
    """Places the window on `grid` and reads its fields (one fmi2GetReal)."""
    place(casting, refs, grid)
    values = casting.get_reals(refs.fields)
    fields = [values[f * GRID_POINTS:(f + 1) * GRID_POINTS] for f in range(len(WINDOW_FIELDS))]
    return WindowSample(grid, *fields)


# --- CSV in the layout of castfmu's TimeSeriesWriter --------------------------------------


def rust_e(x):
    """Rust's `{:e}` of an f64: the shortest round-trip digits, exponent form."""
    if x != x:
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    sign = "-" if math.copysign(1.0, x) < 0 else ""
    if x == 0.0:
        return sign + "0e0"
    mantissa, _, exponent = repr(abs(x)).partition("e")
    whole, _, fraction = mantissa.partition(".")
    digits = whole + fraction
    exp = int(exponent or 0) + len(whole) - 1
    stripped = digits.lstrip("0")
    exp -= len(digits) - len(stripped)
    digits = stripped.rstrip("0") or "0"
    return f"{sign}{digits[0]}{'.' + digits[1:] if len(digits) > 1 else ''}e{exp}"


class TimeSeriesWriter:
    def __init__(self, path, names):
        self.path = Path(path)
        self.file = open(self.path, "w")
        self.file.write(",".join(f'"{n}"' for n in ["time", *names]) + "\n")
        self.columns = len(names)

    def write_row(self, t, values):
        assert len(values) == self.columns, (len(values), self.columns)
        self.file.write(",".join(rust_e(v) for v in [t, *values]) + "\n")

    def finish(self):
        self.file.close()
        return self.path


# --- one bifilm's life --------------------------------------------------------------------

WAITING, IMMERSED, ENDED = "waiting", "immersed", "ended"
HELD, IMMERSION_OVER, CHAIN_ENDED = "held by the dendrites", "immersion over", "the chain ended"


def real_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


@dataclass
class BifilmRun:
    spec: BifilmSpec
    fmu: LoadedFmu
    phase: str = WAITING
    ended_at: float = None
    end_reason: str = None
    unit: Unit = None
    farfield: list = field(default_factory=list)
    output_names: list = field(default_factory=list)
    outputs: list = field(default_factory=list)
    last: list = field(default_factory=list)
    position: list = None
    liquid_fraction: float = math.nan
    sent: list = field(default_factory=lambda: [0.0] * (2 * GRID_POINTS))
    origins: float = 0.0
    steps: int = 0
    csv: TimeSeriesWriter = None

    def __post_init__(self):
        self.position = self.spec.centre()

    def grid(self):
        w, h = self.spec.size()
        return Grid(self.spec.x0, self.spec.y0, w, h)

    def is_immersed(self):
        return self.phase == IMMERSED

    def immerse(self, t, window, out_dir):
        """Instantiates its FMU, sets its parameters, initialises it at `t` with the far
        field of `window`, writes its first row."""
        unit = Unit(self.fmu, f"bifilm-{self.spec.name}")
        unit.set_parameters(self.spec.config)
        farfield = [unit.vr(n) for f in ("farfield.u", "farfield.v") for n in grid_names(f)]
        self.output_names = real_outputs(self.fmu.md)
        self.outputs = [unit.vr(n) for n in self.output_names]
        self.sent = window.interstitial()
        unit.initialize(t, farfield, self.sent)
        self.farfield, self.unit, self.phase = farfield, unit, IMMERSED
        self.csv = TimeSeriesWriter(out_dir / f"bifilm-{self.spec.name}.csv", [*self.output_names, *CHAIN_COLUMNS])
        self.read(t, window)

    def send(self, window):
        self.sent = window.interstitial()
        if self.unit is not None:
            self.unit.set_reals(self.farfield, self.sent)

    def read(self, t, window):
        """Reads its outputs at `t`, where it is in `window`, writes its row."""
        if self.unit is None:
            return
        values = self.unit.get_reals(self.outputs)
        index = {n: k for k, n in enumerate(self.output_names)}
        cx, cy = values[index["solid.centroid_x"]], values[index["solid.centroid_y"]]
        self.position = [self.spec.x0 + cx, self.spec.y0 + cy]
        self.liquid_fraction = window.at(window.liquid_fraction, *self.position)
        far_max = 0.0
        for k in range(GRID_POINTS):
            far_max = fmax(far_max, hypot(self.sent[k], self.sent[GRID_POINTS + k]))
        self.last = list(values)
        self.csv.write_row(t, [*values, *self.position, self.liquid_fraction, far_max])

    def output(self, name):
        if name in self.output_names and len(self.last) == len(self.output_names):
            return self.last[self.output_names.index(name)]
        return None

    def reason_to_end(self, t, tol):
        if self.liquid_fraction < self.spec.freeze_liquid_fraction:
            return HELD
        if t >= self.spec.start + self.spec.duration - tol:
            return IMMERSION_OVER
        return None

    def end(self, t, reason):
        """Frees its FMU (its last outputs stay), closes its CSV; returns the pore
        origins (1/m3) its feedback rule gives."""
        self.phase, self.ended_at, self.end_reason = ENDED, t, reason
        if self.unit is not None:
            self.unit.free()
            self.unit = None
        if self.csv is not None:
            self.csv.finish()
            self.csv = None
        area = self.output("solid.area_change")
        opened = area is not None and abs(area) >= self.spec.opening_threshold
        if self.spec.feedback == "frozen-in" or (self.spec.feedback == "opened" and opened):
            self.origins = self.spec.origin_density
        else:
            self.origins = 0.0
        return self.origins


# --- the master algorithm ------------------------------------------------------------------


@dataclass
class Counts:
    steps: int = 0
    rollbacks: int = 0
    repeated_passes: int = 0
    max_pass_change: float = 0.0
    smallest_step: float = math.inf


@dataclass
class Timing:
    units: float = 0.0
    exchange: float = 0.0
    states: float = 0.0
    setup: float = 0.0


class Discarded(Exception):
    def __init__(self, unit, reason):
        super().__init__(f"{unit}: {reason}")
        self.unit, self.reason = unit, reason


def first_problem(status):
    """The first discarded unit (name, reason); a failed unit ends the run."""
    for name, (s, reason) in status:
        if s == "failed":
            raise ChainError(f"{name} failed its step: {reason}")
    for name, (s, reason) in status:
        if s == "discarded":
            return name, reason
    return None


def far_field_change(used, reached):
    """Largest far-field change, relative to the largest interstitial speed reached."""
    change = scale = 0.0
    for a, b in zip(used, reached):
        if a is not None and b is not None:
            fa, fb = a.interstitial(), b.interstitial()
            for k in range(2 * GRID_POINTS):
                change = fmax(change, abs(fa[k] - fb[k]))
                scale = fmax(scale, abs(fb[k]))
    return change / scale if scale > 0.0 else change


class Chain:
    def __init__(self, scene, out_dir):
        self.scene, self.out_dir = scene, Path(out_dir)
        self.fmus = {}
        self.casting_fmu = self.load(scene.casting)
        self.casting = self.casting_unit("casting")
        self.reference = self.casting_unit("casting-reference") if scene.master.reference else None
        self.refs = CastingReferences(self.casting)
        md = scene.casting.md
        self.scalar_names = [n for n in real_outputs(md) if "[" not in n]
        self.scalar_vrs = [self.casting.vr(n) for n in self.scalar_names]
        self.casting_csv = TimeSeriesWriter(self.out_dir / "casting.csv", self.scalar_names)
        self.reference_csv = (
            TimeSeriesWriter(self.out_dir / "casting-reference.csv", self.scalar_names) if self.reference else None
        )
        self.bifilms = [BifilmRun(b, self.load(b.config)) for b in scene.bifilms]
        self.pending = deque()  # (bifilm index, density)
        self.origins_sent = 0.0
        self.time = 0.0
        self.timing, self.counts = Timing(), Counts()
        self.write_casting_rows(self.time)
        # Hydrogen dissolved at t = 0, for the balance (an FMU without it: none).
        self.initial_hydrogen = None
        if all(n in self.casting.vrs for n in HYDROGEN):
            self.initial_hydrogen = self.casting.get_reals([self.casting.vr(HYDROGEN[0])])[0]

    def load(self, config):
        key = config.fmu_path.resolve()
        if key not in self.fmus:
            self.fmus[key] = LoadedFmu(config.fmu_path, config.md)
        return self.fmus[key]

    def casting_unit(self, name):
        unit = Unit(self.casting_fmu, name)
        unit.set_parameters(self.scene.casting)
        unit.initialize(0.0)
        return unit

    # the time line

    def run(self):
        end, master = self.scene.master.end, self.scene.master
        limit = math.inf
        tol = TIME_TOLERANCE * master.min_step
        while True:
            self.immerse_due(tol)
            if self.time >= end - tol or self.done():
                return
            nominal = master.immersed_step if any(b.is_immersed() for b in self.bifilms) else master.step
            event = self.next_event(tol)
            planned = min(nominal, limit)
            # Within round-off of the event: land on it, no sliver step after.
            h = event - self.time if event - self.time <= planned * (1.0 + 1e-6) else planned
            try:
                self.attempt(self.time, h)
            except Discarded as d:
                self.counts.rollbacks += 1
                # Half the planned step (not of its stretch to an event).
                half = 0.5 * min(h, planned)
                if half < master.min_step:
                    raise ChainError(
                        f"the step from t = {rust_f(self.time)} s could not be completed: {d.unit} discarded "
                        f"it at every step down to {rust_f(h)} s, and half of it is below master.min_step = "
                        f"{rust_f(master.min_step)} s; the last discard said: {d.reason}. Every result up to "
                        f"t = {rust_f(self.time)} s is written; a smaller master.min_step, a finer preset or "
                        "a gentler scene may get through"
                    ) from None
                limit = half
                continue
            # A step that ends on an event lands on it exactly.
            self.time = event if h == event - self.time else self.time + h
            self.counts.steps += 1
            self.counts.smallest_step = min(self.counts.smallest_step, h)
            limit = math.inf if limit * 2.0 >= nominal else limit * 2.0
            self.after_step(tol)

    def done(self):
        """The casting solid (if its scene stops there), every bifilm ended, every origin applied."""
        all_ended = all(b.phase == ENDED for b in self.bifilms)
        if not (all_ended and not self.pending and self.scene.casting["time.stop_when_solid"]):
            return False
        return self.casting.get_boolean(self.refs.fully_solid)

    def next_event(self, tol):
        event = self.scene.master.end
        for b in self.bifilms:
            t = {WAITING: b.spec.start, IMMERSED: b.spec.start + b.spec.duration}.get(b.phase)
            if t is not None and t > self.time + tol:
                event = min(event, t)
        return event

    def immerse_due(self, tol):
        for k, b in enumerate(self.bifilms):
            if not (b.phase == WAITING and b.spec.start <= self.time + tol):
                continue
            clock = time.perf_counter()
            window = sample(self.casting, self.refs, b.grid())
            b.immerse(self.time, window, self.out_dir)
            self.timing.setup += time.perf_counter() - clock
            # Immersed where the dendrites already hold it: its run ends at once.
            if b.reason_to_end(self.time, tol) == HELD:
                self.end_bifilm(k, HELD)

    # one communication step

    def sample_immersed(self):
        clock = time.perf_counter()
        samples = [sample(self.casting, self.refs, b.grid()) if b.is_immersed() else None for b in self.bifilms]
        self.timing.exchange += time.perf_counter() - clock
        return samples

    def units(self):
        units = [self.casting] + ([self.reference] if self.reference else [])
        return units + [b.unit for b in self.bifilms if b.is_immersed() and b.unit is not None]

    def save_all(self):
        clock = time.perf_counter()
        for u in self.units():
            u.save()
        self.timing.states += time.perf_counter() - clock

    def restore_all(self):
        clock = time.perf_counter()
        for u in self.units():
            u.restore()
        self.timing.states += time.perf_counter() - clock

    def attempt(self, t, h):
        """One communication step, every state saved first; with master.iterations > 1
        repeated (all rolled back) until the far fields settle. Raises Discarded."""
        self.save_all()
        iterations = self.scene.master.iterations
        given = None
        for p in range(iterations):
            if p > 0:
                self.restore_all()
                self.counts.repeated_passes += 1
            used, problem = self.step_units(t, h, given)
            given = None
            if problem is not None:
                self.restore_all()
                raise Discarded(*problem)
            reached = self.sample_immersed()
            change = far_field_change(used, reached)
            self.counts.max_pass_change = change
            if iterations == 1 or change <= self.scene.master.tolerance or p + 1 == iterations:
                self.accept(t + h, reached)
                return
            given = reached

    def step_units(self, t, h, given):
        """The units step once: (the windows the bifilms were given, the first discard)."""
        windows = given
        if windows is None and self.scene.master.algorithm == "jacobi":
            windows = self.sample_immersed()  # Jacobi: every unit from the values at t
        self.send_pending_origin()
        clock = time.perf_counter()
        status = [("casting", self.casting.do_step(t, h))]
        if self.reference:
            status.append((self.reference.name, self.reference.do_step(t, h)))
        self.timing.units += time.perf_counter() - clock
        problem = first_problem(status)
        if problem is not None:
            return [], problem
        if windows is None:
            windows = self.sample_immersed()  # Gauss-Seidel: the casting at t + h
        status = []
        for b, w in zip(self.bifilms, windows):
            if w is None:
                continue
            clock = time.perf_counter()
            b.send(w)
            self.timing.exchange += time.perf_counter() - clock
            clock = time.perf_counter()
            if b.unit is not None:
                status.append((b.unit.name, b.unit.do_step(t, h)))
            self.timing.units += time.perf_counter() - clock
        return windows, first_problem(status)

    def send_pending_origin(self):
        """The oldest pending origin request goes to the casting before its step: the
        window over that bifilm's domain, the cumulative density raised by its share."""
        if not self.pending:
            return
        k, density = self.pending[0]
        b = self.bifilms[k]
        place(self.casting, self.refs, b.grid())
        x, y = b.position
        self.casting.set_reals(self.refs.origin, [x, y, self.origins_sent + density])

    def accept(self, t, reached):
        if self.pending:
            self.origins_sent += self.pending.popleft()[1]
        self.write_casting_rows(t)
        clock = time.perf_counter()
        for b, w in zip(self.bifilms, reached):
            if w is not None:
                b.read(t, w)
                b.steps += 1
        self.timing.exchange += time.perf_counter() - clock

    def after_step(self, tol):
        for k, b in enumerate(self.bifilms):
            if b.is_immersed():
                reason = b.reason_to_end(self.time, tol)
                if reason is not None:
                    self.end_bifilm(k, reason)

    def end_bifilm(self, k, reason):
        density = self.bifilms[k].end(self.time, reason)
        if density > 0.0:
            self.pending.append((k, density))

    def write_casting_rows(self, t):
        self.casting_csv.write_row(t, self.casting.get_reals(self.scalar_vrs))
        if self.reference:
            self.reference_csv.write_row(t, self.reference.get_reals(self.scalar_vrs))

    # the end

    def finish(self):
        """Ends the runs still going, closes every CSV (after an error too)."""
        for k, b in enumerate(self.bifilms):
            if b.is_immersed():
                # Its origins can no longer be applied: they count as unapplied.
                self.end_bifilm(k, CHAIN_ENDED)
        files = [self.casting_csv.finish()]
        if self.reference_csv:
            files.append(self.reference_csv.finish())
        return files

    def unapplied_origins(self):
        total = 0.0
        for _, density in self.pending:
            total += density
        return total

    def porosity_at(self, x, y, size):
        """The porosity at casting point (x, y), with and without the feedback: the
        window centred there (moved inside the casting if need be)."""
        w, h = self.scene.casting["domain.width"], self.scene.casting["domain.height"]
        grid = Grid(
            clamp(x - 0.5 * size[0], 0.0, max(w - size[0], 0.0)),
            clamp(y - 0.5 * size[1], 0.0, max(h - size[1], 0.0)),
            min(size[0], w),
            min(size[1], h),
        )
        with_ = sample(self.casting, self.refs, grid)
        without = sample(self.reference, self.refs, grid) if self.reference else None
        return with_.at(with_.porosity, x, y), (without.at(without.porosity, x, y) if without else None)

    def close(self):
        for b in self.bifilms:
            if b.unit is not None:
                b.unit.free()
        for u in (self.casting, self.reference):
            if u is not None:
                u.free()
        for fmu in self.fmus.values():
            fmu.cleanup()


# --- summary.json ---------------------------------------------------------------------------


def finite_or_none(x):
    return x if x is not None and math.isfinite(x) else None


def hydrogen_balance(casting, initial):
    """The relative hydrogen balance (2.12): (dissolved + in pores - fed through the
    walls - initial) / initial; NaN without hydrogen."""
    dissolved, pores, fed = casting.get_reals([casting.vr(n) for n in HYDROGEN])
    return (dissolved + pores - fed - initial) / initial if initial > 0.0 else math.nan


def summarise(chain, status, wall_time):
    t = chain.timing
    porosity_vr = chain.casting.vr("casting.porosity")
    porosity = chain.casting.get_reals([porosity_vr])[0]
    reference_porosity = chain.reference.get_reals([porosity_vr])[0] if chain.reference else None
    balances = {}
    if chain.initial_hydrogen is not None:
        balances["hydrogen_balance"] = finite_or_none(hydrogen_balance(chain.casting, chain.initial_hydrogen))
        balances["hydrogen_balance_without_feedback"] = (
            finite_or_none(hydrogen_balance(chain.reference, chain.initial_hydrogen)) if chain.reference else None
        )
    bifilms = []
    for b in chain.bifilms:
        started = b.phase != WAITING
        with_, without = chain.porosity_at(*b.position, b.spec.size()) if started else (math.nan, None)
        area = b.output("solid.area_change")
        bifilms.append({
            "name": b.spec.name,
            "mode": b.spec.config.word("coupling.mode"),
            "immersed_at": b.spec.start,
            "ended_at": b.ended_at if b.phase == ENDED else None,
            "end_reason": b.end_reason if b.phase == ENDED else "never immersed",
            "steps": b.steps,
            "start_position": b.spec.centre(),
            "position": b.position,
            "liquid_fraction_at_end": finite_or_none(b.liquid_fraction),
            "area_change": finite_or_none(area) if area is not None else None,
            "origins": b.origins,
            "porosity_at_position": finite_or_none(with_),
            "porosity_at_position_without_feedback": finite_or_none(without) if without is not None else None,
        })
    master_time = t.exchange + t.states
    return {
        "scene": str(chain.scene.path),
        "status": status,
        "end_time": chain.time,
        "wall_time": wall_time,
        "master": {
            "algorithm": ALGORITHMS[chain.scene.master.algorithm],
            "steps": chain.counts.steps,
            "rollbacks": chain.counts.rollbacks,
            "repeated_passes": chain.counts.repeated_passes,
            "smallest_step": finite_or_none(chain.counts.smallest_step),
            "units_time": t.units,
            "exchange_time": t.exchange,
            "state_time": t.states,
            "setup_time": t.setup,
            "master_share": master_time / wall_time if wall_time > 0.0 else 0.0,
        },
        "casting": {
            "porosity": porosity,
            "porosity_without_feedback": reference_porosity,
            "origins_sent": chain.origins_sent,
            **balances,
            "origins_unapplied": chain.unapplied_origins(),
        },
        "bifilms": bifilms,
    }


# --- main -------------------------------------------------------------------------------------


def couple(scene_path, out_dir, fmu_dir, preset=None):
    """Runs the coupled scene, writes the files; returns (summary, files, error)."""
    scene = load_couple_scene(scene_path, preset, fmu_dir)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    wall = time.perf_counter()
    chain = Chain(scene, out_dir)
    try:
        error = None
        try:
            chain.run()
        except ChainError as e:
            error = e
        files = chain.finish()
        files += [out_dir / f"bifilm-{b.spec.name}.csv" for b in chain.bifilms if b.steps > 0 or b.phase != WAITING]
        status = "completed" if error is None else f"failed: {error}"
        summary = summarise(chain, status, time.perf_counter() - wall)
        path = out_dir / "summary.json"
        path.write_text(json.dumps(summary, indent=2, sort_keys=True))
        files.append(path)
    finally:
        chain.close()
    return summary, files, error


def report(summary, files):
    s, m = summary, summary["master"]
    print(f"coupled scene {s['scene']}: {s['status']}")
    print(
        f"  t = {s['end_time']} s in {m['steps']} communication steps ({m['rollbacks']} rollbacks), "
        f"{s['wall_time']:.1f} s wall, master share {100 * m['master_share']:.2f} %"
    )
    c = s["casting"]
    print(f"  casting porosity {c['porosity']:e} (without the feedback {c['porosity_without_feedback']})")
    for b in s["bifilms"]:
        pos = b["position"]
        print(
            f"  bifilm {b['name']}: {b['end_reason']} at t = {b['ended_at']} s, at ({pos[0]:.4f}, {pos[1]:.4f}) m, "
            f"origins {b['origins']:e} /m3, porosity there {b['porosity_at_position']} "
            f"(without {b['porosity_at_position_without_feedback']})"
        )
    for f in files:
        print(f"  wrote {f}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", type=Path, help='coupled scene (TOML with model = "couple")')
    parser.add_argument("--out", type=Path, help="output directory [default: out/<scene name>-fmpy]")
    parser.add_argument("--fmu-dir", type=Path, default=ROOT / "target" / "fmu",
                        help="directory of Casting.fmu and Bifilm.fmu [default: target/fmu]")
    parser.add_argument("--preset", choices=PRESETS, help="preset of every model; overrides the scenes'")
    args = parser.parse_args(argv)
    out = args.out or Path("out") / f"{args.scene.stem}-fmpy"
    try:
        summary, files, error = couple(args.scene, out, args.fmu_dir, args.preset)
    except ChainError as e:
        sys.exit(f"error: {e}")
    report(summary, files)
    if error is not None:
        sys.exit(f"error: {error}")


if __name__ == "__main__":
    main()
