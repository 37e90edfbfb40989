// "cells[2].area_m2" for every index, built at compile time: a ParameterProblem names its
// field with a static string, and the C ABI's arrays of structs need one per element.
#pragma once

#include <cstddef>

namespace suffusion::detail {

template <std::size_t N>
struct FixedText {
  char text[N];
  constexpr FixedText(const char (&s)[N]) {  // NOLINT: implicit, to be a template argument
    for (std::size_t k = 0; k < N; ++k) text[k] = s[k];
  }
  static constexpr std::size_t length = N - 1;
};

// names[k] = "<array>[k].<field>" for k < Count (Count <= 100).
template <FixedText Array, FixedText Field, std::size_t Count>
struct IndexedNames {
  static constexpr std::size_t size = Array.length + Field.length + 6;  // "[kk]." and the terminator
  char text[Count][size]{};

  constexpr IndexedNames() {
    for (std::size_t k = 0; k < Count; ++k) {
      std::size_t at = 0;
      for (std::size_t c = 0; c < Array.length; ++c) text[k][at++] = Array.text[c];
      text[k][at++] = '[';
      if (k >= 10) text[k][at++] = static_cast<char>('0' + k / 10);
      text[k][at++] = static_cast<char>('0' + k % 10);
      text[k][at++] = ']';
      text[k][at++] = '.';
      for (std::size_t c = 0; c < Field.length; ++c) text[k][at++] = Field.text[c];
    }
  }
  constexpr const char* operator[](int index) const { return text[index]; }
};

template <FixedText Array, FixedText Field, std::size_t Count>
inline constexpr IndexedNames<Array, Field, Count> indexed_names{};

}  // namespace suffusion::detail
