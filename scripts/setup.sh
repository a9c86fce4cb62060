#!/usr/bin/env bash
# Installs everything castfmu needs on a fresh machine of this kind (Debian 12, rustup
# toolchain, CPython 3.11). Idempotent: a second run only checks.
#  - Debian: unzip for inspecting FMUs, binutils (readelf) for the glibc check,
#    libclang-dev for bindgen (fmi-sys), fonts-dejavu-core (the font of the PNG pictures),
#    a C compiler and valgrind for the C master of the tests (tests/c/)
#  - Python venv .venv: fmpy (FMI master + validator), pytest, ziglang (a linker that
#    targets glibc 2.28, so the FMU binaries load on older Linux), dask[distributed]
#    (scripts/sweep_dask.py: sweeps on a LocalCluster or any Dask scheduler)
#  - cargo-zigbuild: drives cargo with zig as the linker
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
command -v readelf >/dev/null || need_apt+=(binutils)
command -v unzip >/dev/null || need_apt+=(unzip)
# castfmu embeds DejaVu Sans for the text of its PNG pictures (master/build.rs)
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || need_apt+=(fonts-dejavu-core)
# fmi-sys (FMI 2.0 C types, used by the importer and the header check) runs bindgen
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
# the C master (tests/c/master.c) is compiled with the system compiler and run under valgrind
command -v cc >/dev/null || need_apt+=(gcc libc6-dev)
command -v valgrind >/dev/null || need_apt+=(valgrind)
if [ ${#need_apt[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${need_apt[@]}"
fi

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/pip install --quiet --disable-pip-version-check -r scripts/requirements.txt

if ! command -v cargo-zigbuild >/dev/null; then
  cargo install --locked cargo-zigbuild --version 0.24.1
fi
