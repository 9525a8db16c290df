#include "articula/head/probe_trig.hpp"

#include <cmath>

namespace articula {
namespace detail {

void probeToCartesianScalar(std::size_t n, const double* alpha, const double* beta, const double* r,
                            double* x, double* y, double* z) {
    for (std::size_t q = 0; q < n; ++q) {
        const double c = std::cos(beta[q]);
        x[q] = r[q] * c * std::sin(alpha[q]);
        y[q] = r[q] * std::sin(beta[q]);
        z[q] = r[q] * c * std::cos(alpha[q]);
    }
}

bool cpuHasAvx512() {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
    return false;
#endif
}

bool cpuHasAvx2() {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

}  // namespace detail

namespace {

using Kernel = void (*)(std::size_t, const double*, const double*, const double*, double*, double*,
                        double*);

Kernel pickKernel() {
    if (detail::cpuHasAvx512()) return detail::probeToCartesianAvx512;
    if (detail::cpuHasAvx2()) return detail::probeToCartesianAvx2;
    return detail::probeToCartesianScalar;
}

}  // namespace

void probeToCartesian(std::size_t n, const double* alpha, const double* beta, const double* r,
                      double* x, double* y, double* z) {
    static const Kernel kernel = pickKernel();
    kernel(n, alpha, beta, r, x, y, z);
}

}  // namespace articula
