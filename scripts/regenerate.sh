#!/usr/bin/env bash
# Regenerates generated/ from robots/ with the dyngen in build/ (tests/drift.cmake checks that
# the committed generated/ is exactly this): for each arm the baked functions in
# generated/<name>/, and the improved Newton-Euler and forward dynamics with the parameters an
# argument in generated/runtime/<name>/ (the default --out of --parameters runtime).
set -euo pipefail
cd "$(dirname "$0")/.."
dyngen=${DYNGEN:-build/generator/dyngen}
mkdir -p generated/runtime
for robot in robots/*.toml; do
  "$dyngen" generate "$robot" --quiet
  "$dyngen" generate "$robot" --parameters runtime --formulation improved_newton_euler --extra forward_dynamics --quiet
done
