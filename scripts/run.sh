#!/usr/bin/env bash
# The main job on the PUMA-600 of the seed paper: install what is missing, build, generate the
# torque functions, print the operation counts, and benchmark every formulation (generated and
# interpreted) against Orocos KDL. Results go to build/puma600/ and build/bench/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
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
echo "== dyngen ops $robot"
$dyngen ops "$robot"
$dyngen ops "$robot" --json > build/puma600_ops.json 2>/dev/null
echo
echo "== dyngen base-parameters $robot   (the combinations of parameters the torques depend on)"
$dyngen base-parameters "$robot"
echo
echo "== dyngen-bench (Google Benchmark; about two minutes)"
build/runtime/bench/dyngen-bench --robot "$robot" --ops build/puma600_ops.json --out build/bench
echo
echo "Summary: build/bench/bench.md   chart: build/bench/bench.svg   data: build/bench/bench.json"
