#!/usr/bin/env bash
# Two safire binaries timed side by side on the 14 000 bench bed: A and B run at the same time,
# one thread each, pinned to the two cores, and swap cores every repeat. This machine's speed
# drifts by up to 40 % within minutes (a shared host), and its two cores differ, so runs one
# after the other cannot resolve a few per cent; runs at the same time, with the cores swapped,
# see the same drift and cancel the core difference. Two copies of one binary give 1.00 +- 0.02.
#
#   bench/safire/pair_ab.sh BINARY_A BINARY_B [REPEATS]
#   (SCENE and STEPS override the scene and the steps per run; the scene's settled bed must
#    exist in the working directory, as `safire bench` needs it)
#
# Prints both binaries' particle-steps per second for every repeat and the geometric mean of
# B / A.
set -euo pipefail
a=$1 b=$2 repeats=${3:-6}
here=$(cd "$(dirname "$0")" && pwd)
scene=${SCENE:-$here/bed_14k.toml}
steps=${STEPS:-1000}
export OMP_WAIT_POLICY=passive
rate() { # core binary
    taskset -c "$1" "$2" bench "$scene" --steps "$steps" --threads 1 --json 2> /dev/null \
        | python3 -c "import json, sys; print(json.load(sys.stdin)['particle_steps_per_second'])"
}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$repeats"); do
    core_a=$((r % 2)) core_b=$(((r + 1) % 2))
    rate "$core_a" "$a" > "$out/a" &
    rate "$core_b" "$b" > "$out/b"
    wait
    echo "$(cat "$out/a") $(cat "$out/b")"
done | python3 -c "
import statistics, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin]
for a, b in rows:
    print(f'A {a / 1e6:6.3f}  B {b / 1e6:6.3f}  M particle-steps/s  B/A {b / a:.3f}')
print(f'B/A geometric mean {statistics.geometric_mean([b / a for a, b in rows]):.3f}')"
