#include "generate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "dyngen/parameters.hpp"
#include "emit_batch.hpp"
#include "policy_search.hpp"
#include "provenance.hpp"
#include "units.hpp"

namespace dyngen::gen {

GenerateResult generate(const RobotDescription& robot, const GenerateOptions& options, const Progress& progress) {
  GenerateResult result;
  const auto divides = [](Extra e) { return e == Extra::inertia || e == Extra::forward_dynamics || e == Extra::derivatives; };
  if (std::any_of(options.extras.begin(), options.extras.end(), divides))
    if (const std::string why = singular_inertia(robot); !why.empty() && !options.extras_requested)
      result.warnings.push_back("no D^-1, forward dynamics or its derivatives generated: " + why);
  SymbolTable symbols = symbols_for(robot);
  const std::string header = robot.name + "_dynamics" + suffix(options.parameters) + ".h";
  std::vector<ScalarType> types;
  if (options.emit_double) types.push_back(ScalarType::double_);
  if (options.emit_float) types.push_back(ScalarType::float_);
  const int p = kParametersPerLink * robot.dof();
  std::string declarations;
  if (options.parameters == Parameters::runtime || !options.extras.empty())
    declarations += fmt::format("#define {}_PARAMETERS {} /* entries of pi[] */\n", macro_name(robot), p);
  // The symbols an extra needs are made after the formulations' runs: GiNaC orders terms by
  // creation serial, and the formulations' code stays as it was before the extras existed.
  bool extra_symbols = false;
  for (const Unit& unit : units(robot, options)) {
    if ((unit.extra() || options.parameters == Parameters::runtime) && !extra_symbols) {
      symbols.add_tau();
      symbols.add_parameters(p);
      symbols.add_motion_signs();
      extra_symbols = true;
    }
    SymbolTable table = symbols;  // the regressor switches Coulomb friction by motion signs, the rest not
    if (!unit.regressor()) table.moving_up.clear(), table.moving_down.clear();
    if (options.parameters == Parameters::baked || unit.regressor()) {
      if (!unit.regressor()) table.pi.clear();
    } else {
      for (std::size_t i = 0; i < robot.links.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k)
          table.coulomb[i][k] = table.pi[i * kParametersPerLink + 11 + k];
    }
    // Record under each naming policy and keep, per function, the program with the fewest operations.
    const PolicySearch search = search_policies(unit, table, options.simplify);
    const std::vector<FunctionSpec>& specs = search.specs;
    const double t_expand = search.seconds_expand, t_simplify = search.seconds_simplify;
    const auto t0 = std::chrono::steady_clock::now();
    std::string functions;
    bool kernel = false;  // the file holds the builtin sincos kernel only if one of its functions calls it
    if (unit.kind == UnitKind::regressor)  // the size of pi_B, from the base-parameter map's output
      for (const FunctionSpec& s : specs)
        if (s.outputs[0].name == "piB")
          declarations += fmt::format("#define {}_BASE_PARAMETERS {} /* entries of piB[] */\n",
                                      macro_name(robot), s.outputs[0].size);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const FunctionSpec& s = specs[k];
      result.functions.push_back({s.name, unit.kind, unit.stem, function_ops(s, table), {}});
      // Listed where the algorithms differ for this function (the bias unit's h and g have one).
      const bool differ = std::any_of(search.best[k].begin(), search.best[k].end(), [&](const OpCount& c) {
        return c.arithmetic() > 0 && c.str() != search.best[k][0].str();
      });
      if (unit.algorithms.size() > 1 && differ)
        for (std::size_t a = 0; a < unit.algorithms.size(); ++a)
          if (search.best[k][a].arithmetic() > 0)  // tried
            result.functions.back().algorithms.emplace_back(unit.algorithms[a], search.best[k][a]);
      declarations += fmt::format("/* {} */\n", s.description);
      // The torque functions also come with precomputed sines and cosines (_sc).
      std::vector<Trig> trigs{Trig::computed};
      if (s.outputs[0].name == "tau") trigs.push_back(Trig::given);
      for (Trig trig : trigs)
        for (ScalarType t : types) {
          const TrigMethod method = options.trig_method.value_or(default_trig_method(t));
          try {
            functions += emit_function(s, table, t, trig, method) + "\n";
          } catch (const UnprintableConstant& e) {
            if (t == ScalarType::double_) throw;  // a double that overflows: no code can be right
            result.errors.push_back(fmt::format("{} (its float twin is left out; the double code is written)", e.what()));
            continue;
          }
          kernel = kernel || uses_kernel(s, table, trig, method);
          declarations += emit_declaration(s, t, trig) + "\n";
        }
      if (s.batch)  // emit_batch.hpp: count states per call, vectorized across them
        for (ScalarType t : types) {
          const TrigMethod method = options.trig_method.value_or(default_trig_method(t));
          try {
            functions += emit_batch_function(s, table, t, method) + "\n";
          } catch (const UnprintableConstant& e) {
            if (t == ScalarType::double_) throw;
            continue;  // the single function's error has said it
          }
          kernel = kernel || uses_kernel(s, table, Trig::computed, method);
          declarations += emit_batch_declaration(s, t) + "\n";
        }
    }
    const std::string file = fmt::format("{}_{}{}.cpp", robot.name, unit.stem, suffix(options.parameters));
    result.files.push_back({file, source_text(options, file, unit.title, function_ops(specs[0], table).str(), header,
                                              kernel ? kernel_text() + "\n" : "", functions)});
    const double t_emit = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.seconds_expand += t_expand;
    result.seconds_simplify += t_simplify;
    result.seconds_emit += t_emit;
    if (progress)
      progress(fmt::format("{:<24} expand {:6.3f} s   simplify {:6.3f} s   emit {:6.3f} s", unit.stem, t_expand,
                           t_simplify, t_emit));
  }
  result.files.insert(result.files.begin(), {header, header_text(robot, options, header, types, declarations)});
  return result;
}

std::vector<std::string> output_names(const RobotDescription& robot, Parameters parameters) {
  GenerateOptions all;
  all.parameters = parameters;
  return output_names(robot, all);
}

std::vector<std::string> output_names(const RobotDescription& robot, const GenerateOptions& options) {
  std::vector<std::string> names{robot.name + "_dynamics" + suffix(options.parameters) + ".h"};
  for (const Unit& u : units(robot, options))
    names.push_back(fmt::format("{}_{}{}.cpp", robot.name, u.stem, suffix(options.parameters)));
  return names;
}

}  // namespace dyngen::gen
