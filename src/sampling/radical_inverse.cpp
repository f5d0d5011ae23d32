#include "sampling/radical_inverse.h"

namespace shutter {

double radical_inverse(unsigned base, std::uint64_t n) {
  // Digits are accumulated as an integer over base^k, then divided once, so the result is the
  // exact rational rounded once (1/3 is the double nearest 1/3).
  std::uint64_t reversed = 0, denominator = 1;
  while (n > 0 && denominator < (1ULL << 52) / base) {
    reversed = reversed * base + n % base;
    denominator *= base;
    n /= base;
  }
  return static_cast<double>(reversed) / static_cast<double>(denominator);
}

}  // namespace shutter
