#!/usr/bin/env bash
# Behaviour unchanged? Runs every scene in scenes/ at the fast preset with two castfmu
# binaries and compares everything they write (CSV, VTK, PNG, summary.json) byte for
# byte; summary.json is compared without "wall_time" and the metrics measured in wall
# time ("time_per_step"): measurements of the machine rather than of the physics.
#
#   scripts/same_outputs.sh OLD_CASTFMU [NEW_CASTFMU]
#
# NEW_CASTFMU defaults to target/release/castfmu. A before/after check of a refactor:
#   git stash; cargo build --release -p castfmu; cp target/release/castfmu /tmp/castfmu-old
#   git stash pop; cargo build --release -p castfmu; scripts/same_outputs.sh /tmp/castfmu-old
# Exits 1 and lists the files that differ when any does.
set -euo pipefail
cd "$(dirname "$0")/.."

old=${1:?usage: scripts/same_outputs.sh OLD_CASTFMU [NEW_CASTFMU]}
new=${2:-target/release/castfmu}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

differ=0
for scene in scenes/*.toml; do
  name=$(basename "$scene" .toml)
  for side in old new; do
    bin=$old
    [ "$side" = new ] && bin=$new
    if ! "$bin" run "$scene" --preset fast --out "$work/$side/$name" >"$work/$side-$name.log" 2>&1; then
      echo "$name: the $side binary failed (exit code kept in its log):"
      tail -n 3 "$work/$side-$name.log"
    fi
    if [ -f "$work/$side/$name/summary.json" ]; then
      python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
s.pop("wall_time", None)
s["metrics"] = [m for m in s.get("metrics", []) if "wall time" not in m.get("description", "")]
print(json.dumps(s, indent=1))' "$work/$side/$name/summary.json" >"$work/$side/$name/summary.json.cmp"
      rm "$work/$side/$name/summary.json"
    fi
  done
  if diff -rq "$work/old/$name" "$work/new/$name" >"$work/diff-$name.txt"; then
    echo "$name: same ($(find "$work/new/$name" -type f | wc -l) files)"
  else
    differ=1
    echo "$name: DIFFERENT"
    sed 's/^/  /' "$work/diff-$name.txt"
  fi
done
exit $differ
