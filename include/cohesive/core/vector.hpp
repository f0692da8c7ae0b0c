#pragma once
// Vectors on Eigen for Dim = 2 and Dim = 3. In 2D (a one-particle-thick bed of spheres moving
// in a plane) the spin is a scalar: the angular velocity about the axis normal to the plane.

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

#include <type_traits>

namespace cohesive {

template <int Dim>
concept SpatialDimension = (Dim == 2 || Dim == 3);

template <int Dim>
requires SpatialDimension<Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

// Angular velocity and torque: a scalar in 2D, a vector in 3D.
template <int Dim>
requires SpatialDimension<Dim>
using Spin = std::conditional_t<Dim == 2, double, Eigen::Vector3d>;

template <int Dim>
Spin<Dim> zero_spin() {
    if constexpr (Dim == 2)
        return 0.0;
    else
        return Eigen::Vector3d::Zero();
}

// w x r: the velocity of a point at arm r on a body spinning at w.
inline Vec<2> cross(double w, const Vec<2>& r) {
    return Vec<2>{-w * r.y(), w * r.x()};
}
inline Vec<3> cross(const Vec<3>& w, const Vec<3>& r) {
    return w.cross(r);
}

// The tangent of a 2D contact of unit normal n: n turned a quarter turn counterclockwise, so
// that moment(n, t) = 1 and a spin w moves the contact point along t at w r.
inline Vec<2> in_plane_tangent(const Vec<2>& n) {
    return Vec<2>{-n.y(), n.x()};
}

// r x f: the torque of force f applied at arm r (a scalar in 2D).
inline double moment(const Vec<2>& r, const Vec<2>& f) {
    return r.x() * f.y() - r.y() * f.x();
}
inline Vec<3> moment(const Vec<3>& r, const Vec<3>& f) {
    return r.cross(f);
}

} // namespace cohesive
