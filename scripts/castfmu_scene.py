"""castfmu scene files as FMU start values.

Every key of a scene file is also an FMU parameter of the same dotted name
(`boundary.bottom.htc`, `alloy.k_l`, ...). Enumerations are words in a scene
(`microsegregation = "scheil"`) and Integer parameters in the FMU, whose description
lists the codes ("... (0 = lever, 1 = scheil)"); this module maps one to the other.
"""

import re
import tomllib
from pathlib import Path

_CODES = re.compile(r"(-?\d+) = ([^,()]+)")


def flatten(table, prefix=""):
    """{'boundary': {'bottom': {'htc': 1500}}} -> {'boundary.bottom.htc': 1500}"""
    out = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, name + "."))
        else:
            out[name] = value
    return out


def enum_codes(description):
    """'Thermal condition (0 = insulated, 1 = fixed, 2 = convective)' -> {'insulated': 0, ...}"""
    return {word.strip(): int(code) for code, word in _CODES.findall(description or "")}


def load_scene(path):
    with open(Path(path), "rb") as f:
        return flatten(tomllib.load(f))


def start_values(scene, model_description):
    """(start values for fmpy, scene keys that are not FMU parameters)."""
    variables = {v.name: v for v in model_description.modelVariables}
    values, skipped = {}, []
    for name, value in scene.items():
        v = variables.get(name)
        if v is None or v.causality != "parameter":
            skipped.append(name)
            continue
        if isinstance(value, str):
            codes = enum_codes(v.description)
            if value not in codes:
                raise ValueError(f"{name} = {value!r}: the FMU knows {sorted(codes)}")
            value = codes[value]
        values[name] = value
    return values, skipped
