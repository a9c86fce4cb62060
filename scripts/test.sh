#!/usr/bin/env bash
# The whole test suite, what CI runs after scripts/setup.sh:
#   format, lints, import cycles and function lengths, pack the FMUs, Rust tests (unit, cross-crate, packaging), fmpy tests.
# Closes with one line "total: N passed, N failed" (Rust and Python tests added up).
set -euo pipefail
cd "$(dirname "$0")/.."

# The FMU build needs zig from the venv (cargo-zigbuild runs `python3 -m ziglang`).
export PATH="$PWD/.venv/bin:$PATH"
# Colour codes make CI logs unreadable.
export CARGO_TERM_COLOR=never

step() { printf '\n=== %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all --check

step "cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --release -- -D warnings

step "the house: no import cycle between sibling modules, no function over 150 lines"
python3 scripts/import_cycles.py core/src master/src fmus/fmi2/src fmus/casting/src fmus/bifilm/src
long=$(python3 scripts/long_functions.py --limit 150 core/src fmus/fmi2/src fmus/casting/src fmus/bifilm/src master/src)
if [ -n "$long" ]; then
  echo "functions over 150 lines (split them into named stages):"
  echo "$long"
  exit 1
fi

step "pack the FMUs (target/fmu/)"
cargo run --release -p castfmu -- pack

step "cargo test --workspace --release"
rust_log=$(mktemp)
py_log=$(mktemp)
trap 'rm -f "$rust_log" "$py_log"' EXIT
# Release, like clippy and pack above: the three share one build of the dependencies.
set +e
cargo test --workspace --release 2>&1 | tee "$rust_log"
rust_rc=${PIPESTATUS[0]}
set -e
rust_passed=$(grep -Eo '^test result: .* ([0-9]+) passed' "$rust_log" | grep -Eo '[0-9]+ passed' | awk '{s+=$1} END {print s+0}' || true)
rust_failed=$(grep -Eo '^test result: .* ([0-9]+) failed' "$rust_log" | grep -Eo '[0-9]+ failed' | awk '{s+=$1} END {print s+0}' || true)
if [ "$rust_rc" -ne 0 ]; then
  echo "total: $rust_passed passed, $((rust_failed > 0 ? rust_failed : 1)) failed"
  echo "cargo test failed (exit $rust_rc)"
  exit 1
fi
if [ "$rust_passed" -eq 0 ]; then
  echo "cargo test ran no test"
  exit 1
fi

step "pytest tests/python (fmpy)"
set +e
.venv/bin/pytest tests/python -q -p no:cacheprovider 2>&1 | tee "$py_log"
py_rc=${PIPESTATUS[0]}
set -e
py_passed=$(tail -n 3 "$py_log" | grep -Eo '[0-9]+ passed' | grep -Eo '[0-9]+' || echo 0)
py_failed=$(tail -n 3 "$py_log" | grep -Eo '[0-9]+ (failed|error)' | grep -Eo '[0-9]+' | awk '{s+=$1} END {print s+0}' || true)
case "$py_rc" in
  0) ;;
  # Exit 5 is "no test collected": the fmpy tests exist, so that is a failure here.
  5) echo "total: $rust_passed passed, 1 failed"; echo "pytest collected no test in tests/python"; exit 1 ;;
  *) echo "total: $((rust_passed + py_passed)) passed, $((py_failed > 0 ? py_failed : 1)) failed"; echo "pytest failed (exit $py_rc)"; exit 1 ;;
esac

echo
echo "test.sh took $((SECONDS / 60)) min $((SECONDS % 60)) s"
echo "total: $((rust_passed + py_passed)) passed, 0 failed"
