// Issue #14, item 2: the _batch twins (generator/emit_batch.cpp) against the single-state
// functions they are made from, for every arm of the registry (tests/CMakeLists.txt), double and
// float: every formulation's tau, the forward dynamics (and its status) and the inverse-dynamics
// derivatives, and the _p twins of tau and the forward dynamics (--parameters runtime; the
// derivatives' _p batch, built for two arms only, in test_generated_family.cpp). The
// batch runs the same statements on the same values, lane by lane, so its results must be the
// single call's bit for bit: the generated code here is built with the
// strict flags at the build type's -O level for baseline x86-64, with no FMA for the compiler to
// contract differently in its vector and scalar code. (With -march=native, dyngen-bench reports
// the largest difference in ulp: runtime/bench/batch.cpp.)
//
// Counts 0, 1, W - 1, W, W + 1 and 256 (W = 8 states per block), the arrays one element past
// a 64-byte boundary (so that no row of a block is vector-aligned), and, in the 256, a state
// whose q is all NaN: the forward dynamics must report it (status[k] the single call's return)
// and it must not reach the other states of its block. Then the same functions with every array
// flush against an inaccessible page, the inputs read-only: no read or write beyond the rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <csignal>
#include <cstdio>

#include <sys/mman.h>
#include <unistd.h>

#include "dyngen/formulations.hpp"
#include "generated_registry.hpp"

namespace {

constexpr std::size_t kLanes = 8;  // generator/emit_batch.hpp's kBatchLanes
const std::size_t kCounts[] = {0, 1, kLanes - 1, kLanes, kLanes + 1, 256};
constexpr std::size_t kNanState = 100;  // in the batch of 256
int nan_states_reported = 0;            // NaN states whose forward dynamics' status was not 0

// Arrays of count x size values starting one element past a 64-byte boundary; the rest of the
// allocation is filled with a sentinel that a write past the end would change.
template <class T> struct Rows {
  Rows(std::size_t count, int size) : n(count * static_cast<std::size_t>(size)), storage(n + 16 + 8, sentinel()) {
    auto address = reinterpret_cast<std::uintptr_t>(storage.data());
    const std::size_t skip = (64 - address % 64) % 64 / sizeof(T) + 1;
    data = storage.data() + skip;
  }
  static T sentinel() { return static_cast<T>(-1234.5); }
  bool tail_intact() const {
    for (const T* p = data + n; p < storage.data() + storage.size(); ++p)
      if (std::memcmp(p, &storage.back(), sizeof(T)) != 0) return false;
    return true;
  }
  std::size_t n;
  std::vector<T> storage;
  T* data;
};

template <class T> Rows<T> random_rows(std::size_t count, int size, double range, std::mt19937& rng) {
  Rows<T> r(count, size);
  std::uniform_real_distribution<double> u(-range, range);
  for (std::size_t i = 0; i < r.n; ++i) r.data[i] = static_cast<T>(u(rng));
  return r;
}

// Bit for bit, NaN equal to NaN (its payload is not part of the contract).
template <class T> bool same(T a, T b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(T)) == 0; }

template <class T> int mismatches(const T* single, const T* batch, std::size_t n) {
  int bad = 0;
  for (std::size_t i = 0; i < n; ++i) bad += !same(single[i], batch[i]);
  return bad;
}

// batch(out) fills count rows of n values; single(k, row) computes state k's row alone.
template <class T, class Batch, class Single>
void expect_rows_equal(std::size_t count, int n, Batch batch, Single single, const std::string& what) {
  const auto un = static_cast<std::size_t>(n);
  Rows<T> out(count, n);
  batch(out.data);
  std::vector<T> one(un);
  int bad = 0;
  for (std::size_t k = 0; k < count; ++k) {
    single(k, one.data());
    bad += mismatches(one.data(), out.data + k * un, un);
  }
  EXPECT_EQ(bad, 0) << what;
  EXPECT_TRUE(out.tail_intact()) << what << " wrote past its rows";
}

// The same for a forward dynamics: batch(qdd, status) returns how many states failed, single(k,
// qdd) state k's status. Returns whether the NaN state's single call reported it.
template <class T, class Batch, class Single>
bool expect_forward_equal(std::size_t count, int n, Batch batch, Single single, const std::string& what) {
  const auto un = static_cast<std::size_t>(n);
  Rows<T> qdd_out(count, n);
  std::vector<int> status(count + 1, -7);
  const std::size_t failed = batch(qdd_out.data, status.data());
  std::vector<T> one(un);
  std::size_t expected_failed = 0;
  int bad = 0, bad_status = 0;
  bool nan_reported = false;
  for (std::size_t k = 0; k < count; ++k) {
    const int r = single(k, one.data());
    expected_failed += r != 0;
    bad_status += status[k] != r;
    bad += mismatches(one.data(), qdd_out.data + k * un, un);
    if (k == kNanState && r != 0) nan_reported = true;
  }
  EXPECT_EQ(bad, 0) << what;
  EXPECT_EQ(bad_status, 0) << what << " status";
  EXPECT_EQ(failed, expected_failed) << what;
  EXPECT_EQ(status[count], -7) << what << ": status written past count";
  EXPECT_TRUE(qdd_out.tail_intact()) << what;
  // status may be NULL.
  EXPECT_EQ(batch(qdd_out.data, nullptr), expected_failed) << what << " without status";
  return nan_reported;
}

template <class T> void check_arm(const GeneratedArm& arm, const GeneratedFunctions<T>& g, const char* type) {
  const int n = arm.parameters / 14;  // p = 14 n
  const auto un = static_cast<std::size_t>(n);
  std::mt19937 rng(14);
  // The _p twins (--parameters runtime) take one pi for all the states: the robot file's.
  std::vector<T> pi_vector(static_cast<std::size_t>(arm.parameters));
  g.parameters(pi_vector.data());
  const T* pi = pi_vector.data();
  for (std::size_t count : kCounts) {
    SCOPED_TRACE(arm.name + " " + type + " count " + std::to_string(count));
    Rows<T> q = random_rows<T>(count, n, 3.14159, rng), qd = random_rows<T>(count, n, 2, rng),
            qdd = random_rows<T>(count, n, 5, rng), tau = random_rows<T>(count, n, 20, rng);
    if (count > kNanState)
      for (std::size_t i = 0; i < un; ++i) q.data[kNanState * un + i] = static_cast<T>(NAN);
    auto row = [un](const Rows<T>& r, std::size_t k) { return r.data + k * un; };
    for (std::size_t f = 0; f < g.tau.size(); ++f) {
      const std::string what(dyngen::name(dyngen::kFormulations[f]));
      expect_rows_equal<T>(
          count, n, [&](T* out) { g.tau_batch[f](count, q.data, qd.data, qdd.data, out); },
          [&](std::size_t k, T* one) { g.tau[f](row(q, k), row(qd, k), row(qdd, k), one); }, what + " tau");
      if (!g.tau_p_batch[f]) continue;
      expect_rows_equal<T>(
          count, n, [&](T* out) { g.tau_p_batch[f](count, pi, q.data, qd.data, qdd.data, out); },
          [&](std::size_t k, T* one) { g.tau_p[f](pi, row(q, k), row(qd, k), row(qdd, k), one); }, what + " tau_p");
    }
    // The NaN state exercises a non-zero status inside a batch wherever D depends on q (not on
    // the one-joint arm, whose D and g are constants): counted over all arms below.
    nan_states_reported += expect_forward_equal<T>(
        count, n, [&](T* out, int* status) { return g.forward_dynamics_batch(count, q.data, qd.data, tau.data, out, status); },
        [&](std::size_t k, T* one) { return g.forward_dynamics(row(q, k), row(qd, k), row(tau, k), one); },
        "forward dynamics");
    expect_forward_equal<T>(
        count, n,
        [&](T* out, int* status) { return g.forward_dynamics_p_batch(count, pi, q.data, qd.data, tau.data, out, status); },
        [&](std::size_t k, T* one) { return g.forward_dynamics_p(pi, row(q, k), row(qd, k), row(tau, k), one); },
        "forward dynamics _p");
    {
      std::vector<T> one(un * un * 2);
      Rows<T> dq(count, n * n), dqd(count, n * n);
      g.inverse_dynamics_derivatives_batch(count, q.data, qd.data, qdd.data, dq.data, dqd.data);
      int bad = 0;
      const std::size_t nn = un * un;
      for (std::size_t k = 0; k < count; ++k) {
        g.inverse_dynamics_derivatives(row(q, k), row(qd, k), row(qdd, k), one.data(), one.data() + nn);
        bad += mismatches(one.data(), dq.data + k * nn, nn) + mismatches(one.data() + nn, dqd.data + k * nn, nn);
      }
      EXPECT_EQ(bad, 0) << "inverse-dynamics derivatives";
      EXPECT_TRUE(dq.tail_intact() && dqd.tail_intact());
    }
  }
}

TEST(GeneratedBatch, EqualsTheSingleCallsBitForBit) {
  ASSERT_FALSE(generated_arms().empty());
  for (const GeneratedArm& arm : generated_arms()) {
    check_arm(arm, arm.d, "double");
    check_arm(arm, arm.f, "float");
  }
  EXPECT_GT(nan_states_reported, 0) << "no arm's NaN state reached a non-zero status: the status lanes are untested";
}

// An array of count x size values flush against an inaccessible page: after its last value
// (after = true) or before its first. Any read or write beyond the rows faults, which the
// sentinels of Rows cannot show for a read; read_only() makes the rows' own pages read-only too,
// so that a write into an input faults as well.
template <class T> struct GuardedRows {
  GuardedRows(std::size_t count, int size, bool after) : n(count * static_cast<std::size_t>(size)) {
    page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    data_pages = (n * sizeof(T) + page - 1) / page;
    if (data_pages == 0) data_pages = 1;  // count 0: still a page, never read
    bytes = (data_pages + 1) * page;
    void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return;
    base = static_cast<char*>(m);
    char* guard = after ? base + data_pages * page : base;
    if (mprotect(guard, page, PROT_NONE) != 0) return;
    rows = after ? base : base + page;
    data = after ? reinterpret_cast<T*>(guard) - n : reinterpret_cast<T*>(rows);
    for (std::size_t i = 0; i < n; ++i) data[i] = static_cast<T>(0.25 * static_cast<double>(i % 7) - 0.5);
  }
  bool read_only() { return data && mprotect(rows, data_pages * page, PROT_READ) == 0; }
  ~GuardedRows() {
    if (base) munmap(base, bytes);
  }
  GuardedRows(const GuardedRows&) = delete;
  GuardedRows& operator=(const GuardedRows&) = delete;
  std::size_t n, page = 0, data_pages = 0, bytes = 0;
  char *base = nullptr, *rows = nullptr;
  T* data = nullptr;
};

// A fault ends the process before any gtest message: each call says first what it is.
void say(const std::string& arm, const char* type, bool after, std::size_t count, const char* function) {
  std::fprintf(stderr, "%s %s, guard %s, count %zu: %s\n", arm.c_str(), type, after ? "after" : "before", count, function);
}

template <class T>
void stays_inside(const std::string& arm, const char* type, const GeneratedFunctions<T>& g, int n, int parameters,
                  bool after) {
  for (std::size_t count : kCounts) {
    GuardedRows<T> q(count, n, after), qd(count, n, after), qdd(count, n, after), tau(count, n, after),
        out(count, n, after), dq(count, n * n, after), dqd(count, n * n, after);
    GuardedRows<int> status(count, 1, after);
    ASSERT_TRUE(out.data && dq.data && dqd.data && status.data);
    ASSERT_TRUE(q.read_only() && qd.read_only() && qdd.read_only() && tau.read_only());
    for (std::size_t f = 0; f < g.tau.size(); ++f) {
      say(arm, type, after, count, dyngen::name(dyngen::kFormulations[f]).data());
      g.tau_batch[f](count, q.data, qd.data, qdd.data, out.data);
    }
    say(arm, type, after, count, "forward_dynamics");
    g.forward_dynamics_batch(count, q.data, qd.data, tau.data, out.data, status.data);
    say(arm, type, after, count, "inverse_dynamics_derivatives");
    g.inverse_dynamics_derivatives_batch(count, q.data, qd.data, qdd.data, dq.data, dqd.data);
    GuardedRows<T> pi(1, parameters, after);  // one vector for all the states
    ASSERT_TRUE(pi.data);
    g.parameters(pi.data);
    ASSERT_TRUE(pi.read_only());
    for (std::size_t f = 0; f < g.tau_p_batch.size(); ++f) {
      if (!g.tau_p_batch[f]) continue;
      say(arm, type, after, count, dyngen::name(dyngen::kFormulations[f]).data());
      g.tau_p_batch[f](count, pi.data, q.data, qd.data, qdd.data, out.data);
    }
    say(arm, type, after, count, "forward_dynamics_p");
    g.forward_dynamics_p_batch(count, pi.data, q.data, qd.data, tau.data, out.data, status.data);
  }
}

// The registry's batch functions (every formulation's tau, the forward dynamics, the
// inverse-dynamics derivatives, and the _p twins of tau and the forward dynamics) read only
// their input rows and write only their output rows, at every count: each array ends (then
// starts) at an inaccessible page, the inputs' own pages read-only.
TEST(GeneratedBatch, StaysInsideItsArrays) {
  for (const GeneratedArm& arm : generated_arms()) {
    const int n = arm.parameters / 14;
    for (bool after : {true, false}) {
      stays_inside(arm.name, "double", arm.d, n, arm.parameters, after);
      stays_inside(arm.name, "float", arm.f, n, arm.parameters, after);
    }
  }
}

// The guard itself: the rows can be read, and reading one value past them, or one before
// them, ends the process with SIGSEGV. (Not under AddressSanitizer, whose report of the fault
// in the child would count as a finding.)
TEST(GeneratedBatchDeathTest, GuardPagesFault) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the fault would be reported by AddressSanitizer";
#endif
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  GuardedRows<double> after(9, 6, true), before(9, 6, false);
  ASSERT_TRUE(after.read_only() && before.read_only());
  volatile double sum = after.data[0] + after.data[after.n - 1] + before.data[0] + before.data[before.n - 1];
  (void)sum;
  EXPECT_EXIT(
      {
        volatile double x = after.data[after.n];
        (void)x;
      },
      testing::KilledBySignal(SIGSEGV), "");
  EXPECT_EXIT(
      {
        volatile double x = before.data[-1];
        (void)x;
      },
      testing::KilledBySignal(SIGSEGV), "");
  EXPECT_EXIT(
      {
        after.data[0] = 1.0;
      },
      testing::KilledBySignal(SIGSEGV), "");
}

}  // namespace
