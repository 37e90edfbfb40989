// A hint to take a cache line for writing ahead of the store (x86 PREFETCHW). A sphere's line
// that the other core read in the force pass (as a pair's partner) is shared; the store into
// it waits for the other core's copy to be invalidated, a core-to-core round trip (about
// 250 ns one way on the 2-core development machine), and the hint starts that early.
#pragma once

#if defined(__x86_64__)
#include <cpuid.h>
#endif

namespace suffusion::dem::detail {

// Whether the processor has PREFETCHW (CPUID 8000_0001h, ECX bit 8: every AMD64 processor,
// Intel's since Broadwell; some older Intel ones fault on it).
inline bool processor_prefetches_for_write() {
#if defined(__x86_64__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  return __get_cpuid(0x80000001u, &eax, &ebx, &ecx, &edx) && (ecx & bit_PRFCHW) != 0;
#else
  return true;  // __builtin_prefetch(address, 1) below
#endif
}

// Only where processor_prefetches_for_write(). An instruction of its own on x86-64: GCC emits
// a read prefetch for __builtin_prefetch(address, 1) unless built for PREFETCHW.
inline void prefetch_for_write(const void* address) {
#if defined(__x86_64__)
  asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(address)));
#else
  __builtin_prefetch(address, 1);
#endif
}

}  // namespace suffusion::dem::detail
