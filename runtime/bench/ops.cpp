// Operation counts: "// ops:" comments of the generated sources, and an optional JSON file.
#include "ops.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <optional>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace dyngen_bench {

std::map<std::string, Ops> generated_ops(const std::filesystem::path& dir) {
  static const std::regex ops_line(R"(^// ops: (\d+) mul, (\d+) add, (\d+) div, (\d+) sin, (\d+) cos\s*$)");
  static const std::regex function_line(R"(\b(?:void|int)\s+(\w+)\s*\()");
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

constexpr std::array<const char*, 5> kFormulations = {"lagrange_euler", "recursive_lagrange", "recursive_lagrange_3x3",
                                                      "newton_euler", "improved_newton_euler"};

/// A non-negative integer count `key` of `counts`; throws std::runtime_error naming `where`.
long count(const nlohmann::json& counts, const char* key, const std::string& where) {
  const auto it = counts.find(key);
  if (it == counts.end()) throw std::runtime_error(where + ": missing \"" + key + "\"");
  if (!it->is_number_integer() || it->get<long>() < 0)
    throw std::runtime_error(where + ": \"" + key + "\" is not a non-negative integer");
  return it->get<long>();
}

}  // namespace

std::map<std::string, Ops> interpreted_ops_from_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error("JSON syntax error at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  }
  const auto functions = doc.is_object() ? doc.find("functions") : doc.end();
  if (functions == doc.end() || !functions->is_array()) throw std::runtime_error("no \"functions\" array");
  std::map<std::string, Ops> out;
  for (const char* f : kFormulations) {
    const std::string function = std::string(f) + "_tau";
    const auto entry = std::find_if(functions->begin(), functions->end(), [&](const nlohmann::json& e) {
      const auto name = e.is_object() ? e.find("function") : e.end();
      return name != e.end() && name->is_string() && name->get_ref<const std::string&>() == function;
    });
    if (entry == functions->end()) throw std::runtime_error("no entry with \"function\": \"" + function + "\"");
    const std::string where = "\"" + function + "\" \"interpreted\"";
    const auto counts = entry->find("interpreted");
    if (counts == entry->end() || !counts->is_object()) throw std::runtime_error(where + ": missing or not an object");
    out[f] = Ops{count(*counts, "mul", where), count(*counts, "add", where), count(*counts, "div", where),
                 count(*counts, "sin", where), count(*counts, "cos", where)};
  }
  // Every other entry with complete interpreted counts, by its function name (the dynamics
  // family, the Lagrange-Euler terms, the regressor, ...); an entry without them is skipped.
  for (const nlohmann::json& e : *functions) {
    const auto name = e.is_object() ? e.find("function") : e.end();
    if (name == e.end() || !name->is_string()) continue;
    const auto counts = e.find("interpreted");
    if (counts == e.end() || !counts->is_object()) continue;
    try {
      const std::string where = "\"" + name->get<std::string>() + "\" \"interpreted\"";
      const Ops ops{count(*counts, "mul", where), count(*counts, "add", where), count(*counts, "div", where),
                    count(*counts, "sin", where), count(*counts, "cos", where)};
      if (ops.mul + ops.add + ops.div + ops.sin + ops.cos > 0) out.emplace(name->get<std::string>(), ops);
    } catch (const std::runtime_error&) {
    }
  }
  return out;
}

}  // namespace dyngen_bench
