// Operation counts: "// ops:" comments of the generated sources, and an optional JSON file.
#include "ops.hpp"

#include <array>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dyngen_bench {

std::map<std::string, Ops> generated_ops(const std::filesystem::path& dir) {
  static const std::regex ops_line(R"(^// ops: (\d+) mul, (\d+) add, (\d+) div, (\d+) sin, (\d+) cos\s*$)");
  static const std::regex function_line(R"(\bvoid\s+(\w+)\s*\()");
  std::map<std::string, Ops> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::string line;
    std::optional<Ops> pending;  // the counts of the function whose definition comes next
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_match(line, m, ops_line)) {
        pending = Ops{std::stol(m[1]), std::stol(m[2]), std::stol(m[3]), std::stol(m[4]), std::stol(m[5])};
      } else if (pending && std::regex_search(line, m, function_line)) {
        out[m[1]] = *pending;
        pending.reset();
      }
    }
  }
  return out;
}

namespace {

/// Just enough JSON: a value tree, numbers as double.
struct Json {
  enum class Type { null, boolean, number, string, array, object } type = Type::null;
  double number = 0;
  std::string string;
  std::vector<Json> items;        // array elements, or object values
  std::vector<std::string> keys;  // object keys, parallel to items
};

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}
  Json document() {
    Json v = value();
    skip();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  std::string text() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\\') {
        if (i_ >= s_.size()) fail("bad escape");
        c = s_[i_++];
        if (c == 'u') {  // keep ASCII, replace the rest: names and counts are ASCII
          if (i_ + 4 > s_.size()) fail("bad \\u escape");
          const long cp = std::stol(s_.substr(i_, 4), nullptr, 16);
          i_ += 4;
          c = cp < 128 ? static_cast<char>(cp) : '?';
        } else if (c == 'n') c = '\n';
        else if (c == 't') c = '\t';
        else if (c == 'r') c = '\r';
        else if (c == 'b') c = '\b';
        else if (c == 'f') c = '\f';
      }
      out += c;
    }
    expect('"');
    return out;
  }
  Json value() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    Json v;
    const char c = s_[i_];
    if (c == '{') {
      v.type = Json::Type::object;
      ++i_;
      if (eat('}')) return v;
      do {
        skip();
        v.keys.push_back(text());
        expect(':');
        v.items.push_back(value());
      } while (eat(','));
      expect('}');
    } else if (c == '[') {
      v.type = Json::Type::array;
      ++i_;
      if (eat(']')) return v;
      do v.items.push_back(value());
      while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.type = Json::Type::string;
      v.string = text();
    } else if (s_.compare(i_, 4, "true") == 0 || s_.compare(i_, 5, "false") == 0) {
      v.type = Json::Type::boolean;
      i_ += s_[i_] == 't' ? 4 : 5;
    } else if (s_.compare(i_, 4, "null") == 0) {
      i_ += 4;
    } else {
      std::size_t used = 0;
      try {
        v.number = std::stod(s_.substr(i_, 32), &used);
      } catch (const std::exception&) {
        fail("unexpected character");
      }
      v.type = Json::Type::number;
      i_ += used;
    }
    return v;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

constexpr std::array<const char*, 5> kNames = {"lagrange_euler", "recursive_lagrange", "recursive_lagrange_3x3",
                                               "newton_euler", "improved_newton_euler"};

struct Context {
  std::string formulation;
  int interpreted = 0;  // 1: reached through "interpreted", -1: through "generated", 0: neither
};

void refine(Context& c, const std::string& word) {
  for (const char* n : kNames)
    if (word == n) c.formulation = word;
  if (word.find("interpreted") != std::string::npos) c.interpreted = 1;
  else if (word.find("generated") != std::string::npos) c.interpreted = -1;
}

struct Candidate {
  Context where;
  Ops ops;
};

void walk(const Json& v, Context ctx, std::vector<Candidate>& found) {
  if (v.type == Json::Type::array) {
    for (const Json& item : v.items) walk(item, ctx, found);
    return;
  }
  if (v.type != Json::Type::object) return;
  for (const Json& item : v.items)
    if (item.type == Json::Type::string) refine(ctx, item.string);
  std::map<std::string, double> numbers;
  for (std::size_t k = 0; k < v.keys.size(); ++k)
    if (v.items[k].type == Json::Type::number) numbers[v.keys[k]] = v.items[k].number;
  if (!ctx.formulation.empty() && numbers.count("mul") && numbers.count("add")) {
    auto get = [&](const char* key) { return numbers.count(key) ? static_cast<long>(numbers[key]) : 0L; };
    found.push_back({ctx, Ops{get("mul"), get("add"), get("div"), get("sin"), get("cos")}});
  }
  for (std::size_t k = 0; k < v.keys.size(); ++k) {
    Context child = ctx;
    refine(child, v.keys[k]);
    walk(v.items[k], child, found);
  }
}

}  // namespace

std::map<std::string, Ops> interpreted_ops_from_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<Candidate> found;
  walk(Parser(text).document(), Context{}, found);
  std::map<std::string, Ops> out;
  for (int want : {1, 0})  // "interpreted" first, then unmarked; never "generated"
    for (const Candidate& c : found)
      if (c.where.interpreted == want && !out.count(c.where.formulation)) out[c.where.formulation] = c.ops;
  return out;
}

}  // namespace dyngen_bench
