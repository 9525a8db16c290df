// Compiled with -mavx512f -mavx512dq -mfma (engine/CMakeLists.txt); called only when the CPU
// has them. Includes nothing but the intrinsics and SLEEF (see articula/head/probe_trig.hpp).
#include <cstddef>
#if defined(__x86_64__) && defined(__AVX512F__)
#include <immintrin.h>
#include <sleef.h>
#endif

namespace articula::detail {

void probeToCartesianAvx512(std::size_t n, const double* alpha, const double* beta, const double* r,
                            double* x, double* y, double* z) {
#if defined(__x86_64__) && defined(__AVX512F__)
    for (std::size_t q = 0; q < n; q += 8) {
        const Sleef___m512d_2 a = Sleef_sincosd8_u35avx512f(_mm512_loadu_pd(alpha + q));
        const Sleef___m512d_2 b = Sleef_sincosd8_u35avx512f(_mm512_loadu_pd(beta + q));
        const __m512d radius = _mm512_loadu_pd(r + q);
        const __m512d rc = _mm512_mul_pd(radius, b.y);  // r cos(beta), as toCartesian rounds
        _mm512_storeu_pd(x + q, _mm512_mul_pd(rc, a.x));
        _mm512_storeu_pd(y + q, _mm512_mul_pd(radius, b.x));
        _mm512_storeu_pd(z + q, _mm512_mul_pd(rc, a.y));
    }
#else
    (void)n, (void)alpha, (void)beta, (void)r, (void)x, (void)y, (void)z;
#endif
}

}  // namespace articula::detail
