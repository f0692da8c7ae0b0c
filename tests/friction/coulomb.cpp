// Coulomb slider (friction/coulomb.hpp): the limit mu F_n, stick-slip of a particle on an
// inclined wall against Newton's second law, and the history's behaviour under a rigid rotation
// of the pair (it turns with the pair, its length unchanged).

#include <cohesive/core/material.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

using namespace cohesive;

// `-s` prints the measured values to 15 digits (docs/validation.md quotes them).
[[maybe_unused]] static const bool full_precision =
    (Catch::StringMaker<double>::precision = 15, true);

namespace {
using Law = ContactLaw<LinearSpringDashpot, Coulomb>;
constexpr double g = 9.81;

struct InclineResult {
    double displacement; // along the slope, downhill (m)
    double acceleration; // downhill, from the late-time velocity change (m/s^2)
};

// A sphere resting on a wall tilted by `angle`, under gravity, integrated with velocity-Verlet.
// With rotation locked it is a sliding block; with it free, a ball that may roll.
InclineResult on_incline(double angle, double mu, bool rotation_free) {
    const double r = 1e-3, m = sphere_mass(r, 2500.0), k = 1e4;
    const Law law{LinearSpringDashpot{k, 0.3}, Coulomb{mu}};
    const Vec<2> n{-std::sin(angle), std::cos(angle)}; // into the particle side
    const Vec<2> down{-std::cos(angle), -std::sin(angle)};
    const Wall<2> wall{Vec<2>::Zero(), n};
    const Vec<2> gravity{0.0, -g};
    const double rest_overlap = m * g * std::cos(angle) / k;
    Body<2> b{(r - rest_overlap) * n, Vec<2>::Zero(), 0.0, r, m};
    // The spring starts loaded with the weight's downhill part (static equilibrium).
    Law::History<2> h{};
    std::get<1>(h.parts) = Coulomb::History<2>::with_force(-m * g * std::sin(angle) * down,
                                                           sphere_wall<2>(b, wall).normal);
    const double dt = law.stable_time_step(m, r, 0.0) / 10.0;
    const double inertia = sphere_inertia(r, m);
    auto f = law.interact(sphere_wall<2>(b, wall), h, 0.0);
    const double t_end = 0.05, t_mid = 0.025;
    double v_mid = 0.0;
    for (double t = 0.0; t < t_end; t += dt) {
        b.velocity += 0.5 * dt * (f.force / m + gravity);
        if (rotation_free)
            b.spin += 0.5 * dt * f.torque_i / inertia;
        b.position += dt * b.velocity;
        f = law.interact(sphere_wall<2>(b, wall), h, dt);
        b.velocity += 0.5 * dt * (f.force / m + gravity);
        if (rotation_free)
            b.spin += 0.5 * dt * f.torque_i / inertia;
        if (t < t_mid && t + dt >= t_mid)
            v_mid = b.velocity.dot(down);
    }
    return {(b.position - (r - rest_overlap) * n).dot(down),
            (b.velocity.dot(down) - v_mid) / (t_end - t_mid)};
}
} // namespace

TEST_CASE("friction: a block on an incline sticks below atan(mu), slides at g(sin a - mu cos a)") {
    const double mu = 0.4, critical = std::atan(mu);
    for (const double angle : {0.5 * critical, 0.95 * critical}) {
        CAPTURE(angle);
        const auto r = on_incline(angle, mu, false);
        // Starting in equilibrium it does not move at all (sliding would go ~1 mm).
        CHECK(std::abs(r.displacement) < 1e-12);
        CHECK(std::abs(r.acceleration) < 1e-3);
    }
    for (const double angle : {1.05 * critical, 1.5 * critical}) {
        CAPTURE(angle);
        const auto r = on_incline(angle, mu, false);
        const double expected = g * (std::sin(angle) - mu * std::cos(angle));
        CHECK(r.acceleration == Approx(expected).epsilon(0.01));
    }
}

TEST_CASE("friction: a free ball rolls at 5/7 g sin a, slides beyond tan a = 7/2 mu") {
    const double mu = 0.2;
    const double rolls = std::atan(3.5 * mu) * 0.7, slides = std::atan(3.5 * mu) * 1.3;
    CHECK(on_incline(rolls, mu, true).acceleration ==
          Approx(5.0 / 7.0 * g * std::sin(rolls)).epsilon(0.01));
    CHECK(on_incline(slides, mu, true).acceleration ==
          Approx(g * (std::sin(slides) - mu * std::cos(slides))).epsilon(0.01));
}

TEST_CASE("friction: the spring force grows k_t v dt per step up to mu F_n, then slides") {
    const double k = 1000.0, kt = 500.0, mu = 0.3, dt = 1e-6, overlap = 1e-4, v = 0.2;
    const Law law{LinearSpringDashpot{k, 1.0, kt}, Coulomb{mu}};
    Contact<3> c{};
    c.normal = Vec<3>{0, 0, 1};
    c.gap = -overlap;
    c.radius_i = c.radius_j = 1e-3;
    c.effective_radius = 0.5e-3;
    c.effective_mass = 1e-5;
    c.lever_i = c.lever_j = 1e-3 - overlap / 2;
    c.relative_velocity = Vec<3>{v, 0, 0};
    Law::History<3> h{};
    const double limit = mu * k * overlap;
    double slip_work = 0.0;
    bool slid = false;
    for (int step = 1; step <= 2000; ++step) {
        const auto f = law.interact(c, h, dt);
        const double expected = std::min(kt * v * dt * step, limit);
        CHECK(f.force.x() == Approx(-expected).epsilon(1e-9)); // e = 1: no dashpot
        CHECK(f.sliding == (kt * v * dt * step > limit));
        if (f.sliding) {
            slid = true;
            slip_work += f.dissipated_energy;
            CHECK(f.dissipated_energy == Approx(limit * v * dt).epsilon(1e-9));
        }
        // The torques are those of the tangential force at the levers.
        CHECK(f.torque_i.isApprox(
            moment(Vec<3>(c.lever_i * c.normal), f.force - f.force.dot(c.normal) * c.normal)));
    }
    CHECK(slid);
    CHECK(slip_work > 0.0);
    // No friction: no tangential force at all.
    const Law frictionless{LinearSpringDashpot{k, 1.0, kt}, Coulomb{0.0}};
    Law::History<3> h0{};
    CHECK(frictionless.interact(c, h0, dt).force.head<2>().norm() == 0.0);
}

TEST_CASE("friction: a rigid rotation of the pair turns the spring with it, its length kept") {
    const Law law{LinearSpringDashpot{1000.0, 0.8}, Coulomb{0.5}};
    const double r = 1e-3, m = 1e-5, overlap = 2e-5, dt = 1e-6;
    const Vec<3> axis = Vec<3>{0.3, -0.5, 0.8}.normalized();
    const double omega = 200.0; // rad/s: a quarter turn in 7854 steps
    Vec<3> xi{-(r - overlap / 2), 0.0, 0.0}, xj{r - overlap / 2, 0.0, 0.0};
    Law::History<3> h{};
    // Load the spring below the slip limit (0.01 N): one step of tangential motion.
    law.interact(sphere_sphere<3>(xi, xj, Vec<3>{0, 0.005, 0.002}, Vec<3>::Zero(), Vec<3>::Zero(),
                                  Vec<3>::Zero(), r, r, m, m),
                 h, 1e-3);
    const Vec<3> spring0 = std::get<1>(h.parts).spring;
    REQUIRE(spring0.norm() > 0.0);
    const Vec<3> w = omega * axis;
    double angle = 0.0;
    const int steps = static_cast<int>(std::numbers::pi / 2 / (omega * dt));
    for (int s = 0; s < steps; ++s) {
        const Eigen::Matrix3d q = Eigen::AngleAxisd(omega * dt, axis).toRotationMatrix();
        xi = q * xi;
        xj = q * xj;
        angle += omega * dt;
        // Rigid-body velocities: v = w x x, every sphere spins at w.
        const auto c =
            sphere_sphere<3>(xi, xj, Vec<3>(w.cross(xi)), Vec<3>(w.cross(xj)), w, w, r, r, m, m);
        CHECK(c.tangential_velocity().norm() < 1e-12);
        law.interact(c, h, dt);
    }
    const Vec<3> spring = std::get<1>(h.parts).spring;
    CHECK(spring.norm() == Approx(spring0.norm()).epsilon(1e-12));
    const Vec<3> turned = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * spring0;
    CHECK((spring - turned).norm() < 1e-3 * spring0.norm());
}

TEST_CASE("friction: in 2D the spring turns with the pair too, its force vector rotated") {
    const Law law{LinearSpringDashpot{1000.0, 0.8}, Coulomb{0.5}};
    const double r = 1e-3, m = 1e-5, overlap = 2e-5, dt = 1e-6, omega = 200.0;
    Vec<2> xi{-(r - overlap / 2), 0.0}, xj{r - overlap / 2, 0.0};
    Law::History<2> h{};
    law.interact(sphere_sphere<2>(xi, xj, Vec<2>{0, 0.005}, Vec<2>::Zero(), 0.0, 0.0, r, r, m, m),
                 h, 1e-3);
    const Vec<2> force0 = std::get<1>(h.parts).force(Vec<2>{1.0, 0.0});
    REQUIRE(force0.norm() > 0.0);
    const Eigen::Rotation2Dd step(omega * dt);
    const int steps = static_cast<int>(std::numbers::pi / 2 / (omega * dt)); // a quarter turn
    Vec<2> normal{1.0, 0.0};
    for (int s = 0; s < steps; ++s) {
        xi = step * xi;
        xj = step * xj;
        const auto c =
            sphere_sphere<2>(xi, xj, cross(omega, xi), cross(omega, xj), omega, omega, r, r, m, m);
        REQUIRE(c.tangential_velocity().norm() < 1e-12);
        law.interact(c, h, dt);
        normal = c.normal;
    }
    const Vec<2> turned = Eigen::Rotation2Dd(steps * omega * dt) * force0;
    CHECK((std::get<1>(h.parts).force(normal) - turned).norm() < 1e-12 * force0.norm());
    // j's history (mirrored) gives j the opposite force.
    CHECK(std::get<1>(h.mirrored().parts).force(-normal) == -std::get<1>(h.parts).force(normal));
}

TEST_CASE("friction: the degenerate cases give finite forces: a spring along the normal, no "
          "force and no limit, a bonded contact at rest") {
    // Coulomb clamps its tangent-plane and sliding scales instead of branching: 0/0 and x/0
    // must still give what the branches gave.
    const Coulomb friction{0.3};
    NormalResponse n{};
    n.tangential_stiffness = 500.0;
    const double dt = 1e-6;

    // 3D: a spring that lies along the new normal has nothing in the tangent plane: it is
    // dropped. (A 2D spring is a number along the tangent: it cannot lie along the normal.)
    Contact<3> c3{};
    c3.normal = Vec<3>{0.6, 0.8, 0.0};
    Coulomb::History<3> along{Vec<3>(2.0 * c3.normal)};
    c3.relative_velocity = Vec<3>{0.8, -0.6, 0.0}; // tangential
    auto r3 = friction.respond(c3, along, n, 10.0, false, dt);
    CHECK(r3.force.allFinite());
    CHECK(r3.force.isApprox(-500.0 * dt * c3.relative_velocity, 1e-12)); // the increment alone
    CHECK_FALSE(r3.sliding);

    Contact<2> c{};
    c.normal = Vec<2>{0.6, 0.8};
    // No spring, no motion, no normal force (limit 0): no force, not sliding, not NaN.
    Coulomb::History<2> rest{};
    c.relative_velocity = Vec<2>::Zero();
    auto r = friction.respond(c, rest, n, 0.0, false, dt);
    CHECK(r.force == Vec<2>::Zero());
    CHECK(rest.spring == 0.0);
    CHECK_FALSE(r.sliding);

    // Bonded (no limit) at rest and in motion: the spring is kept, whole.
    r = friction.respond(c, rest, n, 0.0, true, dt);
    CHECK(r.force == Vec<2>::Zero());
    c.relative_velocity = Vec<2>{0.8, -0.6};
    r = friction.respond(c, rest, n, 0.0, true, dt);
    CHECK(r.force.isApprox(-500.0 * dt * c.relative_velocity, 1e-12));
    CHECK_FALSE(r.sliding);

    // No normal force but tangential motion: it slides at once, with no force.
    Coulomb::History<2> pushed{};
    r = friction.respond(c, pushed, n, 0.0, false, dt);
    CHECK(r.sliding);
    CHECK(r.force == Vec<2>::Zero());
    CHECK(pushed.spring == 0.0);

    // A NaN velocity gives a NaN force, for the caller's finiteness check, not a silent 0.
    c.relative_velocity = Vec<2>{std::nan(""), 0.0};
    Coulomb::History<2> broken{};
    CHECK_FALSE(friction.respond(c, broken, n, 10.0, false, dt).force.allFinite());
}

TEST_CASE("friction: bad parameters throw invalid_parameter") {
    CHECK_THROWS_AS(Coulomb(-0.1), invalid_parameter);
    CHECK_THROWS_AS(Coulomb(std::nan("")), invalid_parameter);
    CHECK_THROWS_AS(Coulomb(std::numeric_limits<double>::infinity()), invalid_parameter);
    CHECK_NOTHROW(Coulomb(0.0));
    try {
        Coulomb(-0.1);
    } catch (const invalid_parameter& e) {
        CHECK(e.name() == "friction");
        CHECK(e.valid_range() == "finite and >= 0");
    }
}
