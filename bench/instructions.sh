#!/usr/bin/env bash
# Instructions (callgrind's Ir) of one fixed run of the default scene:
# 20 trajectories of 100 hops on one thread, seed 3. Unlike a time, the
# count does not depend on the machine's load, so a lever can be measured
# while the machine is busy (docs/performance.md).
#   bench/instructions.sh build/saltbed [extra run options, e.g. --set KEY=VALUE]
set -euo pipefail
if [ $# -lt 1 ] || [ ! -f "$1" ] || [ ! -x "$1" ]; then
  echo "instructions.sh: the first argument must be the saltbed binary" >&2
  exit 2
fi
binary=$1; shift
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$binary" run \
  "$here/../assets/scenes/default.toml" --threads 1 --trajectories 20 --hops 100 --seed 3 \
  --out "$work/run" "$@" > /dev/null 2> "$work/stderr"
grep -o "Collected : [0-9]*" "$work/stderr" | awk '{printf "%.4g instructions\n", $3}'
