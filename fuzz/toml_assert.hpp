// Force-included (-include) into every translation unit of the fuzzer, before toml++, which the
// fuzzer compiles header-only (instrumented) and without NDEBUG. It makes toml++'s checks behave
// as in the library dyngen links, Debian 12's libtomlplusplus.so (toml++ 3.3.0, GCC 12, NDEBUG),
// while the sanitizers watch what follows:
//
// - TOML_ASSERT_ASSUME(expr), a precondition of a parser function, is no code at all there (GCC 12
//   has no __builtin_assume), and several are not established by their callers on bad input. The
//   code after them then reports a proper toml::parse_error, which is what dyngen prints. Here a
//   violated one is logged once per place and ignored, so that ASan and UBSan see exactly what the
//   library does next. Known, each with a clean error in the Debian build:
//     parse_key()   from parse_table_header() on "[#", "[[[1]]]", "[ ="  (upstream: marzer/
//                   tomlplusplus pull request 301) — "expected bare key starting character ..."
//     parse_value() from parse_array() on "a = [ }", "a = [1, }" — "could not determine value type"
//     parse_time()  from parse_date_time() on "a = 1979-05-27T\x01..." — "expected 2-digit hour"
//   (Not NDEBUG here on purpose: with clang and NDEBUG toml++ turns them into __builtin_assume,
//   whose violation is undefined behaviour that no sanitizer reports. dyngen's builds use GCC.)
// - TOML_ASSERT(expr), an internal invariant, aborts when it fails: a finding.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>

namespace dyngen_fuzz {
inline void toml_assert(bool ok, const char* expr, const char* file, int line) {
  if (ok) return;
  std::fprintf(stderr, "%s:%d: toml++ assertion failed: %s\n", file, line, expr);
  std::abort();
}
inline void toml_precondition(bool ok, const char* expr, const char* file, int line) {
  if (ok) return;
  static std::mutex mutex;
  static std::set<std::string> seen;
  const std::lock_guard<std::mutex> lock(mutex);
  if (seen.insert(std::string(file) + ":" + std::to_string(line)).second)
    std::fprintf(stderr, "%s:%d: toml++ precondition violated, ignored as in Debian's build: %s\n", file, line,
                 expr);
}
}  // namespace dyngen_fuzz

#define TOML_ASSERT(expr) ::dyngen_fuzz::toml_assert(static_cast<bool>(expr), #expr, __FILE__, __LINE__)
#include <toml++/impl/preprocessor.h>
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) \
  ::dyngen_fuzz::toml_precondition(static_cast<bool>(expr), #expr, __FILE__, __LINE__)
