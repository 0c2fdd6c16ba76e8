// libFuzzer target for both robot-file loaders (issue #5, "Robustness"). Built and run by
// scripts/fuzz.sh; see fuzz/README.md.
//
// Every input goes to both loaders:
//   - dyngen::parse_robot (TOML, toml++) gets all the bytes;
//   - dyngen::parse_urdf (urdfdom + tinyxml) gets the bytes up to the first NUL, and the bytes
//     after it are the URDF options, one per line, as `dyngen generate` would pass them:
//         base=LINK   tip=LINK   lock=JOINT=POSITION   gravity=X,Y,Z   strict
//     (a plain .urdf file has no NUL, so every file in the seed corpus is a valid input as is).
// A loader may reject an input only by throwing dyngen::RobotFileError. Anything else — another
// exception (it escapes and libFuzzer reports it as a crash: "deadly signal" after
// std::terminate), a crash, a leak, an ASan or UBSan report, a hang — is a finding.
// A robot that loads is turned into the formulations' model and run through all five
// formulations at rest and at one moving state, so that what a loader accepts is also usable.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "dyngen/formulations.hpp"
#include "dyngen/robot.hpp"
#include "dyngen/robot_file.hpp"
#include "dyngen/urdf_file.hpp"

namespace {

// Options after the NUL; malformed option lines are ignored (the command line validates them).
dyngen::UrdfOptions urdf_options(std::string_view tail, dyngen::LoadOptions& load) {
  dyngen::UrdfOptions o;
  while (!tail.empty()) {
    const std::size_t eol = tail.find('\n');
    const std::string_view line = tail.substr(0, eol);
    tail = eol == std::string_view::npos ? std::string_view() : tail.substr(eol + 1);
    auto value_of = [&](std::string_view key) -> std::optional<std::string> {
      if (line.substr(0, key.size()) != key) return std::nullopt;
      return std::string(line.substr(key.size()));
    };
    auto to_double = [](const std::string& s) { return std::strtod(s.c_str(), nullptr); };
    if (auto v = value_of("base=")) {
      o.base = *v;
    } else if (auto t = value_of("tip=")) {
      o.tip = *t;
    } else if (auto r = value_of("lock-rest=")) {
      o.lock_rest = to_double(*r);
    } else if (auto l = value_of("lock=")) {
      const std::size_t eq = l->rfind('=');
      if (eq != std::string::npos) o.locks.emplace_back(l->substr(0, eq), to_double(l->substr(eq + 1)));
    } else if (auto g = value_of("gravity=")) {
      std::array<double, 3> gravity{};
      std::size_t start = 0;
      for (double& c : gravity) {
        const std::size_t comma = g->find(',', start);
        c = to_double(g->substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma == std::string::npos ? g->size() : comma + 1;
      }
      o.gravity = gravity;
    } else if (line == "strict") {
      load.strict = true;
    } else if (line == "friction=none") {
      load.friction = dyngen::Friction::none;
    }
  }
  return o;
}

void exercise(const dyngen::LoadResult& loaded) {
  const dyngen::RobotDescription& robot = loaded.robot;
  if (robot.dof() < 1 || robot.dof() > dyngen::kMaxDof) std::abort();  // a loader's promise, broken
  const dyngen::Model<double> model = dyngen::build_model<double>(robot);
  const int n = model.n;
  const dyngen::JointVector<double> zero = dyngen::JointVector<double>::Zero(n);
  dyngen::JointVector<double> q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = 0.1 * (i + 1);
    qd[i] = 0.7 - 0.3 * i;
    qdd[i] = 1.0 - 0.5 * i;
  }
  volatile double sink = 0;  // keep the results alive
  for (dyngen::Formulation f : dyngen::kFormulations) {
    sink = sink + dyngen::inverse_dynamics(f, model, zero, zero, zero).sum();
    sink = sink + dyngen::inverse_dynamics(f, model, q, qd, qdd).sum();
  }
  (void)sink;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  try {
    exercise(dyngen::parse_robot(text, "fuzz.toml"));
  } catch (const dyngen::RobotFileError&) {
  }

  const std::size_t nul = text.find('\0');
  dyngen::LoadOptions load;
  const dyngen::UrdfOptions urdf =
      urdf_options(nul == std::string::npos ? std::string_view() : std::string_view(text).substr(nul + 1), load);
  const std::string urdf_text = text.substr(0, nul);
  try {
    exercise(dyngen::parse_urdf(urdf_text, "fuzz.urdf", urdf, load));
  } catch (const dyngen::RobotFileError&) {
  }
  return 0;
}
