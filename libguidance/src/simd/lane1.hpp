// One candidate per "pack": plain double with the same helper names as Pack4 and
// Pack8, so the batch kernel also compiles as a scalar kernel (no SIMD; the same lane_math sin/atan).
#pragma once

#include <cmath>

namespace guidance::simd {

template <class T>
T load_lanes(const double* p);
template <>
inline double load_lanes<double>(const double* p) { return *p; }
inline void store_lanes(double a, double* p) { *p = a; }

inline double select(bool mask, double a, double b) { return mask ? b : a; }
inline bool greater(double a, double b) { return a > b; }
inline bool less(double a, double b) { return a < b; }
inline bool greater_equal(double a, double b) { return a >= b; }
inline bool less_equal(double a, double b) { return a <= b; }
inline bool any_greater(double a, double b) { return a > b; }
inline double abs(double a) { return std::abs(a); }

}  // namespace guidance::simd
