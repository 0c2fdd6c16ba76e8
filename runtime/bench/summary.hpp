// dyngen-bench results and what is made of them: the Markdown table, bench.json and bench.svg.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dyngen_bench {

/// Operation counts, as in the generated sources' "// ops:" comments.
struct Ops {
  long mul = 0, add = 0, div = 0, sin = 0, cos = 0;
};

/// What a benchmark runs; the SVG colours and the table groups by it.
enum class Kind { generated, generated_sc, generated_float, interpreted, kdl, anchor, trig };
// "generated", "generated sc", "float", "interpreted", "KDL", "Pinocchio+CppADCodeGen", "trig"
const char* kind_name(Kind k);

struct Result {
  std::string name;         // the Google Benchmark name, e.g. "generated/improved_newton_euler"
  Kind kind = Kind::generated;
  std::string formulation;  // dyngen::name(f) for a torque benchmark, else empty
  std::string function;     // the generated C function, for its op counts; else empty
  std::vector<double> ns;   // CPU ns per call, one value per repetition
  double median_ns = 0;     // the median of ns (or Google Benchmark's median aggregate)
  double allocs_per_call = 0;
  std::optional<Ops> ops;
  std::string counterpart;  // an anchor row: the dyngen row computing the same with the same flags
};

struct Machine {
  std::string cpu;       // "model name" of /proc/cpuinfo
  int logical_cpus = 0;  // "processor" entries of /proc/cpuinfo
  std::string compiler;  // of dyngen-bench and the generated library
  std::string libraries; // Google Benchmark, KDL, Eigen versions
  std::string flags;     // optimisation of the timed code
};

struct Report {
  std::string robot;       // arm name
  std::string robot_file;  // path it was read from
  Machine machine;
  int states = 0;
  unsigned seed = 0;
  std::vector<std::string> benchmark_args;  // the Google Benchmark flags in effect
  std::vector<Result> results;               // in registration order
};

Machine this_machine();

/// Table-2 of the paper (IBM PC/XT, seconds): formulation name -> run time; improved N-E is 1.
const std::map<std::string, double>& paper_table2();

/// The median of the rows named `name`, or nullopt.
std::optional<double> median_of(const Report& r, const std::string& name);

/// An anchor row's time over its counterpart's (how many times faster dyngen is), or nullopt.
std::optional<double> ratio_to_counterpart(const Report& r, const Result& x);

std::string markdown(const Report& r);  // machine, summary table, Table-2 comparison, anchor
std::string json(const Report& r);      // every number
std::string svg(const Report& r);       // horizontal bars, log-scale ns per call

/// Writes `text` to a temporary beside `path` and renames it over `path`. Throws on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace dyngen_bench
