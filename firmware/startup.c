/* Minimal start-up for the Cortex-M4F of QEMU's mps2-an386: vector table, reset handler, and a
 * fault handler that ends QEMU instead of hanging. Input/output is newlib's librdimon, which
 * does every call through ARM semihosting (BKPT 0xAB); QEMU serves it with -semihosting.
 *
 * Not rdimon's own crt0: it asks the debugger (SYS_HEAPINFO) where stack and heap go, which
 * depends on how QEMU guesses the RAM layout; here the linker script says so. */
#include <stdint.h>
#include <stdlib.h>

extern int main(void);
extern void initialise_monitor_handles(void); /* librdimon: opens stdin/stdout/stderr */
extern void __libc_init_array(void);          /* newlib: runs the static constructors */

/* From mps2_an386.ld. */
extern uint32_t __bss_start__[], __bss_end__[], __stack_top[];

void Reset_Handler(void);
void Fault_Handler(void);

/* The 16 system exceptions; no interrupt is enabled, so no IRQ entries. Word 0 is the initial
 * stack pointer, word 1 the reset vector; the core loads both from address 0 at reset. */
__attribute__((section(".isr_vector"), used)) static const uintptr_t vectors[16] = {
    (uintptr_t)__stack_top,   /* initial SP: the top of RAM */
    (uintptr_t)Reset_Handler, /* reset */
    (uintptr_t)Fault_Handler, /* NMI */
    (uintptr_t)Fault_Handler, /* HardFault */
    (uintptr_t)Fault_Handler, /* MemManage */
    (uintptr_t)Fault_Handler, /* BusFault */
    (uintptr_t)Fault_Handler, /* UsageFault, e.g. an FPU instruction with the FPU off */
    0, 0, 0, 0,
    (uintptr_t)Fault_Handler, /* SVCall */
    (uintptr_t)Fault_Handler, /* DebugMonitor */
    0,
    (uintptr_t)Fault_Handler, /* PendSV */
    (uintptr_t)Fault_Handler, /* SysTick */
};

/* One semihosting call: operation in r0, argument in r1, result in r0. */
static uintptr_t semihost(uintptr_t op, uintptr_t arg) {
  register uintptr_t r0 __asm__("r0") = op;
  register uintptr_t r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void Reset_Handler(void) {
  /* The FPU is off at reset: CPACR (0xE000ED88) bits 20-23 give CP10 and CP11 (the FPU) full
   * access; the barriers make sure no FPU instruction runs before that takes effect. Nothing
   * before this point may use a floating-point register. */
  *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");

  /* .bss is zeroed here as on a real reset. .data needs no copy: QEMU's ELF loader writes
   * every segment at its run address, which for .data is already RAM. */
  for (uint32_t *p = __bss_start__; p < __bss_end__; ++p) *p = 0;

  __libc_init_array();
  initialise_monitor_handles();
  exit(main()); /* newlib's exit flushes stdout; librdimon's _exit is semihosting SYS_EXIT */
}

/* newlib's __libc_init_array and __libc_fini_array call these; crti.o would define them, but
 * -nostartfiles leaves it out along with rdimon's crt0. */
void _init(void);
void _fini(void);
void _init(void) {}
void _fini(void) {}

/* Any fault: say so and end QEMU with a failure status (SYS_EXIT, reason RunTimeErrorUnknown),
 * so that a broken image fails the test at once instead of spinning until the timeout. */
void Fault_Handler(void) {
  semihost(0x04 /* SYS_WRITE0 */, (uintptr_t) "dyngen firmware: fault exception\n");
  for (;;) semihost(0x18 /* SYS_EXIT */, 0x20023 /* ADP_Stopped_RunTimeErrorUnknown */);
}
