// The latency order of programs that divide (schedule.hpp): a permutation of the temps in which
// each is defined after what it reads, the same values, the division chain ahead of work that
// does not feed it, and the recorded order kept where nothing divides.
#include <gtest/gtest.h>

#include <map>

#include "schedule.hpp"

namespace {

using GiNaC::ex;
using GiNaC::symbol;
namespace gen = dyngen::gen;

// x, y inputs; d1 = 1/(x + 1), d2 = 1/(d1 + y), d3 = 1/(d2 + x): a chain of divisions; w1..w8 a
// chain of multiply-adds that no division reads, recorded before it; out = d3 + w8.
struct Example {
  symbol x{"x"}, y{"y"};
  std::vector<symbol> w, d;
  gen::Program program;
  Example() {
    for (const char* name : {"w1", "w2", "w3", "w4", "w5", "w6", "w7", "w8"}) w.emplace_back(name);
    for (const char* name : {"d1", "d2", "d3"}) d.emplace_back(name);
    ex previous = x;
    for (const symbol& s : w) {
      program.temps.push_back({s, previous * y + 3});
      previous = s;
    }
    program.temps.push_back({d[0], 1 / (x + 1)});
    program.temps.push_back({d[1], 1 / (d[0] + y)});
    program.temps.push_back({d[2], 1 / (d[1] + x)});
    program.outputs = {d[2] + w.back()};
  }
};

std::map<std::string, std::size_t> positions(const gen::Program& p) {
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < p.temps.size(); ++i) at[GiNaC::ex_to<symbol>(p.temps[i].name).get_name()] = i;
  return at;
}

// The outputs, evaluated statement by statement in the program's order at x = 0.3, y = -1.7.
ex evaluate(const gen::Program& p, const symbol& x, const symbol& y) {
  GiNaC::exmap values{{x, GiNaC::numeric(3, 10)}, {y, GiNaC::numeric(-17, 10)}};
  for (const gen::Temp& t : p.temps) values[t.name] = t.definition.subs(values);
  return p.outputs[0].subs(values);
}

TEST(Schedule, DividingProgramIsATopologicalPermutationWithTheSameValue) {
  Example e;
  gen::Program scheduled = e.program;
  gen::schedule_if_dividing(scheduled);
  ASSERT_EQ(scheduled.temps.size(), e.program.temps.size());
  const auto at = positions(scheduled);
  ASSERT_EQ(at.size(), e.program.temps.size());  // every temp once
  for (const gen::Temp& t : scheduled.temps) {
    for (auto it = t.definition.preorder_begin(); it != t.definition.preorder_end(); ++it) {
      if (!GiNaC::is_a<symbol>(*it)) continue;
      if (auto read = at.find(GiNaC::ex_to<symbol>(*it).get_name()); read != at.end()) {
        EXPECT_LT(read->second, at.at(GiNaC::ex_to<symbol>(t.name).get_name())) << t.definition;
      }
    }
  }
  EXPECT_TRUE((evaluate(scheduled, e.x, e.y) - evaluate(e.program, e.x, e.y)).is_zero());
}

TEST(Schedule, DivisionChainStartsBeforeTheWorkItDoesNotNeed) {
  Example e;
  gen::schedule_if_dividing(e.program);
  const auto at = positions(e.program);
  EXPECT_LT(at.at("d1"), at.at("w2"));  // recorded, d1 came after all of w1..w8
  EXPECT_LT(at.at("d2"), at.at("w8"));
  EXPECT_FALSE(e.program.temps.front().banner.empty());  // says the order is not the recursion's
}

TEST(Schedule, ProgramWithoutDivisionKeepsItsOrder) {
  Example e;
  e.program.temps.resize(8);  // w1..w8 only
  e.program.outputs = {e.w.back()};
  gen::Program scheduled = e.program;
  gen::schedule_if_dividing(scheduled);
  for (std::size_t i = 0; i < scheduled.temps.size(); ++i) EXPECT_TRUE(scheduled.temps[i].name.is_equal(e.program.temps[i].name));
}

TEST(Schedule, SameProgramSameOrder) {
  Example a, b;
  gen::schedule_if_dividing(a.program);
  gen::schedule_if_dividing(b.program);
  for (std::size_t i = 0; i < a.program.temps.size(); ++i)
    EXPECT_EQ(GiNaC::ex_to<symbol>(a.program.temps[i].name).get_name(), GiNaC::ex_to<symbol>(b.program.temps[i].name).get_name());
}

}  // namespace
