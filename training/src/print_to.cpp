#include "print_to.hpp"

#include <cstdarg>
#include <cstdio>
#include <ostream>
#include <string>

namespace suffusion::training {

void print_to(std::ostream& out, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int size = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text(static_cast<std::size_t>(size > 0 ? size : 0) + 1, '\0');
  std::vsnprintf(text.data(), text.size(), format, again);
  va_end(again);
  text.pop_back();  // vsnprintf's terminating NUL
  out << text;
}

}  // namespace suffusion::training
