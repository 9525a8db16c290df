#pragma once
// The probe points' spherical -> x, y, z (spherical.hpp's toCartesian, per point), on arrays:
// the part of PoseMouthMeter::measure that sines and cosines dominate. The sines and cosines
// come from SLEEF (libsleef, Debian's vectorised libm; its 3.5-ulp sincos), 8 points at a time
// with AVX-512 or 4 with AVX2 when the CPU has them (picked once at run time), else libm's
// std::sin / std::cos one point at a time. Public for the tests, which check every kernel the
// CPU can run against toCartesian.
#include <cstddef>

namespace articula {

// The arrays' length must be a multiple of this (pad with zeros).
inline constexpr std::size_t kProbeLanes = 8;

// x = r cos(beta) sin(alpha), y = r sin(beta), z = r cos(beta) cos(alpha), for n points
// (n a multiple of kProbeLanes).
void probeToCartesian(std::size_t n, const double* alpha, const double* beta, const double* r,
                      double* x, double* y, double* z);

namespace detail {
// libm, one point at a time: any CPU.
void probeToCartesianScalar(std::size_t n, const double* alpha, const double* beta, const double* r,
                            double* x, double* y, double* z);
// The kernels, each in its own file compiled for its instruction set (engine/CMakeLists.txt).
// Those files include nothing but SLEEF and the intrinsics, so no inline function compiled
// for a wider instruction set can end up shared with the rest of the program.
void probeToCartesianAvx512(std::size_t n, const double* alpha, const double* beta, const double* r,
                            double* x, double* y, double* z);
void probeToCartesianAvx2(std::size_t n, const double* alpha, const double* beta, const double* r,
                          double* x, double* y, double* z);
// Which of them the CPU can run.
bool cpuHasAvx512();
bool cpuHasAvx2();
}  // namespace detail

}  // namespace articula
