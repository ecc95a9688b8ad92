#pragma once

#include <sleef.h>

namespace farlab::portable {

// Elementary functions with the same bits on every machine. glibc's exp, log, pow, asin, sin, cos, atan2
// (and their float forms) choose an FMA or an SSE2 code path by the processor they run on, and the
// two can differ in the last bit, which one random draw or one weight turns into a different run,
// and one vertex into a different pixel.
// SLEEF's "cinz" pure-C functions use neither FMA nor the processor's features: deterministic on
// every platform (SLEEF's documentation), within 1.0 ULP.
inline double exp(double x) { return Sleef_cinz_expd1_u10purec(x); }
inline float exp(float x) { return Sleef_cinz_expf1_u10purec(x); }
inline double log(double x) { return Sleef_cinz_logd1_u10purec(x); }
inline float log(float x) { return Sleef_cinz_logf1_u10purec(x); }
inline double pow(double x, double y) { return Sleef_cinz_powd1_u10purec(x, y); }
inline float pow(float x, float y) { return Sleef_cinz_powf1_u10purec(x, y); }
inline float asin(float x) { return Sleef_cinz_asinf1_u10purec(x); }
inline float sin(float x) { return Sleef_cinz_sinf1_u10purec(x); }
inline float cos(float x) { return Sleef_cinz_cosf1_u10purec(x); }
inline double atan2(double y, double x) { return Sleef_cinz_atan2d1_u10purec(y, x); }

}  // namespace farlab::portable
