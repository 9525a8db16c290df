#include "articula/head/muscle_influence.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "articula/head/muscle_field.hpp"
#include "articula/surface/bspline_basis.hpp"

namespace articula {

std::vector<double> muscleControlWeights(const PoseLibrary& library, int muscle,
                                         std::optional<double> sigmaOverride) {
    if (muscle < 0 || muscle >= int(library.muscles.size()))
        throw std::out_of_range("muscle index " + std::to_string(muscle) + " is outside [0, " +
                                std::to_string(library.muscles.size()) + ")");
    // A library holding only this muscle, mirror resolved into plain geometry, and a probe pose
    // with a unit r0: the engine's own displacement is then exactly the weight field.
    Muscle probeMuscle = resolveMirrors(library)[muscle];
    probeMuscle.mirrorOf.clear();
    PoseLibrary probe;
    probe.head = library.head;
    probe.muscles = {probeMuscle};
    Pose pose;
    pose.key = "probe";
    pose.muscles[probeMuscle.name] = {0.0, 0.0, 1.0, sigmaOverride};
    const std::vector<Spherical> d = poseDisplacement(probe, pose);
    const double peak = peakDisplacement(1.0);
    std::vector<double> weights(d.size());
    for (std::size_t k = 0; k < d.size(); ++k) weights[k] = std::clamp(d[k].r / peak, 0.0, 1.0);
    return weights;
}

std::vector<float> muscleSurfaceInfluence(const PoseLibrary& library, int muscle,
                                          const Tessellator& sampling,
                                          std::optional<double> sigmaOverride) {
    const SurfaceSpec& spec = library.head.spec;
    if (!(sampling.spec() == spec))
        throw std::invalid_argument("muscleSurfaceInfluence: the sampling is for another net");
    const std::vector<double> w = muscleControlWeights(library, muscle, sigmaOverride);
    const PeriodicBasis bu(spec.nu, spec.orderU);
    const ClampedBasis bv(spec.nv, spec.orderV);
    std::vector<BasisSpan> columns(sampling.su()), rows(sampling.sv());
    for (int a = 0; a < sampling.su(); ++a) columns[a] = bu.evaluate(sampling.sampleU(a));
    for (int b = 0; b < sampling.sv(); ++b) rows[b] = bv.evaluate(sampling.sampleV(b));
    std::vector<float> out(std::size_t(sampling.vertexCount()));
    for (int b = 0; b < sampling.sv(); ++b)
        for (int a = 0; a < sampling.su(); ++a) {
            const BasisSpan &cu = columns[a], &cv = rows[b];
            double sum = 0.0;
            for (int l = 0; l < cv.order; ++l) {
                const int j = cv.first + l;
                for (int k = 0; k < cu.order; ++k) {
                    const int i = ((cu.first + k) % spec.nu + spec.nu) % spec.nu;
                    sum += cu.value[k] * cv.value[l] * w[i + spec.nu * j];
                }
            }
            out[a + std::size_t(sampling.su()) * b] = float(std::clamp(sum, 0.0, 1.0));
        }
    return out;
}

}  // namespace articula
