// The generated functions of every arm in robots/, compiled in the build tree (tests/CMakeLists.txt).
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

template <class T> using TauFunction = void (*)(const T*, const T*, const T*, T*);
template <class T> using TauScFunction = void (*)(const T*, const T*, const T*, const T*, T*);
template <class T> using InertiaFunction = void (*)(const T*, T*);
template <class T> using CoriolisFunction = void (*)(const T*, const T*, T*);
template <class T> using GravityFunction = void (*)(const T*, T*);
template <class T> using ForwardFunction = int (*)(const T*, const T*, const T*, T*);  // (q, qd, tau, qdd) -> pivot
template <class T> using InverseDerivativesFunction = void (*)(const T*, const T*, const T*, T*, T*);  // (q, qd, qdd, dq, dqd)
template <class T> using ForwardDerivativesFunction = int (*)(const T*, const T*, const T*, T*, T*, T*);  // (q, qd, tau, dq, dqd, dtau)
template <class T> using MapFunction = void (*)(const T*, T*);                          // (pi, piB)
template <class T> using ParametersFunction = void (*)(T*);                             // (pi)
template <class T> using TauPFunction = void (*)(const T*, const T*, const T*, const T*, T*);  // (pi, q, qd, qdd, tau)
template <class T> using ForwardPFunction = int (*)(const T*, const T*, const T*, const T*, T*);
// The _batch twins (generator/emit_batch.hpp): count states, each argument a row per state.
template <class T> using TauBatchFunction = void (*)(std::size_t, const T*, const T*, const T*, T*);
template <class T> using ForwardBatchFunction = std::size_t (*)(std::size_t, const T*, const T*, const T*, T*, int*);
template <class T> using InverseDerivativesBatchFunction = void (*)(std::size_t, const T*, const T*, const T*, T*, T*);
// (count, pi, q, qd, qdd or tau, out[, status]): pi is one vector for all the states.
template <class T> using TauPBatchFunction = void (*)(std::size_t, const T*, const T*, const T*, const T*, T*);
template <class T> using ForwardPBatchFunction = std::size_t (*)(std::size_t, const T*, const T*, const T*, const T*, T*, int*);

template <class T> struct GeneratedFunctions {
  std::array<TauFunction<T>, 5> tau;  // in the order of dyngen::kFormulations
  std::array<TauScFunction<T>, 5> tau_sc;
  // The paper's section II-4 terms, from the Lagrange-Euler file.
  InertiaFunction<T> lagrange_euler_inertia_matrix;
  CoriolisFunction<T> lagrange_euler_coriolis_centrifugal;
  CoriolisFunction<T> lagrange_euler_coriolis_matrix;  // (q, qd, C), C row-major
  GravityFunction<T> lagrange_euler_gravity;
  // The dynamics family at Newton-Euler cost (issue #11).
  InertiaFunction<T> inertia_matrix;
  InertiaFunction<T> inverse_inertia_matrix;
  CoriolisFunction<T> coriolis_centrifugal;
  CoriolisFunction<T> coriolis_matrix;
  GravityFunction<T> gravity;
  ForwardFunction<T> forward_dynamics;
  InverseDerivativesFunction<T> inverse_dynamics_derivatives;
  ForwardDerivativesFunction<T> forward_dynamics_derivatives;
  TauFunction<T> regressor;       // (q, qd, qdd, Y), Y n x p row-major
  TauFunction<T> base_regressor;  // (q, qd, qdd, YB), YB n x r row-major
  MapFunction<T> base_parameters;
  ParametersFunction<T> parameters;
  std::array<TauPFunction<T>, 5> tau_p;  // --parameters runtime; nullptr for Lagrange-Euler (not built)
  ForwardPFunction<T> forward_dynamics_p;
  std::array<TauBatchFunction<T>, 5> tau_batch;  // in the order of dyngen::kFormulations
  ForwardBatchFunction<T> forward_dynamics_batch;
  InverseDerivativesBatchFunction<T> inverse_dynamics_derivatives_batch;
  std::array<TauPBatchFunction<T>, 5> tau_p_batch;  // nullptr where tau_p is
  ForwardPBatchFunction<T> forward_dynamics_p_batch;
};

struct GeneratedArm {
  std::string name;  // the robot's name (robot files: their stem)
  std::string file;  // the robot file (.toml or .urdf), relative to the repository
  std::vector<std::pair<std::string, double>> locks;  // URDF: joints fixed with --lock
  std::vector<double> gravity;                        // URDF: --gravity, if given
  int parameters;       // p = 14 n, entries of pi
  int base_parameters;  // r, entries of piB
  GeneratedFunctions<double> d;
  GeneratedFunctions<float> f;
};

const std::vector<GeneratedArm>& generated_arms();
