// The generated dynamics family of one arm and scalar type as function pointers, for the tests
// that take them from a library opened at run time (random_arm_generated.cpp) or from the headers
// of several arms (test_nonfinite.cpp); and the row-major flattening their comparisons use.
#pragma once
#include <vector>

#include "dyngen/math.hpp"

namespace family_functions {

template <class T> struct FamilyFunctions {
  void (*tau)(const T*, const T*, const T*, T*);  // the improved N-E: (q, qd, qdd, tau)
  void (*inertia_matrix)(const T*, T*);
  void (*inverse_inertia_matrix)(const T*, T*);
  void (*coriolis_centrifugal)(const T*, const T*, T*);
  void (*coriolis_matrix)(const T*, const T*, T*);
  void (*gravity)(const T*, T*);
  int (*forward_dynamics)(const T*, const T*, const T*, T*);                     // (q, qd, tau, qdd) -> status
  void (*inverse_dynamics_derivatives)(const T*, const T*, const T*, T*, T*);    // (q, qd, qdd, dq, dqd)
  int (*forward_dynamics_derivatives)(const T*, const T*, const T*, T*, T*, T*);  // (q, qd, tau, dq, dqd, dtau)
};

inline std::vector<double> flat(const dyngen::JointVector<double>& v) { return {v.data(), v.data() + v.size()}; }
inline std::vector<double> flat(const dyngen::JointMatrix<double>& M) {
  std::vector<double> out;
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < M.cols(); ++j) out.push_back(M(i, j));
  return out;
}

}  // namespace family_functions
