// The fuzz targets' reading of their input (tests/fuzz/fuzz_c_api.cpp, fuzz_dam_c_api.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fuzz {

// The input, consumed front to back; zeros once it is used up.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T take() {
    T value{};
    const std::size_t n = size_ - at_ < sizeof(T) ? size_ - at_ : sizeof(T);
    std::memcpy(&value, data_ + at_, n);
    at_ += n;
    return value;
  }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A time or span from the input: as it is when it is not a finite positive number (the ABI
// must refuse it), else folded into 100 steps of max_step_s, so that most calls take
// microseconds and the fuzzer explores the states, not the step budget (its bound has a test).
inline double span(Bytes& in, double max_step_s) {
  const double x = in.take<double>();
  if (!(x > 0.0) || !std::isfinite(x) || !(max_step_s > 0.0) || !std::isfinite(max_step_s)) return x;
  return std::fmod(x, 100.0 * max_step_s);
}

}  // namespace fuzz
