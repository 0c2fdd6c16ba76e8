// Reading and validating robot files (schema in README.md).
//
// Every error reads "FILE:LINE: FIELD: what is wrong". FIELD is a path into the file; indices
// count from 1 everywhere: links[1] is the first link, gravity[3] the z component, and
// links[2].inertia[4] the Ixy of the second link. LINE is the line toml++ gives the offending
// node; for a missing key it is the line of the table that should hold it (the [[links]] header,
// or line 1 for the top level). Checks run in file order and the first problem is thrown.
#include "dyngen/robot_file.hpp"

#include <toml++/toml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string_view>

namespace dyngen {
namespace {

using Line = toml::source_index;

constexpr std::array<std::string_view, 4> kTopKeys{"name", "convention", "gravity", "links"};
constexpr std::array<std::string_view, 11> kLinkKeys{"joint", "alpha",   "a",       "d",        "theta",  "mass",
                                                     "com",   "inertia", "viscous", "armature", "coulomb"};

std::string format_number(double v) {
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

std::string format_list(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ", ") + format_number(v);
  return out;
}

std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

Line line_of(const toml::node& node) { return std::max<Line>(node.source().begin.line, 1); }

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string element(const std::string& array_path, std::size_t zero_based) {
  return array_path + "[" + std::to_string(zero_based + 1) + "]";
}

bool is_c_identifier(const std::string& s) {
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return !s.empty() && alpha(s[0]) && std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || digit(c); });
}

/// A value found in the file and where it is.
struct Field {
  const toml::node& node;
  std::string path;
  Line line() const { return line_of(node); }
};

class Parser {
 public:
  Parser(std::string file, const LoadOptions& options) : file_(std::move(file)), options_(options) {}
  LoadResult parse(const toml::table& root);

 private:
  std::string message(Line line, const std::string& field, const std::string& what) const {
    return file_ + ":" + std::to_string(line) + ": " + field + ": " + what;
  }
  [[noreturn]] void fail(Line line, const std::string& field, const std::string& what) const {
    throw RobotFileError(message(line, field, what));
  }
  void warn(Line line, const std::string& field, const std::string& what);

  template <std::size_t K>
  void reject_unknown_keys(const toml::table& table, const std::array<std::string_view, K>& known,
                           const std::string& prefix) const;
  Field get(const toml::table& table, std::string_view key, const std::string& prefix) const;
  double number(const Field& f) const;
  template <std::size_t N> std::array<double, N> numbers(const Field& f) const;
  std::string string(const Field& f) const;
  double non_negative(const Field& f) const;

  std::string read_name(const toml::table& root) const;
  Convention read_convention(const toml::table& root) const;
  const toml::array& read_links_array(const toml::table& root) const;
  LinkDescription read_link(const toml::node& node, std::size_t zero_based);
  JointType read_joint(const Field& f) const;
  void check_inertia(const Field& f, const std::array<double, 6>& t);

  std::string file_;
  LoadOptions options_;
  std::vector<std::string> warnings_;
};

void Parser::warn(Line line, const std::string& field, const std::string& what) {
  if (options_.strict) fail(line, field, what + " (an error in strict mode)");
  warnings_.push_back(message(line, field, what));
}

template <std::size_t K>
void Parser::reject_unknown_keys(const toml::table& table, const std::array<std::string_view, K>& known,
                                 const std::string& prefix) const {
  const toml::key* first = nullptr;  // report the first in the file, not the first alphabetically
  for (const auto& [key, value] : table) {
    if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
    if (!first || key.source().begin.line < first->source().begin.line) first = &key;
  }
  if (first) {
    fail(std::max<Line>(first->source().begin.line, 1), join(prefix, first->str()),
         "unknown key '" + std::string(first->str()) + "'");
  }
}

Field Parser::get(const toml::table& table, std::string_view key, const std::string& prefix) const {
  const toml::node* node = table.get(key);
  if (!node) fail(line_of(table), join(prefix, key), "missing key '" + std::string(key) + "'");
  return {*node, join(prefix, key)};
}

double Parser::number(const Field& f) const {
  double v = 0;
  if (const auto* i = f.node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* x = f.node.as_floating_point()) {
    v = x->get();
  } else {
    fail(f.line(), f.path, "expected a number, got " + describe_type(f.node));
  }
  if (!std::isfinite(v)) fail(f.line(), f.path, "must be a finite number, got " + format_number(v));
  return v;
}

template <std::size_t N> std::array<double, N> Parser::numbers(const Field& f) const {
  const toml::array* a = f.node.as_array();
  const std::string expected = "expected an array of " + std::to_string(N) + " numbers";
  if (!a) fail(f.line(), f.path, expected + ", got " + describe_type(f.node));
  if (a->size() != N)
    fail(f.line(), f.path, expected + ", got " + std::to_string(a->size()) + (a->size() == 1 ? " element" : " elements"));
  std::array<double, N> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = number({*a->get(k), element(f.path, k)});
  return out;
}

std::string Parser::string(const Field& f) const {
  const auto* s = f.node.as_string();
  if (!s) fail(f.line(), f.path, "expected a string, got " + describe_type(f.node));
  return s->get();
}

double Parser::non_negative(const Field& f) const {
  const double v = number(f);
  if (v < 0) fail(f.line(), f.path, "must not be negative, got " + format_number(v));
  return v;
}

std::string Parser::read_name(const toml::table& root) const {
  const Field f = get(root, "name", "");
  std::string name = string(f);
  if (!is_c_identifier(name)) {
    fail(f.line(), f.path,
         "'" + name + "' is not a C identifier (letters, digits and '_', not starting with a digit; "
                      "it names the generated code)");
  }
  return name;
}

Convention Parser::read_convention(const toml::table& root) const {
  const Field f = get(root, "convention", "");
  const std::string s = string(f);
  if (s == "standard") return Convention::standard;
  if (s == "modified") return Convention::modified;
  fail(f.line(), f.path, "unknown convention '" + s + "' (expected \"standard\" or \"modified\")");
}

JointType Parser::read_joint(const Field& f) const {
  const std::string s = string(f);
  if (s == "revolute") return JointType::revolute;
  if (s == "prismatic") return JointType::prismatic;
  fail(f.line(), f.path, "unknown joint type '" + s + "' (expected \"revolute\" or \"prismatic\")");
}

const toml::array& Parser::read_links_array(const toml::table& root) const {
  const std::string need = "a robot needs 1 to " + std::to_string(kMaxDof) + " [[links]] tables";
  if (!root.contains("links")) fail(line_of(root), "links", "missing key 'links': " + need);
  const Field f = get(root, "links", "");
  const toml::array* links = f.node.as_array();
  if (!links) fail(f.line(), f.path, "expected an array of [[links]] tables, got " + describe_type(f.node));
  if (links->empty()) fail(f.line(), f.path, "no links: " + need);
  if (links->size() > static_cast<std::size_t>(kMaxDof)) {
    fail(line_of(*links->get(kMaxDof)), f.path,
         "too many links: " + std::to_string(links->size()) + ", at most " + std::to_string(kMaxDof) +
             " (kMaxDof) are supported");
  }
  return *links;
}

LinkDescription Parser::read_link(const toml::node& node, std::size_t zero_based) {
  const std::string prefix = element("links", zero_based);
  const toml::table* t = node.as_table();
  if (!t) fail(line_of(node), prefix, "expected a table, got " + describe_type(node));
  reject_unknown_keys(*t, kLinkKeys, prefix);
  LinkDescription link;
  link.joint = read_joint(get(*t, "joint", prefix));
  link.alpha_deg = number(get(*t, "alpha", prefix));
  link.a = number(get(*t, "a", prefix));
  link.d = number(get(*t, "d", prefix));
  link.theta_deg = number(get(*t, "theta", prefix));
  link.mass = non_negative(get(*t, "mass", prefix));
  link.com = numbers<3>(get(*t, "com", prefix));
  const Field inertia = get(*t, "inertia", prefix);
  link.inertia = numbers<6>(inertia);
  link.viscous = non_negative(get(*t, "viscous", prefix));
  // Optional motor terms (issue #6), 0 when absent: reflected rotor inertia, Coulomb friction.
  if (t->contains("armature")) link.armature = non_negative(get(*t, "armature", prefix));
  if (t->contains("coulomb")) {
    const Field coulomb = get(*t, "coulomb", prefix);
    link.coulomb = numbers<2>(coulomb);
    if (link.coulomb[0] < 0 || link.coulomb[1] > 0)
      fail(coulomb.line(), coulomb.path,
           "Coulomb friction [positive, negative] = [" + format_list({link.coulomb[0], link.coulomb[1]}) +
               "] must oppose the motion: the first (for qd > 0) >= 0, the second (for qd < 0) <= 0");
  }
  check_inertia(inertia, link.inertia);
  return link;
}

void Parser::check_inertia(const Field& f, const std::array<double, 6>& t) {
  const InertiaProblems p = inertia_problems(t);
  if (!p.error.empty()) fail(f.line(), f.path, p.error);
  if (!p.warning.empty()) warn(f.line(), f.path, p.warning);
}

LoadResult Parser::parse(const toml::table& root) {
  reject_unknown_keys(root, kTopKeys, "");
  LoadResult result;
  RobotDescription& robot = result.robot;
  robot.source = file_;
  robot.name = read_name(root);
  robot.convention = read_convention(root);
  robot.gravity = numbers<3>(get(root, "gravity", ""));
  const toml::array& links = read_links_array(root);
  for (std::size_t i = 0; i < links.size(); ++i) robot.links.push_back(read_link(*links.get(i), i));
  result.warnings = std::move(warnings_);
  return result;
}

// ---- code points that toml++ 3.3.0 (Debian 12) cannot be given safely ----
// Its is_non_ascii_horizontal_whitespace() (toml++/impl/unicode_autogenerated.h) reaches
// TOML_UNREACHABLE, i.e. __builtin_unreachable(), undefined behaviour, for the code points below
// instead of returning false, and the parser asks it about every code point outside strings and
// comments, and in a multi-line basic string about the one after a backslash and the first one
// after a line-ending backslash (upstream marzer/tomlplusplus issues 190 and 295, fixed by pull
// request 305). Found by fuzz/fuzz_loaders.cpp.
//
// So toml++ first reads the text with each of them replaced by a stand-in that it classifies as
// it should have classified them (not whitespace, nor anything else); its control flow is then
// that of a correct toml++ on the text itself. A syntax error is reported as it comes, naming the
// code point that is in the file. A text that reads without error is valid TOML; there, such a
// code point can only be in a comment or a string, where toml++ does not ask about it — but for
// the first after a line-ending backslash, which is refused — and the text is read as it is.
bool toml_whitespace_is_undefined(char32_t c) {
  return (c >= 0xA1 && c <= 0x499) || (c >= 0x2C5E && c <= 0x3057 && c != 0x3000) || (c >= 0xFB26 && c <= 0xFEFE);
}

/// The code point at text[i] and its length in bytes; length 0 where the UTF-8 is not valid (toml++
/// rejects it: overlong forms, surrogates, beyond U+10FFFF, bad continuation bytes).
std::pair<char32_t, std::size_t> decode_utf8(std::string_view text, std::size_t i) {
  const auto b = static_cast<unsigned char>(text[i]);
  if (b < 0x80) return {b, 1};
  const std::size_t len = b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
  if (len == 0 || i + len > text.size()) return {0, 0};
  char32_t c = b & (len == 2 ? 0x1Fu : len == 3 ? 0x0Fu : 0x07u);
  for (std::size_t k = 1; k < len; ++k) {
    const auto cont = static_cast<unsigned char>(text[i + k]);
    if ((cont & 0xC0) != 0x80) return {0, 0};
    c = (c << 6) | (cont & 0x3Fu);
  }
  const char32_t min = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
  if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return {0, 0};
  return {c, len};
}

std::string describe_code_point(std::string_view bytes, char32_t c) {
  std::ostringstream os;
  os << "'" << bytes << "' (U+" << std::uppercase << std::hex << std::setw(4) << std::setfill('0')
     << static_cast<std::uint32_t>(c) << ")";
  return os.str();
}

/// Where the text proper begins: toml++ skips a byte-order mark.
std::size_t after_bom(std::string_view text) { return text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0; }

/// Positions as toml++ counts them: lines and code points from 1.
void advance_position(toml::source_position& pos, char32_t c) {
  if (c == '\n') {
    ++pos.line;
    pos.column = 1;
  } else {
    ++pos.column;
  }
}

struct Substitution {
  toml::source_position at;
  std::string original, stand_in;
};
struct SubstitutedText {
  std::string text;
  std::vector<Substitution> substitutions;
};

/// The text with every code point toml_whitespace_is_undefined() replaced by a stand-in of the same
/// length in bytes (so that toml++ reads it in the same blocks), which toml++ classifies safely and
/// correctly for them: U+0500.. for two bytes, U+E000.. (private use) for three, one not in the text.
SubstitutedText substitute_unsafe_code_points(std::string_view text) {
  SubstitutedText out;
  std::string stand_in[4];
  const auto pick = [&](char32_t first) {
    for (char32_t c = first; c < first + 0x100; ++c) {
      std::string utf8 = c < 0x800 ? std::string{static_cast<char>(0xC0 | (c >> 6)), static_cast<char>(0x80 | (c & 0x3F))}
                                   : std::string{static_cast<char>(0xE0 | (c >> 12)),
                                                 static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
                                                 static_cast<char>(0x80 | (c & 0x3F))};
      if (text.find(utf8) == std::string_view::npos) return utf8;
    }
    return std::string();  // every candidate is in the text: the first then, only messages can suffer
  };
  toml::source_position pos{1, 1};
  std::size_t copied = 0;
  for (std::size_t i = after_bom(text); i < text.size();) {
    const auto [c, len] = decode_utf8(text, i);
    if (len == 0) break;  // toml++ stops with an error at invalid UTF-8
    if (toml_whitespace_is_undefined(c)) {
      if (stand_in[len].empty()) {
        stand_in[len] = pick(len == 2 ? 0x500 : 0xE000);
        if (stand_in[len].empty()) stand_in[len] = len == 2 ? "\xD4\x80" : "\xEE\x80\x80";
      }
      out.text.append(text.substr(copied, i - copied)).append(stand_in[len]);
      out.substitutions.push_back({pos, std::string(text.substr(i, len)), stand_in[len]});
      copied = i + len;
    }
    advance_position(pos, c);
    i += len;
  }
  if (!out.substitutions.empty()) out.text.append(text.substr(copied));
  return out;
}

struct UnsafeText {
  toml::source_position at{};
  std::string what;
};

/// In a text that is valid TOML (with the stand-ins), where toml++ would ask about such a code point,
/// if anywhere: the first after a line-ending backslash in a multi-line basic string. (Outside
/// strings and comments, and just after a backslash, it would have been a syntax error; these are
/// checked too, in case this scanner and toml++ ever disagree about where strings are.)
std::optional<UnsafeText> find_unsafe_text(std::string_view text) {
  enum class State { normal, comment, basic, literal, ml_basic, ml_literal, ml_escape, ml_escape_blank, ml_skip };
  State state = State::normal;
  toml::source_position pos{1, 1};
  for (std::size_t i = after_bom(text); i < text.size();) {
    const auto [c, len] = decode_utf8(text, i);
    if (len == 0) return UnsafeText{pos, "invalid UTF-8"};  // not after toml++ read it without error
    const auto quotes = [&, i = i](char q) {  // the run of q starting here
      std::size_t n = 0;
      while (i + n < text.size() && text[i + n] == q) ++n;
      return n;
    };
    const auto unsafe = [&, i = i, c = c, len = len](const std::string& where) {
      return UnsafeText{pos, "toml++ 3.3 cannot read " + describe_code_point(text.substr(i, len), c) + " " + where};
    };
    std::size_t skip = 0;  // further single-byte code points consumed with this one
    switch (state) {
      case State::normal:
        if (toml_whitespace_is_undefined(c)) return unsafe("outside a string or comment");
        if (c == '#') state = State::comment;
        if (c == '"' || c == '\'') {
          if (quotes(static_cast<char>(c)) >= 3) {
            skip = 2;
            state = c == '"' ? State::ml_basic : State::ml_literal;
          } else {
            state = c == '"' ? State::basic : State::literal;
          }
        }
        break;
      case State::comment:
        if (c == '\n') state = State::normal;
        break;
      case State::basic:
        if (c == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) skip = 1;
        if (c == '"' || c == '\n') state = State::normal;
        break;
      case State::literal:
        if (c == '\'' || c == '\n') state = State::normal;
        break;
      case State::ml_literal:
        if (c == '\'' && quotes('\'') >= 3) {
          skip = std::min<std::size_t>(quotes('\''), 5) - 1;
          state = State::normal;
        }
        break;
      case State::ml_escape:        // just after a backslash
      case State::ml_escape_blank:  // after a backslash and blanks
        if (toml_whitespace_is_undefined(c)) return unsafe("after a backslash in a multi-line string");
        if (c == '\n' || c == '\r') {
          state = State::ml_skip;
        } else if (c == ' ' || c == '\t') {
          state = State::ml_escape_blank;
        } else {
          state = State::ml_basic;  // the escaped character (or, after blanks, toml++'s error)
        }
        break;
      case State::ml_skip:  // after a line-ending backslash: blanks and line breaks are skipped
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') break;
        if (toml_whitespace_is_undefined(c))
          return unsafe("as the first character after a line-ending backslash (write it as a \\u escape)");
        state = State::ml_basic;
        [[fallthrough]];
      case State::ml_basic:
        if (c == '\\') {
          state = State::ml_escape;
        } else if (c == '"' && quotes('"') >= 3) {
          skip = std::min<std::size_t>(quotes('"'), 5) - 1;
          state = State::normal;
        }
        break;
    }
    advance_position(pos, c);
    i += len;
    for (; skip > 0; --skip, ++i) advance_position(pos, static_cast<unsigned char>(text[i]));
  }
  return std::nullopt;
}

}  // namespace

/// The tensor must be positive semi-definite (an error) and its principal moments must satisfy
/// the triangle inequality (a warning: such data is usable, but no rigid body has it).
InertiaProblems inertia_problems(const std::array<double, 6>& t) {
  Eigen::Matrix3d I;
  I << t[0], t[3], t[4],  //
      t[3], t[1], t[5],   //
      t[4], t[5], t[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = solver.eigenvalues();  // ascending
  const double scale = l.cwiseAbs().maxCoeff();
  const double psd_tolerance = 1e-12 * std::max(1.0, scale);
  const std::string moments = format_list({l[0], l[1], l[2]});
  InertiaProblems p;
  if (l[0] < -psd_tolerance) p.error = "inertia tensor is not positive semi-definite (eigenvalues " + moments + ")";
  const double triangle_tolerance = 1e-9 * scale + psd_tolerance;
  if (l[0] + l[1] < l[2] - triangle_tolerance)
    p.warning = "principal moments " + moments + " violate the triangle inequality (" + format_number(l[0]) + " + " +
                format_number(l[1]) + " < " + format_number(l[2]) + "): no rigid body has them";
  return p;
}

LoadResult parse_robot(const std::string& text, const std::string& path, const LoadOptions& options) {
  const auto syntax_error = [&](const toml::source_position& where, std::string_view what) {
    return RobotFileError(path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                          ": TOML syntax error: " + std::string(what));
  };
  const auto read = [&](std::string_view toml_text, const std::vector<Substitution>& substitutions) {
    try {
      return toml::parse(toml_text, std::string_view(path));
    } catch (const toml::parse_error& e) {
      const toml::source_position where = e.source().begin;
      std::string what(e.description());
      for (const Substitution& s : substitutions) {  // the message names the code point in the file
        if (s.at != where) continue;
        for (std::size_t k = what.find(s.stand_in); k != std::string::npos; k = what.find(s.stand_in, k + s.original.size()))
          what.replace(k, s.stand_in.size(), s.original);
      }
      throw syntax_error(where, what);
    }
  };
  // Code points that toml++ 3.3.0 mishandles: see toml_whitespace_is_undefined().
  const SubstitutedText substituted = substitute_unsafe_code_points(text);
  if (!substituted.substitutions.empty()) {
    read(substituted.text, substituted.substitutions);  // throws the first syntax error, as it should be
    if (const std::optional<UnsafeText> unsafe = find_unsafe_text(text)) throw syntax_error(unsafe->at, unsafe->what);
  }
  const toml::table root = read(text, {});
  LoadResult result = Parser(path, options).parse(root);
  apply_friction(result.robot, options.friction);
  return result;
}

void apply_friction(RobotDescription& robot, Friction friction) {
  for (LinkDescription& L : robot.links) {
    if (friction != Friction::all) L.coulomb = {0.0, 0.0};
    if (friction == Friction::none) L.viscous = 0.0;
  }
}

LoadResult load_robot_file(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw RobotFileError(path + ": cannot read robot file: is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw RobotFileError(path + ": cannot open robot file" + (error ? std::string(": ") + std::strerror(error) : ""));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw RobotFileError(path + ": cannot read robot file");
  return parse_robot(text.str(), path, options);
}

}  // namespace dyngen
