#pragma once
// Contact geometry and kinematics for sphere-sphere and sphere-wall pairs: the one input every
// contact law reads.
//
// Conventions (they make i <-> j swaps exact and conserve angular momentum):
//  - normal points from i towards j (towards the wall for a sphere-wall contact);
//  - gap is the surface separation, negative when the surfaces overlap;
//  - the contact point lies at lever_i = ri + gap/2 from i's centre along the normal and at
//    lever_j = rj + gap/2 from j's centre against it, so lever_i + lever_j equals the centre
//    distance and the torques of a tangential force conserve total angular momentum; for a
//    wall the point lies on the wall plane (lever_i = ri + gap);
//  - relative_velocity is the velocity of i's material at the contact point minus j's, so
//    its normal component is positive while the surfaces approach.

#include <cohesive/core/inline.hpp>
#include <cohesive/core/vector.hpp>

#include <cmath>
#include <limits>

namespace cohesive {

template <int Dim>
struct Contact {
    Vec<Dim> normal;            // unit vector from i towards j (or the wall)
    double gap;                 // surface separation (m); negative = overlap
    double radius_i;            // (m)
    double radius_j;            // (m); +infinity for a wall
    double effective_radius;    // R* = ri rj / (ri + rj); ri for a wall (m)
    double effective_mass;      // m* = mi mj / (mi + mj); mi for a wall (kg)
    double lever_i;             // centre of i to the contact point (m)
    double lever_j;             // centre of j to the contact point (m); 0 for a wall
    Vec<Dim> relative_velocity; // contact-point velocity of i minus that of j (m/s)
    bool wall;                  // j is a wall
    // Spin of the contact frame about the normal, (wi + wj) / 2 . normal (rad/s): it twists the
    // tangent plane, which a tangential history follows. 0 in 2D (spins are normal to the
    // plane) and for a wall.
    double twist_rate = 0.0;

    double overlap() const { return -gap; }
    bool touching() const { return gap < 0.0; }
    // Approach speed along the normal (m/s): > 0 while the surfaces close in.
    double normal_velocity() const { return relative_velocity.dot(normal); }
    Vec<Dim> tangential_velocity() const { return relative_velocity - normal_velocity() * normal; }
};

// A rigid plane: particles live on the side its unit normal points to.
template <int Dim>
struct Wall {
    Vec<Dim> point;                       // any point of the plane (m)
    Vec<Dim> normal;                      // unit, pointing into the particles' side
    Vec<Dim> velocity = Vec<Dim>::Zero(); // the wall's rigid translation (m/s)
};

// The state of one sphere that a contact needs.
template <int Dim>
struct Body {
    Vec<Dim> position; // (m)
    Vec<Dim> velocity; // (m/s)
    Spin<Dim> spin;    // angular velocity (rad/s)
    double radius;     // (m)
    double mass;       // (kg)
};

inline double effective_radius(double ri, double rj) {
    return ri * rj / (ri + rj);
}
inline double effective_mass(double mi, double mj) {
    return mi * mj / (mi + mj);
}

// Sphere-sphere contact from the flat state of both spheres (the form a structure-of-arrays
// code calls without copying). Coincident centres have no normal: the caller must not ask.
template <int Dim>
COHESIVE_HOT_INLINE Contact<Dim> sphere_sphere(const Vec<Dim>& xi, const Vec<Dim>& xj,
                                               const Vec<Dim>& vi, const Vec<Dim>& vj,
                                               const Spin<Dim>& wi, const Spin<Dim>& wj, double ri,
                                               double rj, double mi, double mj) {
    const Vec<Dim> d = xj - xi;
    const double distance = d.norm();
    Contact<Dim> c;
    c.normal = d * (1.0 / distance); // one division, not Dim
    c.gap = distance - ri - rj;
    c.radius_i = ri;
    c.radius_j = rj;
    c.effective_radius = effective_radius(ri, rj);
    c.effective_mass = effective_mass(mi, mj);
    c.lever_i = ri + 0.5 * c.gap;
    c.lever_j = rj + 0.5 * c.gap;
    const Vec<Dim> vci = vi + cross(wi, Vec<Dim>(c.lever_i * c.normal));
    const Vec<Dim> vcj = vj - cross(wj, Vec<Dim>(c.lever_j * c.normal));
    c.relative_velocity = vci - vcj;
    c.wall = false;
    if constexpr (Dim == 3)
        c.twist_rate = 0.5 * (wi + wj).dot(c.normal);
    return c;
}

template <int Dim>
Contact<Dim> sphere_sphere(const Body<Dim>& i, const Body<Dim>& j) {
    return sphere_sphere<Dim>(i.position, j.position, i.velocity, j.velocity, i.spin, j.spin,
                              i.radius, j.radius, i.mass, j.mass);
}

// Sphere-wall contact: the wall is j, rigid and of infinite mass and radius.
template <int Dim>
COHESIVE_HOT_INLINE Contact<Dim> sphere_wall(const Vec<Dim>& xi, const Vec<Dim>& vi,
                                             const Spin<Dim>& wi, double ri, double mi,
                                             const Wall<Dim>& wall) {
    const double height = (xi - wall.point).dot(wall.normal); // centre above the plane
    Contact<Dim> c;
    c.normal = -wall.normal;
    c.gap = height - ri;
    c.radius_i = ri;
    c.radius_j = std::numeric_limits<double>::infinity();
    c.effective_radius = ri;
    c.effective_mass = mi;
    c.lever_i = height;
    c.lever_j = 0.0;
    const Vec<Dim> vci = vi + cross(wi, Vec<Dim>(c.lever_i * c.normal));
    c.relative_velocity = vci - wall.velocity;
    c.wall = true;
    return c;
}

template <int Dim>
Contact<Dim> sphere_wall(const Body<Dim>& i, const Wall<Dim>& wall) {
    return sphere_wall<Dim>(i.position, i.velocity, i.spin, i.radius, i.mass, wall);
}

} // namespace cohesive
