#!/usr/bin/env bash
# How long a "no route" answer takes (issue 23 item 3, issue 22's no-route target): every
# problem of maps/reverse planned for its robot as if it could only drive forward (no
# --reverse, no --rotate-in-place), so most goals cannot be reached. Prints the problem, the
# exit code (5: no feasible path) and the wall time of the whole command, then the largest.
#   cargo build --release && benches/no-route.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/slimepath
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
worst=0
for map in maps/reverse/*.ron; do
    name=$(basename "$map" .ron)
    [ "$name" = suite ] && continue
    case $name in
        *-large-car) robot=large-car ;;
        *-car) robot=ackermann-car ;;
        *-forklift) robot=forklift ;;
        *-rect) robot=rect-diffdrive ;;
    esac
    start=$(date +%s.%N)
    code=0
    "$bin" plan --map "$map" --robot "robots/$robot.urdf" --seed 1 --out "$out/plan.json" -q >/dev/null 2>&1 || code=$?
    took=$(echo "$(date +%s.%N) - $start" | bc)
    printf '%-36s %-14s exit %d  %6.2f s\n' "$name" "$robot" "$code" "$took"
    worst=$(echo "if ($took > $worst) $took else $worst" | bc)
done
printf 'largest: %.2f s\n' "$worst"
