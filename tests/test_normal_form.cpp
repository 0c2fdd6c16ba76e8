// The printed form of expressions (normal_form.hpp, emit.cpp): numeric contents that GiNaC pulls
// out of sums inside products come back where the program had them, so the code holds no
// constant beside (nearly) its reciprocal and none beyond float; and the text does not depend
// on GiNaC's internal order (the same expression built from symbols created in another order
// prints the same bytes). Each case is one that the printer before issue #12 got wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "emit.hpp"
#include "normal_form.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;
namespace gen = dyngen::gen;

// The body of a one-output function computing e, in double or float.
std::string print(const ex& e, gen::ScalarType type) {
  const gen::SymbolTable symbols(1);
  gen::FunctionSpec f{"f", "test", {}, {{"out", 1}}, gen::Program{{}, {e}, {}, true}};
  return gen::emit_function(f, symbols, type, gen::Trig::computed, gen::TrigMethod::libm);
}

// The largest and smallest magnitude of the numeric literals in the output's line (0 left out).
std::pair<double, double> literal_range(const std::string& function) {
  const std::size_t at = function.find("out[0] = ");
  const std::string text = function.substr(at + 9, function.find(';', at) - at - 9);
  static const std::regex number(R"((^|[^A-Za-z0-9_\[])((\d+\.?\d*|\.\d+)(e[-+]?\d+)?)f?)");
  double largest = 0, smallest = HUGE_VAL;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
    const double v = std::stod((*it)[2].str());
    if (v == 0) continue;
    largest = std::max(largest, v);
    smallest = std::min(smallest, v);
  }
  return {largest, smallest};
}

// Stanford's L-E had 1e-10 * ((1e+10*t79 + 26662223.0*s1)*c1 + ...): GiNaC keeps
// t79 + 0.0026662223 s1 as 1e-10 * (1e10 t79 + 26662223 s1) inside a product.
TEST(NormalForm, NestedContentReturnsIntoItsSum) {
  const symbol t79("t79"), s1("s1"), c1("c1"), x("x"), y("y");
  const ex inner = t79 + numeric(26662223, 10000000000LL) * s1;
  const ex e = (inner * c1 + numeric(3, 7) * x) * y;
  const std::string text = print(e, gen::ScalarType::double_);
  const auto [largest, smallest] = literal_range(text);
  EXPECT_LE(largest, 1.0) << text;
  EXPECT_GE(smallest, 1e-3) << text;
}

// Round-off residues (URDF rpy of 1.5708) are tiny coefficients; a product of two such sums has
// content 1e-80, and putting it all into one sum left 1e40 in the other: no float can hold it.
TEST(NormalForm, ProductOfSumsWithResiduesPrintsInFloat) {
  const symbol a("a"), b("b"), c("c"), d("d");
  const ex e = (a + numeric(3, 1) / GiNaC::pow(numeric(10), 40) * b) * (c + numeric(7, 1) / GiNaC::pow(numeric(10), 40) * d);
  std::string text;
  ASSERT_NO_THROW(text = print(e, gen::ScalarType::float_));
  EXPECT_LE(literal_range(print(e, gen::ScalarType::double_)).first, 1.0) << text;
}

// The factor a coefficient goes into, and the orientation of sums, come from the text: the same
// expression from symbols created in the opposite order (GiNaC orders by creation) prints alike.
TEST(NormalForm, TextDoesNotDependOnSymbolOrder) {
  auto build = [](bool reverse) {
    std::vector<symbol> v;
    const char* names[] = {"a", "b", "c", "d", "e"};
    for (int i = 0; i < 5; ++i) v.emplace_back(names[reverse ? 4 - i : i]);
    if (reverse) std::reverse(v.begin(), v.end());
    const ex &a = v[0], &b = v[1], &c = v[2], &d = v[3], &e = v[4];
    return (a - numeric(5, 1) / GiNaC::pow(numeric(10), 20) * b) * (c - numeric(2, 1) / GiNaC::pow(numeric(10), 20) * d) * e +
           numeric(3) * (a + 2 * b) * (c - 2 * d) - (b - a) * (d - c) * numeric(1, 3);
  };
  const std::string one = print(build(false), gen::ScalarType::double_);
  const std::string other = print(build(true), gen::ScalarType::double_);
  EXPECT_EQ(one, other);
}

// A constant beyond float names the function and the output it is in.
TEST(NormalForm, UnprintableConstantNamesFunctionAndOutput) {
  const symbol x("x");
  try {
    print(GiNaC::pow(numeric(10), 50) * x, gen::ScalarType::float_);
    FAIL() << "1e50 printed as a float";
  } catch (const gen::UnprintableConstant& e) {
    EXPECT_NE(std::string(e.what()).find("f_f, out[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
