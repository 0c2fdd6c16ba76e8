// The generated functions of every arm in robots/, compiled in the build tree (tests/CMakeLists.txt).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

template <class T> using TauFunction = void (*)(const T*, const T*, const T*, T*);
template <class T> using TauScFunction = void (*)(const T*, const T*, const T*, const T*, T*);
template <class T> using InertiaFunction = void (*)(const T*, T*);
template <class T> using CoriolisFunction = void (*)(const T*, const T*, T*);
template <class T> using GravityFunction = void (*)(const T*, T*);
template <class T> using ForwardFunction = void (*)(const T*, const T*, const T*, T*);  // (q, qd, tau, qdd)
template <class T> using MapFunction = void (*)(const T*, T*);                          // (pi, piB)
template <class T> using ParametersFunction = void (*)(T*);                             // (pi)
template <class T> using TauPFunction = void (*)(const T*, const T*, const T*, const T*, T*);  // (pi, q, qd, qdd, tau)
template <class T> using ForwardPFunction = void (*)(const T*, const T*, const T*, const T*, T*);

template <class T> struct GeneratedFunctions {
  std::array<TauFunction<T>, 5> tau;  // in the order of dyngen::kFormulations
  std::array<TauScFunction<T>, 5> tau_sc;
  InertiaFunction<T> inertia_matrix;
  CoriolisFunction<T> coriolis_centrifugal;
  CoriolisFunction<T> coriolis_matrix;  // (q, qd, C), C row-major
  GravityFunction<T> gravity;
  ForwardFunction<T> forward_dynamics;
  TauFunction<T> regressor;       // (q, qd, qdd, Y), Y n x p row-major
  TauFunction<T> base_regressor;  // (q, qd, qdd, YB), YB n x r row-major
  MapFunction<T> base_parameters;
  ParametersFunction<T> parameters;
  std::array<TauPFunction<T>, 5> tau_p;  // --parameters runtime; nullptr for Lagrange-Euler (not built)
  ForwardPFunction<T> forward_dynamics_p;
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
