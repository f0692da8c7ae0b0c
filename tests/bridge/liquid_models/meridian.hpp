#pragma once
// The independent reference the exact-solver tests share: the bridge's meridian integrated from
// its extremum by odeint (not the solver's quadrature), and the spherical caps the liquid does
// not fill. Lengths in units of the sphere radius R.

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace meridian {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// State along the meridian, by arc length s from the extremum: x, y, inclination alpha, and
// the volume pi * integral of y^2 |dx| swept so far. Eq. 2.1 (Mikami 1998) in arc length:
// d(alpha)/ds = 2 H + cos(alpha) / y.
using State = std::array<double, 4>;

// Integrates Eq. 2.1 from the extremum (x = 0, y = y_m, alpha = 0: a neck, or a barrel's bulge
// when y_target < y_m) until y reaches y_target, on the side dir = +1 (x > 0) or dir = -1 (the
// mirror image: the profile is symmetric about its extremum); returns the state there, its
// volume counted positive on either side. Dense-output Dormand-Prince to 1e-13, the end found
// by bisection on the interpolant.
inline State integrate_to_radius(double h, double y_m, double y_target, double dir) {
    namespace odeint = boost::numeric::odeint;
    const auto rhs = [h, dir](const State& u, State& du, double) {
        du[0] = dir * std::cos(u[2]);
        du[1] = std::sin(u[2]);
        du[2] = 2.0 * h + std::cos(u[2]) / u[1];
        du[3] = pi * u[1] * u[1] * std::cos(u[2]);
    };
    auto stepper = odeint::make_dense_output(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
    const double rise = y_target > y_m ? 1.0 : -1.0; // the sign of y - y_m along the way
    stepper.initialize(State{0.0, y_m, 0.0, 0.0}, 0.0, 1e-4 * y_m);
    while (true) {
        stepper.do_step(rhs);
        if (rise * (stepper.current_state()[1] - y_target) >= 0.0)
            break;
    }
    double a = stepper.previous_time(), b = stepper.current_time();
    State mid{};
    for (int i = 0; i < 100; ++i) {
        const double m = 0.5 * (a + b);
        stepper.calc_state(m, mid);
        (rise * (mid[1] - y_target) < 0.0 ? a : b) = m;
    }
    stepper.calc_state(0.5 * (a + b), mid);
    return mid;
}

// Volume of a unit sphere's cap of half-angle phi: the part of a sphere inside the bridge's
// bounding planes that the liquid does not fill.
inline double cap(double phi) {
    const double c = std::cos(phi);
    return pi * (1 - c) * (1 - c) * (2 + c) / 3.0;
}

} // namespace meridian
