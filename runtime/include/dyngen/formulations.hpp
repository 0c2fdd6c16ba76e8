// The five implementations of the paper's four formulations, by name.
#pragma once
#include <array>
#include <optional>
#include <string_view>

#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/lagrange_euler.hpp"
#include "dyngen/newton_euler.hpp"
#include "dyngen/recursive_lagrange.hpp"
#include "dyngen/recursive_lagrange_3x3.hpp"

namespace dyngen {

enum class Formulation { lagrange_euler, recursive_lagrange, recursive_lagrange_3x3, newton_euler, improved_newton_euler };

inline constexpr std::array<Formulation, 5> kFormulations = {
    Formulation::lagrange_euler, Formulation::recursive_lagrange, Formulation::recursive_lagrange_3x3,
    Formulation::newton_euler, Formulation::improved_newton_euler};

/// The name used on the command line and in generated code.
constexpr std::string_view name(Formulation f) {
  switch (f) {
    case Formulation::lagrange_euler: return "lagrange_euler";
    case Formulation::recursive_lagrange: return "recursive_lagrange";
    case Formulation::recursive_lagrange_3x3: return "recursive_lagrange_3x3";
    case Formulation::newton_euler: return "newton_euler";
    case Formulation::improved_newton_euler: return "improved_newton_euler";
  }
  return {};
}

inline std::optional<Formulation> formulation_from_name(std::string_view s) {
  for (Formulation f : kFormulations)
    if (name(f) == s) return f;
  return std::nullopt;
}

/// Joint torques by the chosen formulation.
template <class S>
JointVector<S> inverse_dynamics(Formulation f, const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                const JointVector<S>& qdd) {
  switch (f) {
    case Formulation::lagrange_euler: return lagrange_euler(arm, q, qd, qdd);
    case Formulation::recursive_lagrange: return recursive_lagrange(arm, q, qd, qdd);
    case Formulation::recursive_lagrange_3x3: return recursive_lagrange_3x3(arm, q, qd, qdd);
    case Formulation::newton_euler: return newton_euler(arm, q, qd, qdd);
    case Formulation::improved_newton_euler: return improved_newton_euler(arm, q, qd, qdd);
  }
  return JointVector<S>::Zero(arm.n);
}

}  // namespace dyngen
