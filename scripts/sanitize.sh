#!/usr/bin/env bash
# Builds the library, the generator and the tests with AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer in a separate build directory, and runs the whole test suite there.
# Fails on any failing test and on any sanitizer report, also one from a process whose exit
# status a test does not look at (dyngen run by a CMake-script test, or while building the
# example in the 'package' test): reports go to files, which are printed and counted at the end.
#
# Usage: scripts/sanitize.sh [BUILD_DIR]     (default build-asan)
# Environment: CC, CXX (default: the system's, GCC), JOBS (default: the number of CPUs).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-asan}
jobs=${JOBS:-$(nproc)}

logs=$PWD/$build_dir/sanitizer-reports
rm -rf "$logs"
mkdir -p "$logs"
# The options hold for the build too: it runs dyngen (generated code of every arm) and the test
# executables (test discovery). log_path: one file per reporting process, PREFIX.PID; a clean
# process writes none.
# hard_rss_limit_mb: a process that runs away with memory is stopped with a report, not the machine.
asan="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:hard_rss_limit_mb=6144"
export ASAN_OPTIONS="$asan:log_path=$logs/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# Leaks at exit of CLN's static objects, and nothing else: see fuzz/lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

status=0
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 -g1, not RelWithDebInfo's -O2 -g: line tables are all a report's stack trace needs, and
# GCC's variable tracking at -O2 -g on the template-heavy files (the generator, the tests that
# instantiate every formulation) was most of this script's time; -O1 is what ASan recommends.
build_flags="-O1 -g1 -DNDEBUG"
# The generated code of a few arms only, which between them have both DH conventions, prismatic
# joints, one joint, and a URDF chain: compiling every arm's straight-line code with the
# sanitizers took most of CI's time and adds no coverage of the generator or the runtime, which
# run in full (the plain build compiles and tests every arm).
test_arms="puma600;mdh_prismatic;prismatic_first;one_joint;skew_arm"
nice -n 10 cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Sanitize -DDYNGEN_BUILD_BENCH=OFF \
  "-DDYNGEN_TEST_ARMS=$test_arms" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_C_FLAGS_SANITIZE="$build_flags" -DCMAKE_CXX_FLAGS_SANITIZE="$build_flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" ||
  status=$?
((status)) || nice -n 10 cmake --build "$build_dir" -j "$jobs" || status=$?
# The firmware test cross-compiles for the target, where no sanitizer runs, and the drift test
# regenerates every arm of robots/ twice to compare bytes: the plain build runs both.
((status)) || nice -n 10 ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" \
  -E "firmware_cortex_m4f|generated_matches_committed_and_is_deterministic" ||
  status=$?

shopt -s nullglob
reports=("$logs"/*)
if ((${#reports[@]})); then
  echo "sanitize.sh: ${#reports[@]} sanitizer report(s):" >&2
  for r in "${reports[@]}"; do
    echo "==== $r" >&2
    cat "$r" >&2
  done
  ((status)) || status=1
fi
if ((status)); then
  echo "sanitize.sh: FAILED" >&2
  exit "$status"
fi
echo "sanitize.sh: all tests pass under ASan and UBSan, no sanitizer report"
