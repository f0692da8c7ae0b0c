#!/usr/bin/env bash
# A long run with its invariants checked at its end (docs/reliability.md, "Load"): the thesis'
# wet 2D bed (examples/safire/scenes/thesis_2d_wet.toml: 14 000 particles, V^ = 1e-3, six
# nozzles at u0 = 1.2 m/s) settled at the thesis' step, then fluidized for DURATION s of
# simulated time at a quarter of it (dt = 6.45e-6 s, the gas every 80 steps: 5.16e-4 s as in
# the scene), where the energy books close to the scheme's error (docs/validation.md, "safire:
# the DEM engine"), with a checkpoint and a snapshot every simulated second. At the end it
# checks: every particle kept, the liquid's integer units at the end equal to those at the
# start, and the energy residual within 1 % of the energy dissipated; prints the summary and
# PASS or FAIL.
#   bench/safire/long_run.sh SAFIRE DURATION [THREADS] [WORK]
# (about 430 s of wall time per simulated second on one core.)
set -euo pipefail

if [[ $# -lt 2 ]]; then
    echo "usage: $0 SAFIRE DURATION [THREADS] [WORK]" >&2
    exit 2
fi
safire=$1
duration=$2
threads=${3:-1}
work=${4:-safire-out/long_run}
root=$(cd "$(dirname "$0")/../.." && pwd)
scene=$root/examples/safire/scenes/thesis_2d_wet.toml

mkdir -p "$work/out"
# The scene at a quarter of its step: three lines of its text replaced (data, never run).
sed -e 's/^step = 2\.58e-5 .*/step = 6.45e-6/' \
    -e 's/^step_ratio = 20 .*/step_ratio = 80/' \
    -e 's/^directory = .*/&\ncsv_every = 0.1\ncheckpoint_every = 1.0\npng_every = 1.0/' \
    "$scene" > "$work/long_run.toml"
for expected in "step = 6.45e-6" "step_ratio = 80" "checkpoint_every = 1.0"; do
    grep -q "^$expected" "$work/long_run.toml" || {
        echo "$scene no longer has the lines this script replaces" >&2
        exit 1
    }
done

# Settled once: a WORK that holds the settled bed runs from it again.
if [[ ! -f $work/out/settled.bed ]]; then
    "$safire" settle "$scene" --output "$work/out" --threads "$threads" > "$work/settle.txt"
fi
/usr/bin/time -v -o "$work/run.time" "$safire" run "$work/long_run.toml" --output "$work/out" \
    --duration "$duration" --threads "$threads" --energy-balance --json > "$work/summary.json"

# field KEY: the number KEY of safire's JSON report.
field() {
    local value
    value=$(grep -o "\"$1\": [-+0-9.eE]*" "$work/summary.json" | head -n 1 | cut -d' ' -f2)
    [[ $value =~ ^[-+0-9.eE]+$ ]] || { echo "no number '$1' in safire's report" >&2; exit 1; }
    echo "$value"
}

tr ',' '\n' < "$work/summary.json"
echo
failed=0
check() { # check WHAT CONDITION...
    local what=$1
    shift
    if "$@"; then echo "kept: $what"; else echo "FAILED: $what"; failed=1; fi
}
check "particles $(field particles_at_start) -> $(field particles)" \
    test "$(field particles_at_start)" = "$(field particles)"
check "liquid units $(field liquid_units_at_start) -> $(field liquid_units_at_end)" \
    test "$(field liquid_units_at_start)" = "$(field liquid_units_at_end)"
residual=$(field energy_residual_over_dissipated)
check "energy residual $residual of the dissipated energy (within 1 %)" \
    awk -v r="$residual" 'BEGIN { exit !(r < 0.01 && r > -0.01) }'
grep "Maximum resident\|Elapsed" "$work/run.time"
if [[ $failed -eq 0 ]]; then echo PASS; else echo FAIL; exit 1; fi
