#!/usr/bin/env bash
# Peak memory per particle of safire's 3D beds, dry, wet (liquid bridges, V^ = 1e-2) and
# sintering (solid bridges, iron at 1273 K), and the largest bed a memory budget holds.
#
#   bench/safire/memory_per_particle.sh [SAFIRE_BINARY]
#
# Environment (all optional):
#   MEMORY_SIZES       particle counts of the settled beds (default "5000 10000 20000"; at most
#                      29160, the insertion lattice of the fixed box)
#   MEMORY_LAWS        laws measured (default "dry wet solid")
#   MEMORY_LARGE       particles of the dry check bed (default 1500000; 0 skips it)
#   MEMORY_BUDGET_GIB  the memory a bed may take (default 21.6: 24 GiB less 10 %)
#   MEMORY_DIR         work directory (default a new temporary one, removed at the end)
#
# Every bed lies in the same box, 30 x 30 x 45 mm, with the same gas grid, 6 x 6 x 9 cells of
# 5 mm: only the particles grow, so the slope of peak memory against the particle count is the
# cost of one particle and the intercept the fixed part (program, scene, walls, gas grid).
# The particles are the thesis' 1 mm glass beads (k = 800 N/m, e = 0.9, mu = 0.3,
# dt = 2.58e-5 s), inserted on the 1.1 d_p lattice and settled for 0.12 s (`safire settle`).
# Each settled bed is then measured in a fresh process each time, on one thread:
#   - `safire run` (gas at u0 = 0.3 m/s) for 30 steps: the DEM, the gas and their coupling;
#   - `safire bench` for 30 steps: the DEM alone, and the neighbor-list slots per particle.
# Both renumber the particles every 5 steps ([run] sort_every = 5), and `run` writes a checkpoint
# every 10 steps, so the peak holds what a long run's worst step holds: both history arrays of
# the slots, the renumbering's copies and a checkpoint's image. The peak is the process's VmHWM
# (/proc/self/status), which safire reports as peak_memory_bytes; gnuplot, started by `run`
# for its plot, is another process and not counted. The settle's peak (/usr/bin/time's maximum
# resident size) is printed beside them.
#
# glibc's malloc maps a block of its own only above a threshold that it raises, up to 32 MiB,
# each time such a block is freed; below it, blocks come from the heap, where arrays freed and
# grown again at every rebuild leave holes. A bed of a million particles has its arrays above
# 32 MiB, mapped, and a small bed measured with glibc's default would cost a third more per
# particle than a large one. So the measurements fix the threshold at 128 KiB
# (MALLOC_MMAP_THRESHOLD_=131072), where the small beds' arrays are mapped as a large bed's are;
# the check measures its large bed with both.
#
# The gas grid's own cost per cell is measured apart: the middle dry bed run again with
# 12 x 12 x 18 cells. The largest bed counts its gas grid as growing with it at bed A's
# cells per particle (bench/safire/bed_a/bed_a.toml: 12 x 12 x 30 cells for 150 000).
#
# The check: MEMORY_LARGE dry particles on the insertion lattice (settled for one step), in a
# 120 x 120 x 150 mm box with the same 5 mm cells (24 x 24 x 30), measured by `run` as above;
# predicted from the same lattice at the small sizes (in the small box) and the gas cost per
# cell. A lattice bed has fewer slots per particle than a settled one, so the check tests the
# straight line out to the large count, not the settled beds' slope itself; the two slopes
# together give the cost of one slot.
#
# One thread (OMP_NUM_THREADS=1): per-thread buffers add a little with more threads.
# Run time: about 5 minutes of CPU (8 minutes on the 2 shared cores), the check 71 s of it.
set -euo pipefail
shopt -s inherit_errexit
here=$(cd "$(dirname "$0")" && pwd)
safire=${1:-$here/../../build/release/examples/safire/safire}
sizes=${MEMORY_SIZES:-5000 10000 20000}
laws=${MEMORY_LAWS:-dry wet solid}
large=${MEMORY_LARGE:-1500000}
budget_gib=${MEMORY_BUDGET_GIB:-21.6}
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive MALLOC_MMAP_THRESHOLD_=131072

integer() { [[ $1 =~ ^[0-9]+$ ]] || { echo "not an integer: '$1'" >&2; exit 2; }; }
for n in $sizes; do
    integer "$n"
    ((n >= 1 && n <= 29160)) || { echo "MEMORY_SIZES: $n outside [1, 29160]" >&2; exit 2; }
done
integer "$large"
((large <= 1670000)) || { echo "MEMORY_LARGE: $large above 1670000 (the large box)" >&2; exit 2; }
[[ $budget_gib =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "MEMORY_BUDGET_GIB: not a number" >&2; exit 2; }
for law in $laws; do
    case $law in dry | wet | solid) ;; *) echo "MEMORY_LAWS: unknown law '$law'" >&2; exit 2 ;; esac
done
[ -x "$safire" ] || { echo "no safire binary at $safire" >&2; exit 2; }
safire=$(cd "$(dirname "$safire")" && pwd)/$(basename "$safire")

if [ -n "${MEMORY_DIR:-}" ]; then
    work=$MEMORY_DIR
    mkdir -p "$work"
else
    work=$(mktemp -d "${TMPDIR:-/tmp}/safire-memory.XXXXXX")
    trap 'rm -rf -- "$work"' EXIT
fi
cd "$work"

step=2.58e-5
steps=30
duration=$(awk -v s="$step" -v n="$steps" 'BEGIN { printf "%.6e", s * n }')

# scene NAME LAW COUNT BOX GAS SETTLE: writes NAME.toml. BOX is small or large, GAS
# coarse (5 mm cells) or fine (2.5 mm, small box only), SETTLE settled or lattice.
scene() {
    local name=$1 law=$2 count=$3 box=$4 gas=$5 settle=$6 width height cells settle_for
    case $box in
        small) width=0.03 height=0.045 ;;
        large) width=0.12 height=0.15 ;;
    esac
    case $box/$gas in
        small/coarse) cells="6, 6, 9" ;;
        small/fine) cells="12, 12, 18" ;;
        large/coarse) cells="24, 24, 30" ;;
    esac
    case $settle in
        settled) settle_for=0.12 ;;
        lattice) settle_for=$step ;; # one step: the lattice as inserted
    esac
    {
        cat << EOF
[bed]
dimension = 3
width = $width
depth = $width
height = $height

[particles]
count = $count
diameter = 1.0e-3
density = 2650.0

[contact]
law = "linear"
stiffness = 800.0
restitution = 0.9
friction = 0.3
EOF
        case $law in
            wet) printf '\n[contact.liquid]\nvolume_hat = 1.0e-2\n' ;;
            solid)
                cat << 'EOF'

[contact.sintering]
material = "iron"
temperature = 1273.0
normal_strength = 4.0e6
shear_strength = 1.6e7
bond_friction = 0.3
walls = "sinter"
EOF
                ;;
        esac
        cat << EOF

[time]
step = $step
accept_unstable_step = true

[settle]
duration = $settle_for
spacing = 1.1

[run]
skin = 0.3
sort_every = 5

[output]
directory = "out/$name"
checkpoint_every = $(awk -v s="$step" 'BEGIN { printf "%.6e", 10 * s }')

[gas]
cells = [$cells]
superficial_velocity = 0.3
step_ratio = 10
EOF
    } > "$name.toml"
}

# field KEY: the number KEY of the JSON object on stdin (safire's --json report).
field() {
    local value
    value=$(grep -o "\"$1\": [-+0-9.eE]*" | head -n 1 | cut -d' ' -f2)
    [[ $value =~ ^[-+0-9.eE]+$ ]] || { echo "no number '$1' in safire's report" >&2; exit 1; }
    echo "$value"
}

# measure NAME [default]: settles NAME.toml's bed, then prints
# "settle_peak run_peak bench_peak slots_per_particle" (bytes), and with `default` one more
# run's peak under glibc's own malloc threshold.
measure() {
    local name=$1 out run_peak bench_out bench_peak settle_peak slots default_peak=""
    /usr/bin/time -f "%M" -o "$name.settle.time" "$safire" settle "$name.toml" --threads 1 \
        --json > "$name.settle.json" 2> "$name.settle.err" || { cat "$name.settle.err" >&2; exit 1; }
    settle_peak=$(tail -n 1 "$name.settle.time")
    integer "$settle_peak"
    settle_peak=$((settle_peak * 1024))
    out=$("$safire" run "$name.toml" --threads 1 --duration "$duration" --json 2> "$name.run.err") \
        || { cat "$name.run.err" >&2; exit 1; }
    run_peak=$(field peak_memory_bytes <<< "$out")
    if [ "${2:-}" = default ]; then
        out=$(env -u MALLOC_MMAP_THRESHOLD_ "$safire" run "$name.toml" --threads 1 \
            --duration "$duration" --json 2> "$name.run.err") || { cat "$name.run.err" >&2; exit 1; }
        default_peak=$(field peak_memory_bytes <<< "$out")
    fi
    bench_out=$("$safire" bench "$name.toml" --threads 1 --steps "$steps" --json \
        2> "$name.bench.err") || { cat "$name.bench.err" >&2; exit 1; }
    bench_peak=$(field peak_memory_bytes <<< "$bench_out")
    slots=$(field neighbor_slots_per_particle <<< "$bench_out")
    echo "$settle_peak $run_peak $bench_peak $slots $default_peak"
    rm -rf -- "out/$name" # the bed and checkpoints: a large bed's take hundreds of MB
}

# fit: reads "n y" lines, prints "slope intercept" of the least-squares line.
fit() {
    awk '{ n++; sx += $1; sy += $2; sxx += $1 * $1; sxy += $1 * $2 }
         END { if (n < 2) { print "need two sizes" > "/dev/stderr"; exit 1 }
               b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
               printf "%.6g %.6g\n", b, a }'
}

mib() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1048576 }'; }

echo "beds: 30 x 30 x 45 mm box, 6 x 6 x 9 gas cells, settled 0.12 s; $steps steps, 1 thread;" \
    "MALLOC_MMAP_THRESHOLD_=$MALLOC_MMAP_THRESHOLD_"
printf "%-6s %9s %8s %10s %9s %10s\n" law particles slots settle_MiB run_MiB bench_MiB
declare -A run_points bench_points slot_points
for law in $laws; do
    run_points[$law]="" bench_points[$law]="" slot_points[$law]=""
    for n in $sizes; do
        scene "${law}_$n" "$law" "$n" small coarse settled
        result=$(measure "${law}_$n")
        read -r settle_peak run_peak bench_peak slots <<< "$result"
        printf "%-6s %9d %8.2f %10s %9s %10s\n" "$law" "$n" "$slots" "$(mib "$settle_peak")" \
            "$(mib "$run_peak")" "$(mib "$bench_peak")"
        run_points[$law]+="$n $run_peak"$'\n'
        bench_points[$law]+="$n $bench_peak"$'\n'
        slot_points[$law]+="$n $(awk -v n="$n" -v s="$slots" 'BEGIN { print n * s }')"$'\n'
    done
done

# The gas grid's cost per cell: the middle size, dry, with 8 times the cells.
read -ra size_list <<< "$sizes"
middle=${size_list[1]:-${size_list[0]}}
scene gas_coarse dry "$middle" small coarse settled
scene gas_fine dry "$middle" small fine settled
result=$(measure gas_coarse)
read -r _ coarse_peak _ _ <<< "$result"
result=$(measure gas_fine)
read -r _ fine_peak _ _ <<< "$result"
per_cell=$(awk -v f="$fine_peak" -v c="$coarse_peak" \
    'BEGIN { printf "%.6g", (f - c) / (12 * 12 * 18 - 6 * 6 * 9) }')
echo
echo "gas grid: $per_cell bytes per cell (dry, $middle particles, run: 6 x 6 x 9 cells" \
    "$(mib "$coarse_peak") MiB, 12 x 12 x 18 cells $(mib "$fine_peak") MiB)"
# Bed A's gas cells per particle: 12 x 12 x 30 / 150 000.
cells_per_particle=$(awk 'BEGIN { printf "%.6g", 12 * 12 * 30 / 150000 }')

echo
echo "slopes over the sizes (least squares); largest bed: $budget_gib GiB, less the fixed part," \
    "over bytes_per_particle + $cells_per_particle gas cells x $per_cell bytes"
printf "%-6s %14s %18s %10s %16s %13s\n" law slots_added bytes_per_particle fixed_MiB \
    bench_per_particle largest_bed
for law in $laws; do
    result=$(printf "%s" "${run_points[$law]}" | fit)
    read -r slope intercept <<< "$result"
    result=$(printf "%s" "${bench_points[$law]}" | fit)
    read -r bench_slope _ <<< "$result"
    result=$(printf "%s" "${slot_points[$law]}" | fit)
    read -r slot_slope _ <<< "$result"
    [ "$law" = dry ] && dry_slope=$slope dry_slots=$slot_slope
    awk -v law="$law" -v b="$slope" -v a="$intercept" -v bb="$bench_slope" -v g="$budget_gib" \
        -v pc="$per_cell" -v cp="$cells_per_particle" -v s="$slot_slope" \
        'BEGIN { n = (g * 1073741824 - a) / (b + cp * pc)
                 printf "%-6s %14.2f %18.0f %10.1f %16.0f %13.0f\n", law, s, b, a / 1048576, bb, n }'
done
echo "(slots_added: neighbor-list slots per particle added, the slope of the slot count)"

if ((large > 0)); then
    echo
    lattice_points="" lattice_slot_points=""
    for n in $sizes; do
        scene "lattice_$n" dry "$n" small coarse lattice
        result=$(measure "lattice_$n")
        read -r _ peak _ slots <<< "$result"
        lattice_points+="$n $peak"$'\n'
        lattice_slot_points+="$n $(awk -v n="$n" -v s="$slots" 'BEGIN { print n * s }')"$'\n'
    done
    result=$(printf "%s" "$lattice_points" | fit)
    read -r lslope lintercept <<< "$result"
    result=$(printf "%s" "$lattice_slot_points" | fit)
    read -r lslots _ <<< "$result"
    if [ -n "${dry_slope:-}" ]; then
        awk -v b="$dry_slope" -v s="$dry_slots" -v lb="$lslope" -v ls="$lslots" \
            'BEGIN { printf "one slot (dry, settled beds against lattice beds): %.0f bytes;" \
                            " a particle without slots: %.0f bytes\n", (b - lb) / (s - ls),
                            lb - ls * (b - lb) / (s - ls) }'
    fi
    scene lattice_large dry "$large" large coarse lattice
    start=$(date +%s)
    result=$(measure lattice_large default)
    read -r large_settle large_peak _ large_slots large_default <<< "$result"
    seconds=$(($(date +%s) - start))
    awk -v n="$large" -v b="$lslope" -v a="$lintercept" -v pc="$per_cell" -v m="$large_peak" \
        -v md="$large_default" -v ms="$large_settle" -v s="$large_slots" -v ls="$lslots" \
        -v t="$seconds" \
        'BEGIN { p = a + b * n + pc * (24 * 24 * 30 - 6 * 6 * 9)
                 printf "check: %d dry particles on the lattice, %.2f slots per particle, " \
                        "120 x 120 x 150 mm, 24 x 24 x 30 cells, %d s\n", n, s, t
                 printf "  small lattice beds: %.0f bytes per particle (%.2f slots added), " \
                        "fixed %.1f MiB\n", b, ls, a / 1048576
                 printf "  run: predicted %.1f MiB, measured %.1f MiB (%+.1f %%); " \
                        "with glibc'"'"'s own threshold %.1f MiB (%+.1f %%)\n", p / 1048576,
                        m / 1048576, 100 * (m - p) / p, md / 1048576, 100 * (md - p) / p
                 printf "  settle: %.1f MiB\n", ms / 1048576 }'
fi
