// compare_torques HOST.txt FIRMWARE.txt [TOLERANCE]
// Checks the firmware's float results against the host's double results, both printed by
// main.cpp. Exit 0 when every value agrees, 1 naming each that does not, 2 on a usage or
// format error (a missing file, a truncated run, a line on one side only).
//
// Error measure, per value v_i of a row (one function at one state):
//   |firmware_i - host_i| / max(|host_i|, 1e-3 * max_j |host_j|, 1e-9)
// Relative to the value itself where it is of the row's size. A float evaluation errs by a few
// float epsilons of the terms it adds up, and those are of the size of the row's largest value
// (the joint torque that carries the arm's weight, the diagonal of D), not of an element that
// cancels to nearly zero: tau_1 at rest is exactly 0 in double and ~1e-6 in float. So the
// denominator never drops below 1e-3 of the row's largest magnitude; at a 1e-3 tolerance that
// admits there an absolute error of 1e-6 of the row's scale, about 8 float epsilons.
// The 1e-9 floor only keeps an all-zero row (h at rest) from dividing by zero.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using Key = std::pair<std::string, int>;  // function, state
using Rows = std::map<Key, std::vector<double>>;

// Reads "<function> <state> <values...>" lines; '#' lines are comments; "end N" must close it.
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

}  // namespace

int main(int argc, char **argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: compare_torques HOST.txt FIRMWARE.txt [TOLERANCE]\n");
    return 2;
  }
  const double tolerance = argc == 4 ? std::strtod(argv[3], nullptr) : 1e-3;
  Rows host, firmware;
  if (!read_rows(argv[1], host) || !read_rows(argv[2], firmware)) return 2;
  if (host.empty()) {
    std::fprintf(stderr, "compare_torques: %s holds no results\n", argv[1]);
    return 2;
  }
  int mismatches = 0, values = 0;
  double worst = 0;
  std::string worst_at;
  for (const auto &[key, want] : host) {
    const auto &[name, state] = key;
    const auto found = firmware.find(key);
    if (found == firmware.end() || found->second.size() != want.size()) {
      std::fprintf(stderr, "compare_torques: %s at state %d: %s\n", name.c_str(), state,
                   found == firmware.end() ? "missing from the firmware's output" : "wrong number of values");
      return 2;
    }
    const std::vector<double> &got = found->second;
    double scale = 0;
    for (double v : want) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < want.size(); ++i) {
      const double denominator = std::max({std::abs(want[i]), 1e-3 * scale, 1e-9});
      const double error = std::abs(got[i] - want[i]) / denominator;
      ++values;
      // D is a 6x6 matrix: name its element; every other row is one value per joint.
      char where[96];
      if (want.size() == 36)
        std::snprintf(where, sizeof where, "%s, state %d, D[%zu][%zu]", name.c_str(), state, i / 6 + 1, i % 6 + 1);
      else
        std::snprintf(where, sizeof where, "%s, state %d, joint %zu", name.c_str(), state, i + 1);
      if (error > worst) {
        worst = error;
        worst_at = where;
      }
      if (!(error <= tolerance)) {  // also catches NaN
        ++mismatches;
        std::printf("MISMATCH %s: firmware %.9g, host %.17g, error %.3g > %g\n", where, got[i], want[i], error,
                    tolerance);
      }
    }
  }
  for (const auto &[key, row] : firmware) {
    if (!host.count(key)) {
      std::fprintf(stderr, "compare_torques: %s at state %d: only in the firmware's output\n", key.first.c_str(),
                   key.second);
      return 2;
    }
  }
  std::printf("compare_torques: %d values in %zu rows, largest error %.3g (%s), tolerance %g: %s\n", values,
              host.size(), worst, worst_at.c_str(), tolerance, mismatches ? "FAIL" : "ok");
  if (mismatches) std::printf("compare_torques: %d of %d values differ by more than %g\n", mismatches, values, tolerance);
  return mismatches ? 1 : 0;
}
