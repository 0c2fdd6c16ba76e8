#include "schedule.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ops.hpp"

namespace dyngen::gen {

namespace {

// Cycles from a statement's inputs to its value: a multiply-add, a division's extra latency,
// and a sum's additions as the compiler contracts them (about their square root, in pairs).
double latency(const OpCount& n) {
  return 4.0 + (n.div > 0 ? 13.0 : 0.0) + 2.0 * std::sqrt(static_cast<double>(std::max(0L, n.add - 1)));
}

// The temps e reads, by their position in index (sorted, once each).
std::vector<std::size_t> temps_read(const GiNaC::ex& e, const std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less>& index) {
  std::vector<std::size_t> reads;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it))
      if (auto found = index.find(*it); found != index.end()) reads.push_back(found->second);
  std::sort(reads.begin(), reads.end());
  reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
  return reads;
}

}  // namespace

void schedule_if_dividing(Program& p) {
  const std::size_t n = p.temps.size();
  std::vector<double> cost(n);
  bool divides = false;
  for (std::size_t i = 0; i < n; ++i) {
    const OpCount ops = count_ops(p.temps[i].definition, p.factor);
    cost[i] = latency(ops);
    divides = divides || ops.div > 0;
  }
  for (const GiNaC::ex& o : p.outputs) divides = divides || count_ops(o, p.factor).div > 0;
  if (!divides) return;

  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;  // temp name -> position as recorded
  for (std::size_t i = 0; i < n; ++i) index.emplace(p.temps[i].name, i);
  std::vector<std::vector<std::size_t>> reads(n), users(n);
  for (std::size_t i = 0; i < n; ++i) {
    reads[i] = temps_read(p.temps[i].definition, index);
    for (std::size_t r : reads[i]) users[r].push_back(i);
  }
  std::vector<long> unread(n);  // users not yet scheduled; a value an output reads stays live
  for (std::size_t i = 0; i < n; ++i) unread[i] = static_cast<long>(users[i].size());
  for (const GiNaC::ex& o : p.outputs)
    for (std::size_t r : temps_read(o, index)) ++unread[r];
  // Height: the latency from a statement to the end of the longest chain that reads it.
  std::vector<double> height(n, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    double below = 0.0;
    for (std::size_t u : users[i]) below = std::max(below, height[u]);
    height[i] = cost[i] + below;
  }

  // List scheduling: each cycle, up to two statements whose inputs are there; the highest first
  // (ties: as recorded), but while 24 or more values are live, the one that ends the most live
  // ranges (24: between SSE2's 16 registers and AVX-512's 32; of 8, 14, 24 and no limit, the
  // best for the PUMA-600's forward-dynamics derivatives at -O2 and at -O3 -march=native).
  constexpr int kPerCycle = 2;
  constexpr long kLive = 24;
  std::vector<std::size_t> waiting(n), ready, order;
  std::vector<double> ready_at(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if ((waiting[i] = reads[i].size()) == 0) ready.push_back(i);
  order.reserve(n);
  long live = 0;
  for (double now = 0.0; order.size() < n; now += 1.0) {
    for (int issued = 0; issued < kPerCycle; ++issued) {
      std::size_t best = n;
      long best_ends = 0;
      for (std::size_t i : ready) {
        if (ready_at[i] > now) continue;
        long ends = -1;  // its own value begins
        for (std::size_t r : reads[i]) ends += unread[r] == 1;
        bool better = best == n;
        if (!better && live >= kLive && ends != best_ends) better = ends > best_ends;
        else if (!better) better = height[i] != height[best] ? height[i] > height[best] : i < best;
        if (better) best = i, best_ends = ends;
      }
      if (best == n) break;  // nothing whose inputs are there: the next cycle
      ready.erase(std::find(ready.begin(), ready.end(), best));
      order.push_back(best);
      live += 1;
      for (std::size_t r : reads[best]) live -= --unread[r] == 0;
      for (std::size_t u : users[best]) {
        ready_at[u] = std::max(ready_at[u], now + cost[best]);
        if (--waiting[u] == 0) ready.push_back(u);
      }
    }
  }
  std::vector<Temp> temps;
  temps.reserve(n);
  for (std::size_t i : order) {
    temps.push_back(p.temps[i]);
    temps.back().banner.clear();  // a link's block is no longer one block
  }
  if (!temps.empty()) temps.front().banner = "statements in latency order (generator/schedule.hpp): the passes interleave";
  p.temps = std::move(temps);
}

}  // namespace dyngen::gen
