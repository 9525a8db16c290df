// The default head: a 40 x 30 bicubic net generated from an anatomical description.
//
// Columns: i -> alpha = pi * (t - c sin(pi t) / pi), t = 2i/nu - 1, so column nu/2 is the
// face's midline (alpha = 0), column 0 the back (alpha = pi, the u seam), and columns are
// about 3.5 times denser on the face than at the back (c = 0.55).
// Rows (bottom to top): 0-2 neck, 3-5 under the chin and the chin, 6 the fold under the lower
// lip, 7 lower lip (outer), 8 lower lip (contact edge), 9-11 the mouth cavity (the surface
// folds inward here between the lips), 12 upper lip (contact edge), 13 upper lip (outer),
// 14 philtrum, 15 under the nose, 16 nose tip, 17 nose bridge, 18-20 cheeks and eyes,
// 21 brows, 22-28 forehead and skull, 29 crown (a pole).
#include "articula/head/head_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace articula {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kColumnDensity = 0.55;

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double bump(double a, double a0, double wa, double b, double b0, double wb) {
    const double da = (a - a0) / wa, db = (b - b0) / wb;
    return std::exp(-(da * da + db * db));
}

double columnAlpha(double i, int nu) {
    const double t = 2.0 * i / nu - 1.0;
    return kPi * t - kColumnDensity * std::sin(kPi * t);
}

// Inverse of columnAlpha (Newton), for placing landmarks by angle.
double alphaToColumn(double alpha, int nu) {
    double t = alpha / kPi;
    for (int k = 0; k < 30; ++k) {
        const double f = kPi * t - kColumnDensity * std::sin(kPi * t) - alpha;
        const double df = kPi - kColumnDensity * kPi * std::cos(kPi * t);
        t -= f / df;
    }
    return (t + 1.0) * nu / 2.0;
}

// Row latitudes at the face's midline.
constexpr std::array<double, default_head::kRows> kRowBeta = {
    -1.22,  -1.06,  -0.86,  -0.70,  -0.60,  -0.50,  -0.41,  -0.335, -0.287, -0.284,
    -0.281, -0.278, -0.275, -0.215, -0.150, -0.090, -0.020, 0.070,  0.150,  0.235,
    0.310,  0.385,  0.480,  0.620,  0.780,  0.950,  1.120,  1.290,  1.440,  kPi / 2};

constexpr int kLowerLipRow = 7, kLowerInnerRow = 8, kCavityRow = 10, kUpperInnerRow = 12,
              kUpperLipRow = 13, kChinRow = 5, kNoseRow = 16;

// How much a column belongs to the mouth (1 between the corners, 0 on the cheeks).
double mouthWeight(double alpha) {
    return 1.0 - smoothstep(0.20, 0.40, std::abs(alpha));
}

// The skull and face without the mouth fold: distance from the centre at (alpha, beta).
double skin(double alpha, double beta) {
    const double front = std::max(0.0, std::cos(alpha));  // 1 at the face, 0 at the sides
    // An ellipsoid, narrower in the jaw and deeper at the back of the skull.
    const double jaw = smoothstep(0.0, -0.75, beta);
    const double ax = 0.73 - 0.20 * jaw * (0.5 + 0.5 * front);
    const double by = beta > 0 ? 0.97 : 1.0;
    const double cz = (std::cos(alpha) > 0 ? 0.93 - 0.10 * jaw * (1 - front) : 0.98);
    const double cb = std::cos(beta), sb = std::sin(beta);
    const double sx = cb * std::sin(alpha) / ax, sy = sb / by, sz = cb * std::cos(alpha) / cz;
    double r = 1.0 / std::sqrt(sx * sx + sy * sy + sz * sz);

    const double aa = std::abs(alpha);
    // Flatten the face a little so features stand out of a plane, not a ball.
    r -= 0.03 * front * front * bump(alpha, 0, 0.6, beta, 0.05, 0.45);
    // Nose: tip at beta ~ -0.02, bridge rising to the brows, nostrils beside the tip.
    const double noseProfile =
        beta < -0.02 ? smoothstep(-0.10, -0.02, beta) : 1.0 - 0.82 * smoothstep(-0.02, 0.30, beta);
    const double noseWidth = 0.075 + 0.05 * smoothstep(0.25, -0.02, beta);
    r += 0.21 * noseProfile * std::exp(-(alpha / noseWidth) * (alpha / noseWidth)) *
         (beta > -0.12 && beta < 0.40 ? 1.0 : 0.0);
    r += 0.05 * bump(aa, 0.12, 0.05, beta, -0.05, 0.05);  // nostril wings
    // Eye sockets with the eyeball inside, brow ridges above.
    r -= 0.10 * bump(aa, 0.34, 0.13, beta, 0.245, 0.08);
    r += 0.055 * bump(aa, 0.34, 0.075, beta, 0.24, 0.042);
    r += 0.040 * bump(aa, 0.30, 0.19, beta, 0.39, 0.05);
    r += 0.025 * bump(alpha, 0.0, 0.06, beta, 0.30, 0.08);  // bridge between the eyes
    // Cheekbones and cheeks.
    r += 0.030 * bump(aa, 0.55, 0.16, beta, 0.10, 0.10);
    r += 0.010 * bump(aa, 0.42, 0.15, beta, -0.18, 0.12);
    // Chin.
    r += 0.075 * bump(alpha, 0, 0.24, beta, -0.53, 0.08);
    return r;
}

Spherical facePoint(int i, int j, int nu) {
    const double alpha = columnAlpha(i, nu);
    const double m = mouthWeight(alpha);
    double beta = kRowBeta[j];
    // Away from the mouth, rows 8..12 spread evenly between the lips' outer rows.
    if (j >= kLowerInnerRow && j <= kUpperInnerRow) {
        const double even =
            kRowBeta[kLowerLipRow] + (kRowBeta[kUpperLipRow] - kRowBeta[kLowerLipRow]) *
                                         (j - kLowerLipRow) / double(kUpperLipRow - kLowerLipRow);
        beta = m * beta + (1 - m) * even;
    }
    // The mouth line sags slightly towards the corners.
    beta -=
        0.03 * (1 - m) * smoothstep(0.1, 0.45, std::abs(alpha)) * (j >= 6 && j <= 14 ? 1.0 : 0.0);
    double r = skin(alpha, beta);
    // The fold: lips bulge out, the cavity goes in.
    static constexpr std::array<double, default_head::kRows> kFold = {
        0, 0, 0, 0, 0, 0, -0.014, 0.036, 0.022, -0.05, -0.22, -0.05, 0.022, 0.036, 0.006,
        0, 0, 0, 0, 0, 0, 0,      0,     0,     0,     0,     0,     0,     0,     0};
    const double lipShape =
        j == kLowerLipRow || j == kUpperLipRow || j == kLowerInnerRow || j == kUpperInnerRow
            ? 1.0 - smoothstep(0.12, 0.40, std::abs(alpha))
            : m;
    r += kFold[j] * lipShape;
    return {alpha, beta, r};
}

// Neck rows as a slightly oval cylinder behind the chin, built in x, y, z.
Spherical neckPoint(int i, int j, int nu) {
    const double alpha = columnAlpha(i, nu);
    static constexpr std::array<double, 3> kY = {-1.22, -1.02, -0.84};
    static constexpr std::array<double, 3> kRadius = {0.50, 0.47, 0.48};
    const double rx = kRadius[j], rz = kRadius[j] * 1.05;
    const glm::dvec3 p{rx * std::sin(alpha), kY[j], rz * std::cos(alpha) - 0.10};
    return toSpherical(p);
}

}  // namespace

const Landmark* HeadModel::findLandmark(const std::string& name) const {
    for (const auto& l : landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

std::vector<glm::dvec3> toCartesian(const std::vector<Spherical>& net) {
    std::vector<glm::dvec3> out(net.size());
    for (std::size_t k = 0; k < net.size(); ++k) out[k] = toCartesian(net[k]);
    return out;
}

HeadModel makeDefaultHead() {
    HeadModel head;
    const int nu = default_head::kColumns, nv = default_head::kRows;
    head.spec = {nu, nv, 4, 4};
    head.rest.resize(static_cast<std::size_t>(nu) * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            head.at(i, j) = j < 3 ? neckPoint(i, j, nu) : facePoint(i, j, nu);
    // The crown row collapses to a pole; the row below lies level with it, so the crown is
    // smooth (its tangent plane is the plane of that ring) instead of a cone point.
    const double crown = skin(0.0, kPi / 2);
    for (int i = 0; i < nu; ++i) {
        head.at(i, nv - 1) = {0.0, kPi / 2, crown};
        const glm::dvec3 p = toCartesian(head.at(i, nv - 2));
        const double rho = std::hypot(p.x, p.z);
        head.at(i, nv - 2) = toSpherical(
            {rho * std::sin(columnAlpha(i, nu)), crown, rho * std::cos(columnAlpha(i, nu))});
    }

    const ClampedBasis bv(nv, 4);
    const double mid = 0.5;
    const double corner = alphaToColumn(0.30, nu) / nu;
    const double eye = alphaToColumn(0.34, nu) / nu;
    const double eyeV = bv.greville(19) + 0.1 * (bv.greville(20) - bv.greville(19));
    head.landmarks = {
        {landmark::kUpperLip, mid, bv.greville(kUpperLipRow)},
        {landmark::kLowerLip, mid, bv.greville(kLowerLipRow)},
        {landmark::kUpperLipInner, mid, bv.greville(kUpperInnerRow)},
        {landmark::kLowerLipInner, mid, bv.greville(kLowerInnerRow)},
        {landmark::kMouthCornerLeft, corner, bv.greville(kCavityRow)},
        {landmark::kMouthCornerRight, 1.0 - corner, bv.greville(kCavityRow)},
        {landmark::kChin, mid, bv.greville(kChinRow)},
        {landmark::kNoseTip, mid, bv.greville(kNoseRow)},
        {landmark::kEyeLeft, eye, eyeV},
        {landmark::kEyeRight, 1.0 - eye, eyeV},
    };
    return head;
}

}  // namespace articula
