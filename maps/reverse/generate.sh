#!/bin/sh
# Regenerates every map of the reversing suite (maps/reverse/suite.ron) with `slimepath generate`;
# the suite's tests check that the files are exactly what this writes.
# Run from the repository root: sh maps/reverse/generate.sh [path/to/slimepath]
set -e
BIN=${1:-target/release/slimepath}

"$BIN" generate --kind dead-end --seed 1 --lane 3 --out maps/reverse/dead-end-1-car.ron
"$BIN" generate --kind dead-end --seed 1 --lane 4.65 --out maps/reverse/dead-end-1-large-car.ron
"$BIN" generate --kind dead-end --seed 1 --lane 3.75 --out maps/reverse/dead-end-1-forklift.ron
"$BIN" generate --kind dead-end --seed 1 --lane 1.95 --out maps/reverse/dead-end-1-rect.ron
"$BIN" generate --kind parallel-parking --seed 1 --lane 3 --out maps/reverse/parallel-parking-1-car.ron
"$BIN" generate --kind parallel-parking --seed 1 --lane 4.65 --out maps/reverse/parallel-parking-1-large-car.ron
"$BIN" generate --kind parallel-parking --seed 1 --lane 3.75 --out maps/reverse/parallel-parking-1-forklift.ron
"$BIN" generate --kind parallel-parking --seed 1 --lane 1.95 --out maps/reverse/parallel-parking-1-rect.ron
"$BIN" generate --kind perpendicular-parking --seed 1 --lane 3 --out maps/reverse/perpendicular-parking-1-car.ron
"$BIN" generate --kind perpendicular-parking --seed 1 --lane 4.65 --out maps/reverse/perpendicular-parking-1-large-car.ron
"$BIN" generate --kind perpendicular-parking --seed 1 --lane 3.75 --out maps/reverse/perpendicular-parking-1-forklift.ron
"$BIN" generate --kind perpendicular-parking --seed 1 --lane 1.95 --out maps/reverse/perpendicular-parking-1-rect.ron
"$BIN" generate --kind u-turn --seed 1 --lane 3 --out maps/reverse/u-turn-1-car.ron
"$BIN" generate --kind u-turn --seed 1 --lane 4.65 --out maps/reverse/u-turn-1-large-car.ron
"$BIN" generate --kind u-turn --seed 1 --lane 3.75 --out maps/reverse/u-turn-1-forklift.ron
"$BIN" generate --kind u-turn --seed 1 --lane 1.95 --out maps/reverse/u-turn-1-rect.ron
"$BIN" generate --kind facing-wall --seed 1 --lane 3 --out maps/reverse/facing-wall-1-car.ron
"$BIN" generate --kind facing-wall --seed 1 --lane 4.65 --out maps/reverse/facing-wall-1-large-car.ron
"$BIN" generate --kind facing-wall --seed 1 --lane 3.75 --out maps/reverse/facing-wall-1-forklift.ron
"$BIN" generate --kind facing-wall --seed 1 --lane 1.95 --out maps/reverse/facing-wall-1-rect.ron
"$BIN" generate --kind dead-end --seed 2 --lane 3.75 --out maps/reverse/dead-end-2-forklift.ron
"$BIN" generate --kind parallel-parking --seed 2 --lane 3 --out maps/reverse/parallel-parking-2-car.ron
"$BIN" generate --kind perpendicular-parking --seed 2 --lane 1.95 --out maps/reverse/perpendicular-parking-2-rect.ron
"$BIN" generate --kind u-turn --seed 2 --lane 4.65 --out maps/reverse/u-turn-2-large-car.ron
"$BIN" generate --kind facing-wall --seed 2 --lane 3 --out maps/reverse/facing-wall-2-car.ron
