#!/usr/bin/env bash
# Builds the libFuzzer target fuzz/fuzz_loaders.cpp (both robot-file loaders, TOML and URDF) with
# clang, ASan and UBSan, and runs it from a seed corpus of every robot file in the repository.
# Exits non-zero on any crash, uncaught exception, sanitizer report, leak or timeout.
#
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]       fuzz for SECONDS (default 60; 0: only build)
#        scripts/fuzz.sh --run FILE...               run the built target once on each FILE (reproduce)
# Environment: CXX (default clang++), FUZZ_JOBS (default 1, parallel fuzzing processes),
#              FUZZ_BUILD_DIR (default build-fuzz), FUZZ_CXXFLAGS (added to the compiler flags).
# Needs: clang, libclang-rt-14-dev (libFuzzer and the sanitizer runtimes; installed here when
# missing), and what scripts/setup.sh installs (liburdfdom-dev, libtomlplusplus-dev, libeigen3-dev).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=fuzz
seconds=60
files=()
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
if [[ ${1:-} == --run ]]; then
  mode=run
  shift
  files=("$@")
  ((${#files[@]})) || { echo "fuzz.sh: --run needs at least one FILE" >&2; exit 2; }
else
  seconds=${1:-60}
  build_dir=${2:-$build_dir}
  [[ $seconds =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2; }
fi
# clang and its fuzzer/sanitizer runtimes, only when missing.
bash scripts/install_missing.sh clang libclang-rt-14-dev
cxx=${CXX:-clang++}
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
"$cxx" --version | head -1 | grep -q clang || { echo "fuzz.sh: $cxx is not clang; libFuzzer needs clang" >&2; exit 2; }

mkdir -p "$build_dir/obj" "$build_dir/artifacts"
binary=$build_dir/fuzz_loaders

# ---- build: one object per source, rebuilt when a source or a header it includes changed ----
# toml++ is compiled header-only (TOML_HEADER_ONLY=1) so that its parser is instrumented too:
# coverage guidance and ASan/UBSan then reach into it. urdfdom and tinyxml are Debian's
# uninstrumented shared libraries: ASan still sees their heap (leaks, frees) but not their
# out-of-bounds accesses, and the fuzzer gets no coverage from inside them.
sanitize=(-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# fuzz/toml_assert.hpp makes toml++'s checks behave as in Debian's libtomlplusplus.so (see there);
# _GLIBCXX_ASSERTIONS checks the standard library's preconditions (operator[] bounds and more).
cxxflags=(-std=c++20 -g -O1 "${sanitize[@]}" -D_GLIBCXX_ASSERTIONS -DTOML_HEADER_ONLY=1 -DTOML_EXCEPTIONS=1
          -include fuzz/toml_assert.hpp -Iruntime/include -isystem /usr/include/eigen3)
read -r -a extra_flags <<<"${FUZZ_CXXFLAGS:-}"
cxxflags+=("${extra_flags[@]}")
read -r -a pc_cflags <<<"$(pkg-config --cflags urdfdom tinyxml)"
read -r -a pc_libs <<<"$(pkg-config --libs urdfdom tinyxml)"
sources=(fuzz/fuzz_loaders.cpp runtime/src/robot_file.cpp runtime/src/urdf_file.cpp runtime/src/urdf_xml.cpp runtime/src/urdf_off_chain.cpp runtime/src/math.cpp runtime/src/formulations.cpp)
objects=()
relink=0
[[ -x $binary ]] || relink=1
# a change of compiler or flags rebuilds everything
stamp=$build_dir/obj/flags
flags_now="$("$cxx" --version | head -1) ${cxxflags[*]} ${pc_cflags[*]} ${pc_libs[*]}"
if [[ ! -f $stamp || $(cat "$stamp") != "$flags_now" ]]; then
  rm -f "$build_dir"/obj/*.o
  printf '%s' "$flags_now" >"$stamp"
fi
for src in "${sources[@]}"; do
  obj=$build_dir/obj/$(basename "${src%.cpp}").o
  objects+=("$obj")
  stale=0
  if [[ ! -f $obj || ! -f $obj.d || $src -nt $obj ]]; then
    stale=1
  else
    # the dependency file lists every header; any newer than the object makes it stale
    for dep in $(sed -e 's/\\$//' -e 's/^[^:]*://' "$obj.d"); do
      if [[ $dep -nt $obj ]]; then stale=1; break; fi
    done
  fi
  if ((stale)); then
    echo "fuzz.sh: compiling $src"
    nice -n 10 "$cxx" "${cxxflags[@]}" "${pc_cflags[@]}" -MMD -MF "$obj.d" -c "$src" -o "$obj"
    relink=1
  fi
done
if ((relink)); then
  echo "fuzz.sh: linking $binary"
  "$cxx" "${sanitize[@]}" "${objects[@]}" "${pc_libs[@]}" -o "$binary"
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# No leak suppressions: the fuzzer links neither GiNaC nor CLN (fuzz/lsan.supp is sanitize.sh's).

if [[ $mode == run ]]; then
  exec "$binary" -rss_limit_mb=2048 -timeout=10 "${files[@]}"
fi
if ((seconds == 0)); then echo "fuzz.sh: built $binary"; exit 0; fi

# ---- seed corpus: every robot file, good and bad, TOML and URDF ----
seeds=$build_dir/seeds
rm -rf "$seeds"
mkdir -p "$seeds"
for f in robots/*.toml tests/data/arms/*.toml tests/data/bad/*.toml tests/data/urdf/*.urdf fuzz/seeds/*; do
  [[ -f $f ]] && cp "$f" "$seeds/$(echo "$f" | tr / _)"
done
if [[ -d ../shared/urdf ]]; then
  for f in ../shared/urdf/*.urdf; do [[ -f $f ]] && cp "$f" "$seeds/shared_$(basename "$f")"; done
fi
# The Panda loads only with its fingers locked, as the tests do: the options follow a NUL.
[[ -f ../shared/urdf/panda.urdf ]] && { cat ../shared/urdf/panda.urdf; printf '\0lock=panda_finger_joint1=0\nlock=panda_finger_joint2=0.02\n'; } \
  >"$seeds/panda_locked.urdf.opts"
# The working corpus lives on between runs in BUILD_DIR/corpus (a fresh clone starts from seeds).
corpus=$build_dir/corpus
mkdir -p "$corpus"

echo "fuzz.sh: fuzzing for ${seconds}s: $(ls "$seeds" | wc -l) seeds, $(ls "$corpus" | wc -l) inputs in $corpus"
jobs=${FUZZ_JOBS:-1}
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -dict=fuzz/loaders.dict -print_final_stats=1
      -artifact_prefix="$build_dir/artifacts/")
if ((jobs > 1)); then args+=(-fork="$jobs"); fi
status=0
"$binary" "${args[@]}" "$corpus" "$seeds" || status=$?
if ((status != 0)); then
  echo "fuzz.sh: FAILED (exit $status); the input that failed is in $build_dir/artifacts/:" >&2
  ls -l "$build_dir/artifacts/" >&2 || true
  echo "fuzz.sh: reproduce with: bash scripts/fuzz.sh --run $build_dir/artifacts/FILE" >&2
  exit "$status"
fi
echo "fuzz.sh: no crash, leak, sanitizer report or timeout in ${seconds}s"
