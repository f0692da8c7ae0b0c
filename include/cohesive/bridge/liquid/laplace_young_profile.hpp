#pragma once
// One axisymmetric liquid-bridge profile of constant mean curvature (a Delaunay meridian) measured
// from an extremum of its radius, y_e: a neck (minimum) or a bulge (maximum, a barrel-shaped
// bridge), in the thesis' dimensionless variables (lengths / R, Mikami 1998, 2.2.1). The first
// integral Eq. 2.2, y cos(alpha) + H^ y^2 = C (alpha the inclination of the profile, Eq. 2.2 with
// y' = tan alpha; C = y_e + H^ y_e^2 at the extremum), has a closed form in the arc length sigma
// measured from the extremum:
//   y(sigma)^2 = y_e^2 + (1 + 2 H^ y_e) S(sigma)^2,   S(sigma) = sin(|H^| sigma) / |H^|,
//   dx/dsigma = cos(alpha) = (C - H^ y^2) / y
// (u = y^2 obeys u'' + 4 H^2 u = 2 + 4 H^ C, which follows from Eq. 2.1 in arc length,
// alpha' = 2 H^ + cos(alpha) / y; H^ -> 0 gives the catenoid y = C cosh(x / C)). At a neck
// 1 + 2 H^ y_e > 0 and y rises; at a bulge H^ < -1 / (2 y_e) and y falls (an unduloid while C > 0,
// a nodoid once C < 0: the same formula). The axial length and the volume (Eq. 2.6) are
// one-dimensional integrals of smooth functions of sigma, evaluated with adaptive Gauss-Kronrod
// quadrature to near machine precision.
//
// The profile is fixed by a contact point on a unit sphere (radius y_c = sin phi, phi the filling
// angle) where alpha = pi/2 - phi - theta (the boundary condition behind Eq. 2.3), and by
// delta = y_c - y_e: delta > 0 a neck, delta < 0 a bulge. Working with delta and
// 1 - sin(phi + theta) avoids the cancellation that (phi, y_e) suffer near the cylinder
// (phi + theta = pi/2, y_e = y_c). From a neck, for phi + theta <= pi/2 the contact lies on the
// rising side; beyond, on the falling side past the bulge of an unduloid (H^ < 0). From a bulge
// the contact lies on the falling side before the next neck, which needs phi + theta >= pi/2.

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace cohesive::laplace_young {

// Two integrals over [a, b] of one integrand f(x) -> {f0, f1} (the profile's length and volume
// share every evaluation of y and the slope), by Boost's adaptive Gauss-Kronrod
// (gauss_kronrod<double, Points>::integrate with max_depth 10) applied to each component: the
// same panels, the same stopping rule (|Kronrod - Gauss| against tolerance times the estimate),
// the same sums in the same order, so bit for bit the two separate calls' results at half the
// evaluations. Non-finite bounds go to Boost itself (which raises its domain error on NaN).
template <unsigned Points, class F>
std::array<double, 2> integrate_pair(F f, double a, double b, double tolerance) {
    using Kronrod = boost::math::quadrature::gauss_kronrod<double, Points>;
    using Gauss = boost::math::quadrature::gauss<double, (Points - 1) / 2>;
    using Pair = std::array<double, 2>;
    constexpr unsigned max_depth = 10;
    if (!std::isfinite(a) || !std::isfinite(b))
        return {Kronrod::integrate([&](double x) { return f(x)[0]; }, a, b, max_depth, tolerance),
                Kronrod::integrate([&](double x) { return f(x)[1]; }, a, b, max_depth, tolerance)};
    if (a == b)
        return {0.0, 0.0};
    // One Gauss-Kronrod panel on [mean - scale, mean + scale] in x in [-1, 1] (Boost's
    // integrate_non_adaptive_m1_1): the Kronrod sum and the error estimate of each component.
    const auto panel = [&](double mean, double scale, Pair& error) {
        const auto& x = Kronrod::abscissa();
        const auto& wk = Kronrod::weights();
        const auto& wg = Gauss::weights();
        const bool odd = ((Points - 1) / 2) & 1;
        const unsigned gauss_start = odd ? 2 : 1, kronrod_start = odd ? 1 : 2;
        Pair kronrod{}, gauss{0.0, 0.0};
        const Pair f0 = f(scale * 0.0 + mean);
        for (int c = 0; c < 2; ++c) {
            kronrod[c] = f0[c] * wk[0];
            if (odd)
                gauss[c] += f0[c] * wg[0];
        }
        for (unsigned i = gauss_start; i < x.size(); i += 2) {
            const Pair fp = f(scale * x[i] + mean), fm = f(scale * -x[i] + mean);
            for (int c = 0; c < 2; ++c) {
                kronrod[c] += (fp[c] + fm[c]) * wk[i];
                gauss[c] += (fp[c] + fm[c]) * wg[i / 2];
            }
        }
        for (unsigned i = kronrod_start; i < x.size(); i += 2) {
            const Pair fp = f(scale * x[i] + mean), fm = f(scale * -x[i] + mean);
            for (int c = 0; c < 2; ++c)
                kronrod[c] += (fp[c] + fm[c]) * wk[i];
        }
        for (int c = 0; c < 2; ++c)
            error[c] =
                std::max(std::abs(kronrod[c] - gauss[c]),
                         std::abs(kronrod[c] * std::numeric_limits<double>::epsilon() * 2.0));
        return kronrod;
    };
    // Boost's recursive_adaptive_integrate, per component: a component whose panel passes stops
    // there, while the other may still split.
    const auto recurse = [&](const auto& self, double lo, double hi, unsigned levels, Pair abs_tol,
                             std::array<bool, 2> active) -> Pair {
        const double mean = (hi + lo) / 2, scale = (hi - lo) / 2;
        Pair error{};
        const Pair r = panel(mean, scale, error);
        Pair estimate{}, child_tol{};
        std::array<bool, 2> split{};
        for (int c = 0; c < 2; ++c) {
            estimate[c] = scale * r[c];
            const double tol1 = std::abs(estimate[c] * tolerance);
            if (abs_tol[c] == 0)
                abs_tol[c] = tol1;
            split[c] = active[c] && levels && tol1 < error[c] && abs_tol[c] < error[c];
            child_tol[c] = abs_tol[c] / 2;
        }
        if (split[0] || split[1]) {
            const double mid = (lo + hi) / 2;
            const Pair left = self(self, lo, mid, levels - 1, child_tol, split);
            const Pair right = self(self, mid, hi, levels - 1, child_tol, split);
            for (int c = 0; c < 2; ++c)
                if (split[c]) {
                    estimate[c] = left[c];
                    estimate[c] += right[c];
                }
        }
        return estimate;
    };
    if (b < a) {
        const Pair r = recurse(recurse, b, a, max_depth, {0.0, 0.0}, {true, true});
        return {-r[0], -r[1]};
    }
    return recurse(recurse, a, b, max_depth, {0.0, 0.0}, {true, true});
}

// 1 - sin(x), without cancellation near x = pi/2.
inline double one_minus_sin(double x) {
    const double s = std::sin(0.5 * (0.5 * std::numbers::pi - x));
    return 2.0 * s * s;
}

// 1 - cos(x), without cancellation near x = 0.
inline double one_minus_cos(double x) {
    const double s = std::sin(0.5 * x);
    return 2.0 * s * s;
}

// Volume of the spherical cap of filling angle phi on a unit sphere: pi (1-cos)^2 (2+cos) / 3.
inline double cap_volume(double phi) {
    const double a = one_minus_cos(phi);
    return std::numbers::pi * a * a * (3.0 - a) / 3.0;
}

// Axial length and volume (pi * integral of y^2 dx) of a piece of profile.
struct ProfileIntegrals {
    double length, volume;
};

class NeckProfile {
public:
    // Through the contact point of radius y_c at inclination pi/2 - contact (contact = phi +
    // theta), from an extremum of radius y_c - delta (delta > 0: a neck, delta < 0: a bulge).
    // valid() is false when no such profile exists (from a neck, contact > pi/2 needs an
    // unduloid; from a bulge, the contact must lie on the falling side: contact >= pi/2).
    NeckProfile(double y_c, double contact, double delta) : y_m_(y_c - delta) {
        const double contact_sin = std::sin(contact);
        const double contact_one_minus_sin = one_minus_sin(contact);
        const double sum = y_c + y_m_;
        // y_e^2 + y_c^2 - 2 y_e y_c sin(phi + theta) = (1 + 2 H y_e)(y_c^2 - y_e^2) >= 0.
        const double p = delta * delta + 2.0 * y_m_ * y_c * contact_one_minus_sin;
        h_ = (y_c * contact_one_minus_sin - delta) / (delta * sum); // from C at y_e = C at contact
        c_ = y_c * contact_sin + h_ * y_c * y_c;                    // Eq. 2.3
        root_d_ = p / (delta * sum);                                // 1 + 2 H y_e
        contact_arc_ = arc_of_s(std::abs(delta) * sum / std::sqrt(p));
        if (delta < 0.0)
            valid_ = contact >= 0.5 * std::numbers::pi;
        else if (contact > 0.5 * std::numbers::pi) {
            valid_ = h_ < 0.0;
            if (valid_)
                contact_arc_ = std::numbers::pi / -h_ - contact_arc_; // past the bulge
        }
    }

    bool valid() const { return valid_; }

    double mean_curvature() const { return h_; } // H^ (> 0: liquid pressure below ambient)
    double first_integral() const { return c_; } // C of Eq. 2.2; F^ = 2 C (Eq. 2.7)
    double neck_radius() const { return y_m_; }  // y_e: the neck's or the bulge's radius
    bool bulge() const { return root_d_ < 0.0; }
    // Arc length from the extremum to the contact point.
    double contact_arc() const { return contact_arc_; }

    // Whether the profile reaches radius y between its extremum and the next one (or, at H^ > 0,
    // vertical tangent), and the arc length from the extremum to that point.
    bool reaches(double y) const {
        const double s2 = (y * y - y_m_ * y_m_) / root_d_;
        return s2 >= -1e-15 * y * y && std::abs(h_) * std::sqrt(s2) <= 1.0;
    }
    double arc_to(double y) const {
        return arc_of_s(std::sqrt(std::max(0.0, (y * y - y_m_ * y_m_) / root_d_)));
    }

    double radius(double sigma) const {
        const double s = sine_arc(sigma);
        return std::sqrt(y_m_ * y_m_ + root_d_ * s * s);
    }

    // Axial length and pi * integral of y^2 dx between arc lengths a < b, by adaptive
    // Gauss-Kronrod quadrature with Points nodes. tolerance bounds the error estimate
    // |Gauss - Kronrod| relative to the integral; that estimate is the Gauss rule's error, so
    // the Kronrod value returned is far more accurate (self-convergence: docs/bridge-models.md).
    using Integrals = ProfileIntegrals;
    template <unsigned Points = 31>
    Integrals integrate(double a, double b, double tolerance) const {
        const auto in = integrate_pair<Points>(
            [this](double s) {
                double y = 0.0;
                const double w = width(s, y);
                return std::array<double, 2>{w / y, w * y};
            },
            a, b, tolerance);
        return {in[0], std::numbers::pi * in[1]};
    }

private:
    // y cos(alpha) = C - H^ y^2 = y_m - H^ (y^2 - y_m^2) at arc length sigma, written so that
    // large C and H^ y^2 (a short bridge of strong curvature) do not cancel; sets y.
    double width(double sigma, double& y) const {
        const double s = sine_arc(sigma);
        const double rise = root_d_ * s * s; // y^2 - y_m^2
        y = std::sqrt(y_m_ * y_m_ + rise);
        return y_m_ - h_ * rise;
    }

    // S(sigma) = sin(|H| sigma) / |H| and its inverse, continuous through H = 0.
    double sine_arc(double sigma) const {
        const double u = std::abs(h_) * sigma;
        return std::abs(u) < 1e-8 ? sigma : std::sin(u) / std::abs(h_);
    }
    double arc_of_s(double s) const {
        const double u = std::abs(h_) * s;
        return u < 1e-8 ? s : std::asin(std::min(u, 1.0)) / std::abs(h_);
    }

    double y_m_ = 0.0;
    double h_ = 0.0, c_ = 0.0, root_d_ = 0.0, contact_arc_ = 0.0;
    bool valid_ = true;
};

// The same meridians charted by the tangent angle psi between the profile and the axis
// (sin(psi) = cos(alpha), psi = pi/2 at an extremum): the first integral Eq. 2.2,
// y sin(psi) + H^ y^2 = C, gives the radius in closed form on the branch continuous with the
// catenoid's y = C / sin(psi) at H^ = 0,
//   y(psi) = 2 C / (sin(psi) + D),   D = sqrt(sin(psi)^2 + 4 H^ C) = sin(psi) + 2 H^ y,
// and, differentiating it, dy/dpsi = -y cos(psi) / D, dx/dpsi = -y sin(psi) / D (x grows as psi
// falls). Neither needs an extremum of the radius in the range: a neck (psi = pi/2) inside it is
// an ordinary point, and a piece of profile whose waist lies outside (a monotone meridian) is
// charted as well. The chart ends where D = 0, the steepest point of a profile of negative
// curvature, past which psi turns back (those points need NeckProfile's arc length).
class TangentAngleProfile {
public:
    TangentAngleProfile(double first_integral, double mean_curvature)
        : c_(first_integral), h_(mean_curvature) {}

    double mean_curvature() const { return h_; }
    double first_integral() const { return c_; }

    // Whether the branch is a profile for psi in [a, b] inside (0, pi): C > 0 and D > 0 there
    // (sin^2 is least at an end of the range).
    bool covers(double a, double b) const {
        const double m = std::min(std::sin(a), std::sin(b));
        return c_ > 0.0 && m > 0.0 && a < b && b < std::numbers::pi && m * m + 4.0 * h_ * c_ > 0.0;
    }

    double radius(double psi) const {
        const double s = std::sin(psi);
        return 2.0 * c_ / (s + root(s));
    }

    // Axial length and volume between psi = a < b (adaptive Gauss-Kronrod, as NeckProfile).
    template <unsigned Points = 31>
    ProfileIntegrals integrate(double a, double b, double tolerance) const {
        const auto in = integrate_pair<Points>(
            [this](double psi) {
                const double s = std::sin(psi), d = root(s);
                const double y = 2.0 * c_ / (s + d), w = y * s / d; // w = -dx/dpsi
                return std::array<double, 2>{w, w * y * y};
            },
            a, b, tolerance);
        return {in[0], std::numbers::pi * in[1]};
    }

private:
    double root(double s) const { return std::sqrt(s * s + 4.0 * h_ * c_); }

    double c_, h_;
};

} // namespace cohesive::laplace_young
