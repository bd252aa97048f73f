// Lane helpers for plain doubles (select, comparisons, an exact floor without a libm call). The
// SIMD packs define the same names in their own namespace, found by argument-dependent lookup, so
// templates written with these names run on one double or on a pack of candidates.
#pragma once

// Forces inlining of the lane math and the plants' right-hand sides into the batch kernels: GCC
// otherwise keeps lane_atan<Pack4>, the sine's quadrant step and the MMG derivative out of line,
// and a pack then makes a round trip through memory at every call (the MMG kernel ran 2x slower).
// Inlining changes no rounding (contraction is off). Not under AddressSanitizer: there it only
// makes huge instrumented functions (the sanitizer build took three times as long) and tests nothing.
#if defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define GUIDANCE_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define GUIDANCE_ALWAYS_INLINE inline
#endif

#include <cmath>
#include <cstdint>

namespace guidance {

namespace lanes {
// Lane helpers for plain doubles; the packs define the same names in their namespace (found by ADL).
// floor without a libm call (baseline x86-64 has no roundsd): exact, so it equals std::floor and
// the packs' floor bit for bit, sign of zero included.
inline double floor(double x) {
  if (!(std::abs(x) < 4.5e15)) return std::floor(x);  // already an integer, or inf / NaN
  const double t = static_cast<double>(static_cast<std::int64_t>(x));  // rounds toward zero
  return t > x ? t - 1.0 : std::copysign(t, x);
}
inline double select(bool mask, double a, double b) { return mask ? b : a; }  // mask lanes take b
inline bool less(double a, double b) { return a < b; }
inline bool greater(double a, double b) { return a > b; }
inline bool greater_equal(double a, double b) { return a >= b; }
inline bool less_equal(double a, double b) { return a <= b; }
inline bool any_greater(double a, double b) { return a > b; }  // the packs: a > b in any lane
}  // namespace lanes

}  // namespace guidance
