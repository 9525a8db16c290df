// Compiled with -mavx2 -mfma (engine/CMakeLists.txt); called only when the CPU has them.
// Includes nothing but the intrinsics and SLEEF (see articula/head/probe_trig.hpp).
#include <cstddef>
#if defined(__x86_64__) && defined(__AVX2__)
#include <immintrin.h>
#include <sleef.h>
#endif

namespace articula::detail {

void probeToCartesianAvx2(std::size_t n, const double* alpha, const double* beta, const double* r,
                          double* x, double* y, double* z) {
#if defined(__x86_64__) && defined(__AVX2__)
    for (std::size_t q = 0; q < n; q += 4) {
        const Sleef___m256d_2 a = Sleef_sincosd4_u35avx2(_mm256_loadu_pd(alpha + q));
        const Sleef___m256d_2 b = Sleef_sincosd4_u35avx2(_mm256_loadu_pd(beta + q));
        const __m256d radius = _mm256_loadu_pd(r + q);
        const __m256d rc = _mm256_mul_pd(radius, b.y);  // r cos(beta), as toCartesian rounds
        _mm256_storeu_pd(x + q, _mm256_mul_pd(rc, a.x));
        _mm256_storeu_pd(y + q, _mm256_mul_pd(radius, b.x));
        _mm256_storeu_pd(z + q, _mm256_mul_pd(rc, a.y));
    }
#else
    (void)n, (void)alpha, (void)beta, (void)r, (void)x, (void)y, (void)z;
#endif
}

}  // namespace articula::detail
