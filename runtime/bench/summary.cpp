// The summary of a dyngen-bench run: Markdown, JSON and an SVG bar chart, all written by hand.
#include "summary.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace dyngen_bench {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::generated: return "generated";
    case Kind::generated_sc: return "generated sc";
    case Kind::generated_float: return "float";
    case Kind::interpreted: return "interpreted";
    case Kind::kdl: return "KDL";
    case Kind::anchor: return "Pinocchio+CppADCodeGen";
    case Kind::trig: return "trig";
  }
  return "?";
}

Machine this_machine() {
  Machine m;
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
    if (key == "processor") ++m.logical_cpus;
    if (key == "model name" && m.cpu.empty()) m.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
  }
  if (m.cpu.empty()) m.cpu = "unknown CPU";
#if defined(__clang__)
  m.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  m.compiler = "GCC " __VERSION__;
#else
  m.compiler = "unknown compiler";
#endif
  return m;
}

const std::map<std::string, double>& paper_table2() {
  static const std::map<std::string, double> t = {{"lagrange_euler", 21.0},
                                                  {"recursive_lagrange", 8.5},
                                                  {"recursive_lagrange_3x3", 8.5},
                                                  {"newton_euler", 1.6},
                                                  {"improved_newton_euler", 1.0}};
  return t;
}

std::optional<double> median_of(const Report& r, const std::string& name) {
  for (const Result& x : r.results)
    if (x.name == name && x.median_ns > 0) return x.median_ns;
  return std::nullopt;
}

std::optional<double> ratio_to_counterpart(const Report& r, const Result& x) {
  if (x.counterpart.empty() || x.median_ns <= 0) return std::nullopt;
  const auto ours = median_of(r, x.counterpart);
  if (!ours) return std::nullopt;
  return x.median_ns / *ours;
}

namespace {

const char* kind_prefix(Kind k) {  // benchmark names are "<prefix>/<what>"
  switch (k) {
    case Kind::generated: return "generated";
    case Kind::generated_sc: return "generated_sc";
    case Kind::generated_float: return "float";
    case Kind::interpreted: return "interpreted";
    case Kind::kdl: return "kdl";
    case Kind::anchor: return "anchor";
    case Kind::trig: return "trig";
  }
  return "?";
}

std::optional<double> ratio_to_generated_ine(const Report& r, const Result& x) {
  const auto base = median_of(r, "generated/improved_newton_euler");
  if (!base || x.median_ns <= 0) return std::nullopt;
  return x.median_ns / *base;
}

/// A torque row against the improved N-E of its own kind (interpreted to interpreted, ...); a
/// family row of the -O3 -march=native build against τ built the same way.
std::optional<double> ratio_in_kind(const Report& r, const Result& x) {
  if (x.median_ns <= 0) return std::nullopt;
  std::string base_name;
  if (!x.formulation.empty()) base_name = std::string(kind_prefix(x.kind)) + "/improved_newton_euler";
  else if (x.name.rfind("native_builtin/", 0) == 0) base_name = "native_builtin/improved_newton_euler";
  else return std::nullopt;
  const auto base = median_of(r, base_name);
  if (!base) return std::nullopt;
  return x.median_ns / *base;
}

std::optional<double> paper_ratio(const std::string& formulation) {
  const auto it = paper_table2().find(formulation);
  if (it == paper_table2().end()) return std::nullopt;
  return it->second / paper_table2().at("improved_newton_euler");
}

std::string ns_text(double ns) {
  if (ns >= 1e6) return fmt::format("{:.3g} ms", ns / 1e6);
  if (ns >= 1e4) return fmt::format("{:.3g} µs", ns / 1e3);
  if (ns >= 1e3) return fmt::format("{:.2f} µs", ns / 1e3);
  if (ns >= 100) return fmt::format("{:.0f} ns", ns);
  return fmt::format("{:.3g} ns", ns);
}
std::string ns_cell(double ns) {
  if (ns <= 0) return "failed";
  return ns < 100 ? fmt::format("{:.1f}", ns) : fmt::format("{:.0f}", ns);
}
std::string ratio_cell(const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : ""; }
std::string allocs_cell(double a) { return a == 0 ? "0" : fmt::format("{:.3g}", a); }

std::string settings_line(const Report& r) {
  std::string flags;
  for (const auto& a : r.benchmark_args) flags += (flags.empty() ? "" : " ") + a;
  return fmt::format("{} random states cycled (seed {}; q in [-pi, pi], qd in [-2, 2], qdd in [-5, 5]); "
                     "CPU time per call, median over repetitions; {}",
                     r.states, r.seed, flags);
}

}  // namespace

std::string markdown(const Report& r) {
  const Machine& m = r.machine;
  std::string out = fmt::format("# dyngen-bench: dynamics of {}\n\n", r.robot);
  out += fmt::format("- robot file: {}\n- CPU: {}, {} logical CPUs\n- compiler: {}; timed code {}\n- libraries: {}\n- method: {}\n\n",
                     r.robot_file, m.cpu, m.logical_cpus, m.compiler, m.flags, m.libraries, settings_line(r));
  out += "ops: mul/add/sin/cos from the `// ops:` comment above each generated function "
         "(interpreted: from --ops JSON when given, by formulation or by the function the row is named after). \"in kind\": a torque row over the improved N-E "
         "of the same kind, a native_builtin/ row over native_builtin/improved_newton_euler. paper: Table-2 run time over improved N-E (IBM PC/XT).\n\n";
  out += "| benchmark | kind | ns/call (median) | x gen. improved N-E | mul | add | sin | cos | allocs/call | in kind | paper Table-2 |\n";
  out += "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const Result& x : r.results) {
    std::string ops = " | | | ";
    if (x.ops) ops = fmt::format("{} | {} | {} | {}", x.ops->mul, x.ops->add, x.ops->sin, x.ops->cos);
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", x.name, kind_name(x.kind), ns_cell(x.median_ns),
                       ratio_cell(ratio_to_generated_ine(r, x)), ops, allocs_cell(x.allocs_per_call),
                       ratio_cell(ratio_in_kind(r, x)), ratio_cell(x.formulation.empty() ? std::nullopt : paper_ratio(x.formulation)));
  }
  out += "\n## Table-2 of the paper beside this machine (ratio to improved N-E of the same kind)\n\n";
  out += "| formulation | paper PC/XT (s) | paper ratio | interpreted | generated | generated sc | float | generated mul+add | interpreted mul+add |\n";
  out += "|---|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  const auto find = [&](const std::string& name) -> const Result* {
    for (const Result& x : r.results)
      if (x.name == name) return &x;
    return nullptr;
  };
  for (const char* f : {"lagrange_euler", "recursive_lagrange", "recursive_lagrange_3x3", "newton_euler", "improved_newton_euler"}) {
    std::string row = fmt::format("| {} | {} | {:.2f} |", f, paper_table2().at(f), *paper_ratio(f));
    for (Kind k : {Kind::interpreted, Kind::generated, Kind::generated_sc, Kind::generated_float}) {
      const Result* x = find(std::string(kind_prefix(k)) + "/" + f);
      row += " " + (x ? ratio_cell(ratio_in_kind(r, *x)) : std::string()) + " |";
    }
    for (const char* kind : {"generated/", "interpreted/"}) {  // the same ratio in operations
      const Result* x = find(kind + std::string(f));
      const Result* base = find(kind + std::string("improved_newton_euler"));
      std::string ops;
      if (x && base && x->ops && base->ops && base->ops->mul + base->ops->add > 0)
        ops = fmt::format("{:.2f}", double(x->ops->mul + x->ops->add) / double(base->ops->mul + base->ops->add));
      row += " " + ops + " |";
    }
    out += row + "\n";
  }
  bool anchors = false;
  for (const Result& x : r.results) anchors = anchors || !x.counterpart.empty();
  if (!anchors) return out;
  out += "\n## Pinocchio + CppADCodeGen, the same arm, the same flags (issue #14's anchor)\n\n"
         "Their C (`../shared/anchors/cppadcodegen-puma600`) -O2 beside dyngen's generated code -O2, and -O3 -march=native "
         "beside the native_builtin copy; \"theirs / ours\": how many times longer their function takes.\n\n";
  out += "| anchor | ns/call | dyngen counterpart | ns/call | theirs / ours |\n|---|--:|---|--:|--:|\n";
  for (const Result& x : r.results) {
    if (x.counterpart.empty()) continue;
    const auto ours = median_of(r, x.counterpart);
    out += fmt::format("| {} | {} | {} | {} | {} |\n", x.name, ns_cell(x.median_ns), x.counterpart,
                       ours ? ns_cell(*ours) : std::string(), ratio_cell(ratio_to_counterpart(r, x)));
  }
  return out;
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += {'\\', c};
    else if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", static_cast<int>(c));
    else out += c;
  }
  return out + "\"";
}
std::string number(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : "null"; }

}  // namespace

std::string json(const Report& r) {
  const Machine& m = r.machine;
  std::string out = "{\n";
  out += fmt::format("  \"robot\": {},\n  \"robot_file\": {},\n", quoted(r.robot), quoted(r.robot_file));
  out += fmt::format("  \"machine\": {{\"cpu\": {}, \"logical_cpus\": {}, \"compiler\": {}, \"flags\": {}, \"libraries\": {}}},\n",
                     quoted(m.cpu), m.logical_cpus, quoted(m.compiler), quoted(m.flags), quoted(m.libraries));
  std::string args;
  for (const auto& a : r.benchmark_args) args += (args.empty() ? "" : ", ") + quoted(a);
  out += fmt::format("  \"method\": {{\"states\": {}, \"seed\": {}, \"time\": \"cpu\", \"unit\": \"ns per call\", "
                     "\"benchmark_args\": [{}]}},\n", r.states, r.seed, args);
  out += "  \"paper_table2_seconds\": {";
  bool first = true;
  for (const auto& [f, s] : paper_table2()) out += fmt::format("{}{}: {}", std::exchange(first, false) ? "" : ", ", quoted(f), s);
  out += "},\n  \"results\": [\n";
  for (std::size_t i = 0; i < r.results.size(); ++i) {
    const Result& x = r.results[i];
    std::string reps;
    for (double v : x.ns) reps += (reps.empty() ? "" : ", ") + fmt::format("{}", v);
    std::string ops = "null";
    if (x.ops)
      ops = fmt::format("{{\"mul\": {}, \"add\": {}, \"div\": {}, \"sin\": {}, \"cos\": {}}}", x.ops->mul, x.ops->add,
                        x.ops->div, x.ops->sin, x.ops->cos);
    out += fmt::format(
        "    {{\"name\": {}, \"kind\": {}, \"formulation\": {}, \"function\": {}, \"median_ns\": {}, "
        "\"repetitions_ns\": [{}], \"allocs_per_call\": {}, \"ratio_to_generated_improved_newton_euler\": {}, "
        "\"ratio_in_kind\": {}, \"paper_ratio\": {}, \"counterpart\": {}, \"ratio_to_counterpart\": {}, \"ops\": {}}}{}\n",
        quoted(x.name), quoted(kind_name(x.kind)), x.formulation.empty() ? "null" : quoted(x.formulation),
        x.function.empty() ? "null" : quoted(x.function), number(x.median_ns > 0 ? std::optional(x.median_ns) : std::nullopt),
        reps, x.allocs_per_call, number(ratio_to_generated_ine(r, x)), number(ratio_in_kind(r, x)),
        number(x.formulation.empty() ? std::nullopt : paper_ratio(x.formulation)),
        x.counterpart.empty() ? "null" : quoted(x.counterpart), number(ratio_to_counterpart(r, x)), ops,
        i + 1 < r.results.size() ? "," : "");
  }
  return out + "  ]\n}\n";
}

namespace {

std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

const char* colour(Kind k) {
  switch (k) {
    case Kind::generated: return "#1f77b4";
    case Kind::generated_sc: return "#17becf";
    case Kind::generated_float: return "#2ca02c";
    case Kind::interpreted: return "#ff7f0e";
    case Kind::kdl: return "#d62728";
    case Kind::anchor: return "#9467bd";
    case Kind::trig: return "#7f7f7f";
  }
  return "#000000";
}

std::string decade_label(int d) {
  static const char* units[] = {"ns", "µs", "ms", "s"};
  if (d < 0) return fmt::format("{:g} ns", std::pow(10.0, d));
  const int u = std::min(d / 3, 3);
  return fmt::format("{:g} {}", std::pow(10.0, d - 3 * u), units[u]);
}

}  // namespace

std::string svg(const Report& r) {
  std::vector<const Result*> rows;
  for (const Result& x : r.results)
    if (x.median_ns > 0) rows.push_back(&x);
  double lo_ns = 1e300, hi_ns = 0;
  for (const Result* x : rows) lo_ns = std::min(lo_ns, x->median_ns), hi_ns = std::max(hi_ns, x->median_ns);
  if (rows.empty()) lo_ns = 1, hi_ns = 10;
  const int lo = static_cast<int>(std::floor(std::log10(lo_ns))), hi = std::max(lo + 1, static_cast<int>(std::ceil(std::log10(hi_ns * 1.001))));
  const double width = 1000, left = 280, right = 90, top = 100, row_h = 22, bar_h = 15, group_gap = 10;
  int groups = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) groups += i > 0 && rows[i]->kind != rows[i - 1]->kind;
  const double plot_w = width - left - right, plot_h = static_cast<double>(rows.size()) * row_h + groups * group_gap;
  const double height = top + plot_h + 70;
  auto x_of = [&](double ns) { return left + (std::log10(ns) - lo) / (hi - lo) * plot_w; };

  std::string o = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      width, height);
  o += fmt::format("<text x=\"{}\" y=\"30\" font-size=\"18\" font-weight=\"bold\">{}</text>\n", 20,
                   xml("dyngen-bench: dynamics of " + r.robot + ", time per call (log scale)"));
  o += fmt::format("<text x=\"20\" y=\"52\" font-size=\"12\" fill=\"#333333\">{}</text>\n",
                   xml(fmt::format("{}, {} logical CPUs; {}, {}; median CPU time, {} random states", r.machine.cpu,
                                   r.machine.logical_cpus, r.machine.compiler, r.machine.flags, r.states)));
  double lx = 20;  // legend
  for (Kind k : {Kind::generated, Kind::generated_sc, Kind::generated_float, Kind::interpreted, Kind::kdl, Kind::anchor, Kind::trig}) {
    o += fmt::format("<rect x=\"{}\" y=\"66\" width=\"12\" height=\"12\" fill=\"{}\"/>"
                     "<text x=\"{}\" y=\"77\" font-size=\"12\">{}</text>\n", lx, colour(k), lx + 17, kind_name(k));
    lx += 40 + 7.5 * static_cast<double>(std::string(kind_name(k)).size());
  }
  for (int d = lo; d <= hi; ++d) {  // grid: decades solid, 2..9 faint
    const double x = x_of(std::pow(10.0, d));
    o += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#999999\" stroke-width=\"1\"/>\n"
                     "<text x=\"{0:.1f}\" y=\"{3}\" font-size=\"12\" text-anchor=\"middle\">{4}</text>\n",
                     x, top - 6, top + plot_h + 4, top + plot_h + 20, decade_label(d));
    for (int k = 2; d < hi && k <= 9; ++k)
      o += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#e3e3e3\" stroke-width=\"1\"/>\n",
                       x_of(k * std::pow(10.0, d)), top - 6, top + plot_h);
  }
  o += fmt::format("<text x=\"{:.1f}\" y=\"{}\" font-size=\"13\" text-anchor=\"middle\">ns per call (median CPU time, log scale)</text>\n",
                   left + plot_w / 2, top + plot_h + 44);
  double y = top;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Result& x = *rows[i];
    if (i > 0 && x.kind != rows[i - 1]->kind) y += group_gap;
    const double x1 = x_of(x.median_ns);
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"end\">{}</text>\n", left - 8, y + bar_h - 3, xml(x.name));
    o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"><title>{}: {}</title></rect>\n",
                     left, y, std::max(1.0, x1 - left), bar_h, colour(x.kind), xml(x.name), xml(ns_text(x.median_ns)));
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#333333\">{}</text>\n", x1 + 5, y + bar_h - 3,
                     xml(ns_text(x.median_ns)));
    y += row_h;
  }
  o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000000\"/>\n", left, top - 6, top + plot_h + 4);
  return o + "</svg>\n";
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path);  // throws filesystem_error
}

}  // namespace dyngen_bench
