#include <immintrin.h>

// The instruction test's check of itself: an approximate reciprocal square root that the test
// must find and name, so that a broken disassembly or pattern cannot pass in silence.
float approximate_fixture_reciprocal_sqrt(float x) { return _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x))); }
