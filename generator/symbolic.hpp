// The generator's scalar: a GiNaC expression that names itself on a tape once it grows.
//
// The formulations run unchanged on Sym. Every operation is evaluated by GiNaC (so 0*x, 1*x and
// numeric constants fold exactly) and then "settled": kept as a small expanded polynomial if that
// is cheap, so that cancellations such as (Izz - Iyy) w_y w_z happen, or else given a name t_k on
// the tape. Equal expressions get the same name (hash-consing), which is the first half of common
// subexpression elimination; expressions never grow beyond a few operations, so nothing blows up.
#pragma once
#include <ginac/ginac.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "dyngen/math.hpp"

namespace dyngen::gen {

/// The joint variables of one arm, created once and in a fixed order (GiNaC tells symbols
/// apart by creation serial, and orders terms by it).
struct SymbolTable {
  explicit SymbolTable(int dof);
  int dof;
  std::vector<GiNaC::realsymbol> q, qd, qdd, s, c;  // s[i] = sin q_i, c[i] = cos q_i
  // fc[i]: joint i's Coulomb friction torque, coulomb[i][0] if qd_i > 0, coulomb[i][1] if qd_i < 0,
  // else 0; computed by a comparison at the top of a function that uses it. The values are the
  // robot file's numbers, or entries of pi with --parameters runtime.
  std::vector<GiNaC::realsymbol> fc;
  std::vector<std::array<GiNaC::ex, 2>> coulomb;
  // Created on request only, after the symbols above, so that adding them changes no other
  // function's text (GiNaC orders terms by creation serial).
  std::vector<GiNaC::realsymbol> tau;                   // forward dynamics' input
  std::vector<GiNaC::realsymbol> pi;                    // --parameters runtime: pi[k], parameters.hpp's order
  std::vector<GiNaC::realsymbol> moving_up, moving_down;  // regressor: 1 if qd_i > 0 (< 0), else 0
  void add_tau();
  void add_parameters(int count);
  void add_motion_signs();
  int joint_of_q(const GiNaC::ex& e) const;         // index i if e is q[i], else -1
  int joint_of_qd(const GiNaC::ex& e) const;        // index i if e is qd[i], else -1

  /// sin and cos of q_i + q_j for a pair of joints (0-based i < j), used where it is cheaper.
  struct AngleSum {
    int i, j;
    GiNaC::realsymbol s, c;
  };
  std::vector<AngleSum> angle_sums;
  void add_angle_sum(int i, int j);
};

/// Switches for the simplification steps (each can be turned off to show its effect).
struct SimplifyOptions {
  bool fold = true;    // robot constants exact, so cos(90 deg) = 0 and products with 0, +-1 vanish;
                       // off: each constant stays an opaque parameter until it is printed
  bool trig = true;    // s^2 + c^2 = 1 on the expanded forms considered while settling
  bool angle_sums = true;  // with trig: also cos/sin(q_i + q_j) for consecutive parallel axes
  bool cse = true;     // hash-consing on the tape: one name per distinct value, over the whole function
  bool factor = true;  // c*a + c*b printed as c*(a + b); a sum's content pushed back into it
  bool group = true;   // inertial parameters grouped (grouped_parameters.hpp), many of them 0
  // Largest product (in multiplications) kept unnamed while settling, so that like terms can
  // still collect ((Izz - Iyy) w_y w_z); sums are always named, since inlining a sum into
  // several users repeats its additions. generate() tries each of kKeepCandidates.
  int keep_ops = 0;
};

/// A named intermediate: t = definition.
struct Temp {
  GiNaC::ex name;           // a symbol
  GiNaC::ex definition;
  std::string banner = {};  // a comment line printed before it: where a link's work starts
  bool fixed_name = false;  // keeps its name (s23, c23) when temps are renumbered
};

/// The record of one symbolic run.
class Tape {
 public:
  Tape(const SymbolTable& symbols, const SimplifyOptions& options);
  GiNaC::ex settle(const GiNaC::ex& e);  // small expanded form, or a name for e
  GiNaC::ex parameter(double value);     // an opaque robot constant (fold off)
  void banner(std::string text) { pending_banner_ = std::move(text); }  // for the next name
  const std::vector<std::pair<GiNaC::symbol, double>>& parameters() const { return parameters_; }
  const std::vector<Temp>& temps() const { return temps_; }
  const SymbolTable& symbols() const { return symbols_; }
  const SimplifyOptions& options() const { return options_; }

 private:
  GiNaC::ex name(const GiNaC::ex& e);
  const SymbolTable& symbols_;
  SimplifyOptions options_;
  std::vector<Temp> temps_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> index_;  // definition -> name
  std::vector<std::pair<GiNaC::symbol, double>> parameters_;
  std::string pending_banner_;
  std::map<double, GiNaC::symbol> parameter_index_;
};

/// While a Recording is alive, Sym operations settle on its tape.
class Recording {
 public:
  explicit Recording(Tape& tape);
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

 private:
  Tape* previous_;
};
Tape* current_tape();

/// e expanded with c_i^2 replaced by 1 - s_i^2, and with c_i c_j - s_i s_j and s_i c_j + c_i s_j
/// replaced by the angle sums of the table, where that is cheaper; else e.
GiNaC::ex reduce_trig(const GiNaC::ex& e, const SymbolTable& symbols, bool factor, bool angle_sums);

/// The exact rational a decimal number in a robot file stands for (0.4318 = 4318/10000).
GiNaC::numeric exact_decimal(double v);

class Sym {
 public:
  Sym() : e_(0) {}
  Sym(int v) : e_(v) {}                 // NOLINT: Eigen writes Scalar(0), Scalar(1)
  Sym(double v) : e_(exact_decimal(v)) {}  // NOLINT: constants in the formulations (0.5, 2)
  explicit Sym(const GiNaC::ex& e) : e_(e) {}
  const GiNaC::ex& expr() const { return e_; }

  Sym& operator+=(const Sym& o) { return *this = *this + o; }
  Sym& operator-=(const Sym& o) { return *this = *this - o; }
  Sym& operator*=(const Sym& o) { return *this = *this * o; }
  Sym& operator/=(const Sym& o) { return *this = *this / o; }
  friend Sym operator+(const Sym& a, const Sym& b) { return settle(a.e_ + b.e_); }
  friend Sym operator-(const Sym& a, const Sym& b) { return settle(a.e_ - b.e_); }
  friend Sym operator*(const Sym& a, const Sym& b) { return settle(a.e_ * b.e_); }
  friend Sym operator/(const Sym& a, const Sym& b) { return settle(a.e_ / b.e_); }
  friend Sym operator-(const Sym& a) { return settle(-a.e_); }
  friend Sym operator+(const Sym& a) { return a; }
  friend bool operator==(const Sym& a, const Sym& b) { return a.e_.is_equal(b.e_); }
  friend bool operator!=(const Sym& a, const Sym& b) { return !a.e_.is_equal(b.e_); }

 private:
  static Sym settle(const GiNaC::ex& e);
  GiNaC::ex e_;
};

/// sin and cos of a joint variable are the joint's symbols s_i and c_i.
Sym sin(const Sym& x);
Sym cos(const Sym& x);

}  // namespace dyngen::gen

namespace dyngen {
template <> struct ScalarTraits<gen::Sym> {
  static gen::Sym constant(double v);
};
template <> struct CoulombFriction<gen::Sym> {
  static gen::Sym of(const gen::Sym& qd, const gen::Sym& positive, const gen::Sym& negative);
};
template <> struct LinkMarker<gen::Sym> {
  static void mark(int link, const char* pass);
};
}  // namespace dyngen

namespace Eigen {
template <> struct NumTraits<dyngen::gen::Sym> : GenericNumTraits<dyngen::gen::Sym> {
  using Real = dyngen::gen::Sym;
  using NonInteger = dyngen::gen::Sym;
  using Literal = dyngen::gen::Sym;
  using Nested = dyngen::gen::Sym;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 3,
    MulCost = 3
  };
  static inline int digits10() { return 17; }
};
}  // namespace Eigen
