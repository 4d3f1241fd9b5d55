#!/bin/sh
# Regenerates every map of the heading-constrained suite (maps/suite/suite.ron) with
# `slimepath generate`; the suite's tests check that the files are exactly what this writes.
# Run from the repository root: sh maps/suite/generate.sh [path/to/slimepath]
set -e
BIN=${1:-target/release/slimepath}

"$BIN" generate --kind parking --seed 1 --lane 4 --out maps/suite/parking-1-car.ron
"$BIN" generate --kind parking --seed 1 --lane 6.2 --out maps/suite/parking-1-large-car.ron
"$BIN" generate --kind parking --seed 1 --lane 5 --out maps/suite/parking-1-forklift.ron
"$BIN" generate --kind parking --seed 1 --lane 2.6 --out maps/suite/parking-1-rect.ron
"$BIN" generate --kind racks --seed 1 --lane 3 --out maps/suite/racks-1-car.ron
"$BIN" generate --kind racks --seed 1 --lane 4.65 --out maps/suite/racks-1-large-car.ron
"$BIN" generate --kind racks --seed 1 --lane 3.75 --out maps/suite/racks-1-forklift.ron
"$BIN" generate --kind racks --seed 1 --lane 1.95 --out maps/suite/racks-1-rect.ron
"$BIN" generate --kind clutter --seed 1 --lane 1.5 --out maps/suite/clutter-1-car.ron
"$BIN" generate --kind clutter --seed 1 --lane 2.3 --out maps/suite/clutter-1-large-car.ron
"$BIN" generate --kind clutter --seed 1 --lane 1.9 --out maps/suite/clutter-1-forklift.ron
"$BIN" generate --kind clutter --seed 1 --lane 1 --out maps/suite/clutter-1-rect.ron
"$BIN" generate --kind blocks --seed 1 --lane 3.5 --out maps/suite/blocks-1-car.ron
"$BIN" generate --kind blocks --seed 1 --lane 5.4 --out maps/suite/blocks-1-large-car.ron
"$BIN" generate --kind blocks --seed 1 --lane 4.4 --out maps/suite/blocks-1-forklift.ron
"$BIN" generate --kind blocks --seed 1 --lane 2.3 --out maps/suite/blocks-1-rect.ron
"$BIN" generate --kind corridor --seed 1 --lane 3 --out maps/suite/corridor-1-car.ron
"$BIN" generate --kind corridor --seed 1 --lane 4.65 --out maps/suite/corridor-1-large-car.ron
"$BIN" generate --kind corridor --seed 1 --lane 3.75 --out maps/suite/corridor-1-forklift.ron
"$BIN" generate --kind corridor --seed 1 --lane 1.95 --out maps/suite/corridor-1-rect.ron
"$BIN" generate --kind track --seed 1 --lane 2.6 --out maps/suite/track-1-car.ron
"$BIN" generate --kind track --seed 1 --lane 4.05 --out maps/suite/track-1-large-car.ron
"$BIN" generate --kind track --seed 1 --lane 3.25 --out maps/suite/track-1-forklift.ron
"$BIN" generate --kind track --seed 1 --lane 1.7 --out maps/suite/track-1-rect.ron
"$BIN" generate --kind parking --seed 2 --lane 4 --out maps/suite/parking-2-car.ron
"$BIN" generate --kind racks --seed 2 --lane 3.75 --out maps/suite/racks-2-forklift.ron
"$BIN" generate --kind clutter --seed 2 --lane 2.3 --out maps/suite/clutter-2-large-car.ron
"$BIN" generate --kind blocks --seed 2 --lane 2.3 --out maps/suite/blocks-2-rect.ron
"$BIN" generate --kind corridor --seed 2 --lane 3 --out maps/suite/corridor-2-car.ron
"$BIN" generate --kind track --seed 2 --lane 3.25 --out maps/suite/track-2-forklift.ron
"$BIN" generate --kind clutter --seed 3 --lane 1 --free-goal-heading --out maps/suite/clutter-3-rect-free.ron
"$BIN" generate --kind blocks --seed 3 --lane 3.5 --free-goal-heading --out maps/suite/blocks-3-car-free.ron
