// Instructions executed per call, on the target under QEMU: the Cortex-M4's SysTick counter,
// read around a loop of calls, minus the same loop around an empty call.
//
// SysTick with CLKSOURCE = 1 counts the processor clock. On a real M4F that is cycles; QEMU has
// no cycle model, and with `-icount shift=0` (run_firmware_test.cmake) its virtual clock
// advances exactly 1 ns per guest instruction, so SysTick, clocked at the mps2-an386's 25 MHz,
// ticks once every 40 instructions. calibrate() measures that ratio on a loop of a known number
// of instructions instead of assuming it, and the test checks it (firmware/README.md says why
// this counter and what the count does and does not tell about cycles).
#pragma once

#include <cstdint>

namespace dyngen_firmware {

// SysTick registers (ARMv7-M Architecture Reference Manual, B3.3): control and status, reload
// value, current value (counting down, 24 bits).
inline volatile std::uint32_t &syst_csr() { return *reinterpret_cast<volatile std::uint32_t *>(0xE000E010u); }
inline volatile std::uint32_t &syst_rvr() { return *reinterpret_cast<volatile std::uint32_t *>(0xE000E014u); }
inline volatile std::uint32_t &syst_cvr() { return *reinterpret_cast<volatile std::uint32_t *>(0xE000E018u); }

// Free-running from 2^24 - 1, no interrupt (the vector table's SysTick entry is the fault
// handler): a measurement must stay under 2^24 ticks, 671 million instructions.
inline void start_systick() {
  syst_rvr() = 0xFFFFFFu;
  syst_cvr() = 0;      // any write clears it; the next tick reloads
  syst_csr() = 1u | 4u;  // ENABLE, CLKSOURCE = processor clock, TICKINT off
}

// Ticks taken by body(), a 24-bit down-counter read before and after.
template <class Body>
std::uint32_t ticks(Body body) {
  const std::uint32_t before = syst_cvr();
  body();
  const std::uint32_t after = syst_cvr();
  return (before - after) & 0xFFFFFFu;
}

// A loop of exactly 2 n instructions (subs, bne per iteration), timed: instructions per tick
// is 2 n / ticks, to within the few instructions of the two counter reads.
constexpr std::uint32_t kCalibrationIterations = 1000000;
inline std::uint32_t calibration_ticks() {
  return ticks([] {
    std::uint32_t n = kCalibrationIterations;
    __asm__ volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
  });
}

// The stand-in for a measured function: same arguments, so the loop around it sets up the same
// registers (noipa: no clone without the unused arguments); its body is one `bx lr`.
template <class... Args>
__attribute__((noipa)) void nothing(Args...) {
  __asm__ volatile("");
}

}  // namespace dyngen_firmware
