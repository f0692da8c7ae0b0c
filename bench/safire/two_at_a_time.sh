# Sourced by the long-run scripts: `two_at_a_time FUNCTION ARG...` calls FUNCTION ARG for every
# ARG, two calls at a time (each on one core of the two), and fails if any call fails.
two_at_a_time() {
    local fn=$1 first second
    shift
    while [ $# -gt 0 ]; do
        "$fn" "$1" &
        first=$!
        second=
        if [ $# -gt 1 ]; then
            "$fn" "$2" &
            second=$!
        fi
        wait "$first"
        [ -z "$second" ] || wait "$second"
        shift $(($# > 1 ? 2 : 1))
    done
}
