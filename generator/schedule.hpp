// The order in which a program's temps are printed, for a core that executes out of order.
#pragma once
#include "program.hpp"

namespace dyngen::gen {

/// Reorders the temps of p by list scheduling (critical path first, two statements per cycle of
/// a latency model, live values kept near the registers there are) if p divides; the values and
/// the op counts do not change.
///
/// Why: a compiler on x86-64 emits statements in about the order they are printed (GCC runs no
/// scheduler before register allocation there), and an out-of-order core looks only a few
/// hundred instructions ahead. Printed as recorded, forward dynamics and its derivatives run
/// their passes one after the other (h, then D, then LDL^T with a chain of divisions, then the
/// derivatives), so the divisions' latency stalls a window that holds no independent work; the
/// scheduled order interleaves that work. Side by side on the PUMA-600 (GCC 12, Zen 5, medians
/// of 6), recorded -> scheduled: at -O3 -march=native forward dynamics 73.7 -> 66.1 ns and its
/// derivatives 279 -> 239 ns; at -O2 forward dynamics 92.6 -> 88.9 ns, but the derivatives 558 -> 611 ns
/// slower (SSE2's 16 registers spill more when passes interleave). Programs that do not divide
/// keep the recorded order, whose banners say which link each block belongs to: scheduled, the
/// improved N-E tau was not faster (33.9 -> 34.0 ns), nor were C and the inverse-dynamics
/// derivatives at -O2.
void schedule_if_dividing(Program& p);

}  // namespace dyngen::gen
