#!/usr/bin/env bash
# The main job on the PUMA-600 of the seed paper: install what is missing, build, generate the
# torque functions, print the operation counts, and benchmark every formulation (generated and
# interpreted) against Orocos KDL. Results go to build/puma600/, and the op counts and the
# benchmark to docs/ (ops-puma600.json, bench-puma600.*), from which the README's tables are then
# rewritten (scripts/readme_tables.cmake): one run refreshes every published number but the
# firmware's (docs/firmware-puma600.md, from the firmware test, which this job does not run).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what this job needs: no test framework, no cross toolchain or QEMU (scripts/test.sh adds
# them), and only dyngen and dyngen-bench built.
packages=(build-essential cmake pkg-config libginac-dev libeigen3-dev libfmt-dev libtomlplusplus-dev
          libcli11-dev libssl-dev liborocos-kdl-dev libbenchmark-dev nlohmann-json3-dev liburdfdom-dev)
bash scripts/install_missing.sh "${packages[@]}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDYNGEN_BUILD_TESTS=OFF -DDYNGEN_BUILD_BENCH=ON
cmake --build build -j "$(nproc)" --target dyngen dyngen-bench
dyngen=build/generator/dyngen
robot=robots/puma600.toml

echo "== dyngen check $robot"
$dyngen check "$robot"
echo
echo "== dyngen generate $robot --out build/puma600   (progress and op counts on stderr)"
$dyngen generate "$robot" --out build/puma600
echo
echo "== dyngen eval: the five formulations at one state"
$dyngen eval "$robot" --formulation all --q 0.1,0.2,0.3,0.4,0.5,0.6 --qd 0.7,-0.5,0.3,-0.2,0.9,-1.1 \
  --qdd 1,-2,0.5,3,-1.5,2.5
echo
echo "== dyngen ops $robot   (and docs/ops-puma600.json from the same measurement)"
# Each file is written beside its target and renamed, so an interrupted run leaves docs/ whole.
$dyngen ops "$robot" --json-out docs/ops-puma600.json
echo
echo "== dyngen base-parameters $robot   (the combinations of parameters the torques depend on)"
$dyngen base-parameters "$robot"
echo
echo "== dyngen-bench (Google Benchmark; about two minutes)"
build/runtime/bench/dyngen-bench --robot "$robot" --ops docs/ops-puma600.json --out build/bench
for ext in json md svg; do
  cp "build/bench/bench.$ext" "docs/bench-puma600.$ext.tmp"
  mv "docs/bench-puma600.$ext.tmp" "docs/bench-puma600.$ext"
done
echo
echo "== the README's tables from docs/"
cmake -P scripts/readme_tables.cmake
echo
# Without the competitor's code (../shared/anchors, or DYNGEN_ANCHOR_DIR at configure time) the run
# is complete but has no anchor rows, and the README's anchor table now says so: said last, loudly,
# since a docs refresh from such a run would drop published numbers.
if ! grep -q '^| anchor/' build/bench/bench.md; then
  echo "WARNING: no Pinocchio + CppADCodeGen rows in this run: their code was not found where"
  echo "         DYNGEN_ANCHOR_DIR points (build/CMakeCache.txt); docs/ and the README's anchor table say so."
fi
echo "Summary: docs/bench-puma600.md   chart: docs/bench-puma600.svg   data: docs/bench-puma600.json, docs/ops-puma600.json"
