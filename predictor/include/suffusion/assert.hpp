// Debug checks of invariants: conditions that hold unless the code is wrong (an index in range,
// a positive quadrature weight). Input a user can get wrong is checked always, with an error.
//
//   SUFFUSION_ASSERT(dof >= 0 && dof < size, "dof %d of %d", dof, size);
//
// Compiled in where SUFFUSION_ENABLE_ASSERTS is defined (Debug builds and the sanitizer build,
// top CMakeLists.txt); elsewhere neither the condition nor the values are evaluated. A failed
// check prints file:line, the condition and the values (printf format) to stderr and calls
// std::abort(): no exceptions, so that the embedded predictor can use it too.
#pragma once

#ifdef SUFFUSION_ENABLE_ASSERTS

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace suffusion::detail {

[[noreturn]] __attribute__((format(printf, 4, 5))) inline void assertion_failed(const char* file, int line,
                                                                                const char* condition,
                                                                                const char* format, ...) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s: ", file, line, condition);
  va_list values;
  va_start(values, format);
  std::vfprintf(stderr, format, values);
  va_end(values);
  std::fputc('\n', stderr);
  std::abort();
}

}  // namespace suffusion::detail

#define SUFFUSION_ASSERT(condition, ...) \
  ((condition) ? static_cast<void>(0)    \
               : ::suffusion::detail::assertion_failed(__FILE__, __LINE__, #condition, __VA_ARGS__))

#else

namespace suffusion::detail {
template <class... Operands>
constexpr bool unevaluated(const Operands&...) { return true; }
}  // namespace suffusion::detail

// The condition and the values stay unevaluated operands: they must compile, and their names
// count as used.
#define SUFFUSION_ASSERT(condition, ...) \
  static_cast<void>(sizeof(::suffusion::detail::unevaluated((condition), __VA_ARGS__)))

#endif
