#include "provenance.hpp"

#include <fmt/core.h>
#include <openssl/evp.h>

#include <cctype>

#include "templates.hpp"

namespace dyngen::gen {

namespace {

std::string ginac_version() {
  return fmt::format("{}.{}.{}", GINACLIB_MAJOR_VERSION, GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION);
}

std::string formulation_list(const std::vector<Formulation>& fs) {
  if (fs.size() == kFormulations.size()) return "each formulation of the seed paper";
  std::string s;
  for (std::size_t i = 0; i < fs.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", name(fs[i]));
  return s;
}

std::string simplify_summary(const SimplifyOptions& o) {
  std::string s;
  auto add = [&](bool on, const char* name) { s += fmt::format("{}{}{}", s.empty() ? "" : ", ", on ? "" : "no ", name); };
  add(o.fold, "fold");
  add(o.trig, "trig");
  add(o.cse, "cse");
  add(o.factor, "factor");
  add(o.group, "group");
  return s;
}

// s as a C string literal.
std::string c_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == '?') {  // '?': no trigraphs
      out += fmt::format("\\{:03o}", static_cast<unsigned char>(ch));
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

// A URDF arm's joints by name, in the order of q, and the links its frames are those of; nothing
// for a robot file (whose generated/ must not change).
std::string urdf_names(const RobotDescription& robot) {
  if (robot.urdf_base.empty()) return "";
  const std::string macro = macro_name(robot);
  std::string names;
  for (const LinkDescription& L : robot.links) names += (names.empty() ? "" : ", ") + c_string(L.joint_name);
  return fmt::format("/* URDF: q[i] and tau[i] are the position and effort of joint i of this list, gravity is in the\n"
                     " * base link's frame, and the chain ends at the tip link (dyngen check prints its frames). */\n"
                     "#define {0}_JOINT_NAMES {{{1}}}\n#define {0}_BASE_LINK {2}\n#define {0}_TIP_LINK {3}\n",
                     macro, names, c_string(robot.urdf_base), c_string(robot.urdf_tip));
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

std::string version_text() { return fmt::format("dyngen {}\nGiNaC {}\n", DYNGEN_VERSION, ginac_version()); }

std::string macro_name(const RobotDescription& robot) {
  std::string macro = robot.name;
  for (char& ch : macro) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return macro;
}

std::string source_text(const GenerateOptions& options, const std::string& file, const std::string& title,
                        const std::string& ops, const std::string& header, const std::string& kernel,
                        const std::string& functions) {
  return fmt::format(fmt::runtime(templates::source), fmt::arg("file", file), fmt::arg("version", DYNGEN_VERSION),
                     fmt::arg("source", options.source_name), fmt::arg("sha256", options.source_sha256),
                     fmt::arg("regenerate", options.regenerate), fmt::arg("formulation", title),
                     fmt::arg("simplify", simplify_summary(options.simplify)), fmt::arg("ginac", ginac_version()),
                     fmt::arg("ops", ops), fmt::arg("header", header), fmt::arg("kernel", kernel),
                     fmt::arg("functions", functions));
}

std::string header_text(const RobotDescription& robot, const GenerateOptions& options, const std::string& file,
                        const std::vector<ScalarType>& types, const std::string& declarations) {
  const std::string macro = macro_name(robot);
  std::string what = formulation_list(options.formulations);
  if (options.parameters == Parameters::runtime)
    what += fmt::format(",\n * with the dynamic parameters an argument pi[{}_PARAMETERS] (suffix _p): per link, link 1\n"
                        " * first, m, m*rbar (3), inertia about the link origin (Ixx Ixy Iyy Ixz Iyz Izz, Pinocchio's order; Ixy = -sum m x y), viscous,\n"
                        " * Coulomb for qd > 0, for qd < 0, rotor inertia (runtime/include/dyngen/parameters.hpp);\n"
                        " * {}_parameters() of the baked regressor file gives the robot file's pi", macro, robot.name);
  return fmt::format(fmt::runtime(templates::header), fmt::arg("file", file), fmt::arg("version", DYNGEN_VERSION),
                     fmt::arg("source", options.source_name), fmt::arg("sha256", options.source_sha256),
                     fmt::arg("regenerate", options.regenerate), fmt::arg("dof", robot.dof()),
                     fmt::arg("robot", robot.name), fmt::arg("urdf", urdf_names(robot)),
                     fmt::arg("guard", macro + "_DYNAMICS" + (options.parameters == Parameters::runtime ? "_P" : "") + "_H"),
                     fmt::arg("macro", macro), fmt::arg("formulations", what),
                     fmt::arg("scalars", types.size() == 2 ? "Every function has a float twin with the suffix _f."
                                         : types[0] == ScalarType::float_ ? "Every function is in float (suffix _f)."
                                                                          : "Every function is in double."),
                     fmt::arg("declarations", declarations));
}

}  // namespace dyngen::gen
