// compare_torques HOST.txt FIRMWARE.txt [SCALE]
// Checks the firmware's float results against the host's double results, both printed by
// main.cpp. Exit 0 when every value agrees, 1 naming each that does not, 2 on a usage or
// format error (a missing file, a truncated run, a line on one side only). A firmware row
// "builtin:<row>" (the --trig builtin build) is checked against the host's <row>.
//
// Error measure, per output i of a row r (one output array of one function, at one state):
//   |firmware - host| / max(S_ri, 1e-4 * max_j S_rj),   S_ri = max over the states of |host_ri|
// i.e. relative to that output's full scale over the 8 states (issue #13: "per-output
// tolerances scaled to ... the output's full scale"), but never to less than 1e-4 of the row's
// largest entry. Why per output: a float evaluation errs by a few float epsilons of the terms it
// adds up, and for a wrist output those are of the wrist's size: tau_6 of the PUMA-600 is below
// 1e-3 N m where tau_2 is ~1e2, so measured against tau_2 alone (as before) even a 100 % error
// in tau_6 passed. Why the 1e-4 floor: outputs that are zero in exact arithmetic but computed
// by cancellation of row-sized terms (entries of Y and Y_B: 1e-17 in double, 5e-8 in float,
// against a row scale of ~16) err by a few epsilons of the row, not of themselves. With the
// floor, 1 % of tau_6 is still at least 5.4e-4 of the denominator at some state, in every tau
// row (measured), far above every tolerance below: a 1 % error in the smallest wrist entry fails.
//
// Tolerance per function (tolerance()): at least 3x, mostly 5-10x, the largest error measured
// over the 8 states (each function's is in docs/firmware-puma600.md), on the 1-2-5 scale; SCALE
// multiplies all of them (to try a tolerance by hand).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using Key = std::pair<std::string, int>;  // row, state
using Rows = std::map<Key, std::vector<double>>;

// Reads "<row> <state> <values...>" lines; '#' lines are comments; "end N" must close it.
bool read_rows(const char *path, Rows &rows) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "compare_torques: cannot read %s\n", path);
    return false;
  }
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    int state = 0;
    if (!(fields >> name >> state)) {
      std::fprintf(stderr, "compare_torques: %s: malformed line: %s\n", path, line.c_str());
      return false;
    }
    if (name == "end") {
      if (state != count) {
        std::fprintf(stderr, "compare_torques: %s: says %d lines, holds %d\n", path, state, count);
        return false;
      }
      return true;
    }
    std::vector<double> values;
    for (std::string v; fields >> v;) values.push_back(std::strtod(v.c_str(), nullptr));
    if (!rows.emplace(Key{name, state}, values).second) {
      std::fprintf(stderr, "compare_torques: %s: %s at state %d twice\n", path, name.c_str(), state);
      return false;
    }
    ++count;
  }
  std::fprintf(stderr, "compare_torques: %s: no \"end\" line, the run did not finish\n", path);
  return false;
}

bool starts_with(const std::string &s, const char *prefix) { return s.compare(0, std::strlen(prefix), prefix) == 0; }

// The function a row belongs to: its name up to '.', without "builtin:".
std::string function_of(const std::string &row) {
  const std::string name = starts_with(row, "builtin:") ? row.substr(8) : row;
  return name.substr(0, name.find('.'));
}

// Measured with GCC 12.2.1 -O2 on QEMU's Cortex-M4F (largest error over the 8 states, libm and
// builtin trig), and the tolerance set from it:
//   every _tau and _tau_sc, tau_p_sc, the L-E D, h, G, D, h, g (N-E), pi:  <= 2.8e-7  -> 2e-6
//   D^-1, forward dynamics (also _p) and its derivatives:                  <= 6.6e-7  -> 5e-6
//   tau_p (perturbed pi) 2.0e-6, pi_B = K pi 1.5e-6:                                  -> 1e-5
//   C (N-E on dual numbers), d tau / d(q, qd):                             4.2e-6     -> 2e-5
//   C from L-E 2.0e-5, Y and Y_B 3.1e-5 (their cancelled zeros):                      -> 1e-4
double tolerance(const std::string &row) {
  const std::string f = function_of(row);
  if (f == "regressor" || f == "base_regressor" || f == "lagrange_euler_coriolis_matrix") return 1e-4;
  if (f == "coriolis_matrix" || f == "inverse_dynamics_derivatives") return 2e-5;
  if (f == "improved_newton_euler_tau_p" || f == "base_parameters") return 1e-5;
  if (f == "inverse_inertia_matrix" || f == "forward_dynamics" || f == "forward_dynamics_p" ||
      f == "forward_dynamics_derivatives")
    return 5e-6;
  return 2e-6;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: compare_torques HOST.txt FIRMWARE.txt [SCALE]\n");
    return 2;
  }
  const double scale_tolerances = argc == 4 ? std::strtod(argv[3], nullptr) : 1;
  Rows host, firmware;
  if (!read_rows(argv[1], host) || !read_rows(argv[2], firmware)) return 2;
  if (host.empty()) {
    std::fprintf(stderr, "compare_torques: %s holds no results\n", argv[1]);
    return 2;
  }
  // Each output's full scale over the states, per row name.
  std::map<std::string, std::vector<double>> full_scale;
  for (const auto &[key, want] : host) {
    std::vector<double> &s = full_scale[key.first];
    s.resize(want.size(), 0.0);
    for (std::size_t i = 0; i < want.size(); ++i) s[i] = std::max(s[i], std::abs(want[i]));
  }
  int mismatches = 0, values = 0;
  double worst = 0, worst_tolerance = 0;
  std::string worst_at;
  std::map<std::string, std::pair<double, double>> worst_per_row;  // row -> error, tolerance
  for (const auto &[key, got] : firmware) {
    const auto &[name, state] = key;
    const std::string host_name = starts_with(name, "builtin:") ? name.substr(8) : name;
    const auto found = host.find(Key{host_name, state});
    if (found == host.end() || found->second.size() != got.size()) {
      std::fprintf(stderr, "compare_torques: %s at state %d: %s\n", name.c_str(), state,
                   found == host.end() ? "not in the host's output" : "wrong number of values");
      return 2;
    }
    const std::vector<double> &want = found->second;
    const std::vector<double> &scale = full_scale[host_name];
    const double row_scale = *std::max_element(scale.begin(), scale.end());
    const double tol = tolerance(name) * scale_tolerances;
    auto &row_worst = worst_per_row[(starts_with(name, "builtin:") ? "builtin:" : "") + function_of(name)];
    row_worst.second = std::max(row_worst.second, tol);
    for (std::size_t i = 0; i < want.size(); ++i) {
      // 1e-30: a row that is zero at every state (a status) must be exactly zero in float too.
      const double error = std::abs(got[i] - want[i]) / std::max({scale[i], 1e-4 * row_scale, 1e-30});
      ++values;
      // A joint for one value per joint; otherwise [row][column] of a matrix with 6 rows.
      char where[128];
      if (want.size() == 6)
        std::snprintf(where, sizeof where, "%s, state %d, joint %zu", name.c_str(), state, i + 1);
      else if (want.size() % 6 == 0)
        std::snprintf(where, sizeof where, "%s, state %d, [%zu][%zu]", name.c_str(), state, i / (want.size() / 6) + 1,
                      i % (want.size() / 6) + 1);
      else
        std::snprintf(where, sizeof where, "%s, state %d, [%zu]", name.c_str(), state, i);
      row_worst.first = std::max(row_worst.first, error);
      if (error > worst) {
        worst = error;
        worst_tolerance = tol;
        worst_at = where;
      }
      if (!(error <= tol)) {  // also catches NaN
        ++mismatches;
        std::printf("MISMATCH %s: firmware %.9g, host %.17g, error %.3g > %g\n", where, got[i], want[i], error, tol);
      }
    }
  }
  // Every host row must have been computed on the target too.
  for (const auto &[key, row] : host) {
    if (!firmware.count(key)) {
      std::fprintf(stderr, "compare_torques: %s at state %d: missing from the firmware's output\n",
                   key.first.c_str(), key.second);
      return 2;
    }
  }
  // One line per function (row name up to its '.'), for the test's table.
  for (const auto &[row, w] : worst_per_row) std::printf("# error %s %.2g %g\n", row.c_str(), w.first, w.second);
  std::printf("compare_torques: %d values in %zu rows, largest error %.3g (%s), tolerance %g: %s\n", values,
              firmware.size(), worst, worst_at.c_str(), worst_tolerance, mismatches ? "FAIL" : "ok");
  if (mismatches) std::printf("compare_torques: %d of %d values out of tolerance\n", mismatches, values);
  return mismatches ? 1 : 0;
}
