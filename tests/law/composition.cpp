// ContactLaw composition: History holds exactly the parts' histories (empty parts take no
// bytes), swapping i and j gives the exact reaction with History::mirrored(), 2D and 3D agree
// in the plane, and the per-contact energy bookkeeping closes.

#include <cohesive/core/material.hpp>
#include <cohesive/elastic/hertz_mindlin.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>
#include <cohesive/law/impact.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <type_traits>

using namespace cohesive;

// `-s` prints the measured values to 15 digits (docs/validation.md quotes them).
[[maybe_unused]] static const bool full_precision =
    (Catch::StringMaker<double>::precision = 15, true);

namespace {
const ElasticMaterial glass{4.8e10, 0.20, 2500.0};
using Linear = ContactLaw<LinearSpringDashpot>;
using LinearFriction = ContactLaw<LinearSpringDashpot, Coulomb>;
using HertzFriction = ContactLaw<HertzMindlin, Coulomb>;
} // namespace

// Empty parts take no bytes: the history is exactly the parts' state.
static_assert(std::is_empty_v<Linear::History<3>>);
static_assert(sizeof(Linear::History<3>) == 1);
static_assert(sizeof(Linear::History<2>) == 1);
static_assert(sizeof(LinearFriction::History<3>) == sizeof(Vec<3>));
static_assert(sizeof(LinearFriction::History<2>) == sizeof(double)); // a 2D spring is a number
static_assert(sizeof(HertzFriction::History<3>) == sizeof(double) + sizeof(Vec<3>));
static_assert(sizeof(ContactLaw<HertzMindlin>::History<3>) == sizeof(double));
static_assert(!LinearFriction::has_cohesion && LinearFriction::has_tangential);
static_assert(!Linear::has_tangential);

TEST_CASE("law: a dry law reaches no further than contact") {
    const LinearFriction law{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3}};
    CHECK(law.reach(1e-3, 2e-3) == 0.0);
}

TEST_CASE("law: swapping i and j gives the exact reaction, history included") {
    const HertzFriction law{HertzMindlin{glass, glass, 0.7}, Coulomb{0.2}};
    const double ri = 1e-3, rj = 1.4e-3, mi = 1e-5, mj = 2.7e-5, dt = 2e-8;
    Vec<3> xi{0.0, 0.0, 0.0}, xj{2.39e-3, 0.1e-3, -0.05e-3};
    Vec<3> vi{0.3, 0.5, -0.2}, vj{-0.4, 0.1, 0.3};
    const Vec<3> wi{100.0, -300.0, 500.0}, wj{-200.0, 50.0, 80.0};
    HertzFriction::History<3> h{}, hs{};
    bool slid = false, stuck = false;
    for (int step = 0; step < 400; ++step) {
        const auto c = sphere_sphere<3>(xi, xj, vi, vj, wi, wj, ri, rj, mi, mj);
        const auto cs = sphere_sphere<3>(xj, xi, vj, vi, wj, wi, rj, ri, mj, mi);
        REQUIRE(c.touching());
        const auto f = law.interact(c, h, dt);
        const auto fs = law.interact(cs, hs, dt);
        CHECK(fs.force == -f.force);
        CHECK(fs.torque_i == f.torque_j);
        CHECK(fs.torque_j == f.torque_i);
        CHECK(fs.normal_force == f.normal_force);
        CHECK(fs.dissipated_energy == f.dissipated_energy);
        CHECK(std::get<1>(hs.parts).spring == -std::get<1>(h.parts).spring);
        // What j would store is what mirrored() gives.
        CHECK(std::get<1>(h.mirrored().parts).spring == std::get<1>(hs.parts).spring);
        CHECK(std::get<0>(h.mirrored().parts).tangential_stiffness ==
              std::get<0>(hs.parts).tangential_stiffness);
        (f.sliding ? slid : stuck) = true;
        // Move on a little (no dynamics needed: kinematics only).
        xi += dt * vi;
        xj += dt * vj;
        vi.y() -= 2e-3;
    }
    CHECK(slid);
    CHECK(stuck);
}

TEST_CASE("law: 2D and 3D give the same in-plane collision") {
    const HertzFriction hz{HertzMindlin{glass, glass, 0.8}, Coulomb{0.3}};
    const LinearFriction lin{LinearSpringDashpot{800.0, 0.8}, Coulomb{0.3}};
    const ImpactSphere a = ImpactSphere::from_density(1e-3, 2500.0);
    const ImpactSphere b = ImpactSphere::from_density(0.6e-3, 2500.0);
    for (const double angle : {0.0, 0.3, 0.9, 1.4}) {
        CAPTURE(angle);
        const auto compare = [](const ImpactOutcome<2>& o2, const ImpactOutcome<3>& o3) {
            CHECK(o2.restitution == Approx(o3.restitution).epsilon(1e-12));
            CHECK(o2.tangential_velocity_after ==
                  Approx(o3.tangential_velocity_after).epsilon(1e-12).margin(1e-15));
            CHECK(o2.spin_i_after == Approx(o3.spin_i_after.z()).epsilon(1e-12).margin(1e-12));
            CHECK(o2.spin_j_after == Approx(o3.spin_j_after.z()).epsilon(1e-12).margin(1e-12));
            CHECK(o2.contact_duration == Approx(o3.contact_duration).epsilon(1e-12));
            CHECK(o2.max_force == Approx(o3.max_force).epsilon(1e-12));
            CHECK(o3.final_i.velocity.z() == 0.0);
        };
        compare(simulate_impact<2>(hz, a, b, Approach<2>{1.0, angle, 200.0, -50.0}),
                simulate_impact<3>(
                    hz, a, b, Approach<3>{1.0, angle, Vec<3>{0, 0, 200.0}, Vec<3>{0, 0, -50.0}}));
        compare(simulate_wall_impact<2>(lin, a, Approach<2>{1.0, angle, -300.0}),
                simulate_wall_impact<3>(lin, a, Approach<3>{1.0, angle, Vec<3>{0, 0, -300.0}}));
    }
}

TEST_CASE("law: no oblique impact at 0..89 degrees leaves the pair with more energy") {
    const ImpactSphere a = ImpactSphere::from_density(1e-3, 2500.0);
    const ImpactSphere b = ImpactSphere::from_density(0.7e-3, 2500.0);
    int impacts = 0;
    double worst_gain = -1.0;
    for (const double e : {0.5, 0.9, 1.0}) {
        for (const double mu : {0.1, 0.5}) {
            const HertzFriction hz{HertzMindlin{glass, glass, e}, Coulomb{mu}};
            const LinearFriction lin{LinearSpringDashpot{800.0, e}, Coulomb{mu}};
            for (int degrees = 0; degrees <= 89; ++degrees) {
                const double angle = degrees * std::numbers::pi / 180.0;
                const Approach<3> approach{1.0, angle};
                for (const auto& o : {simulate_impact<3>(hz, a, b, approach),
                                      simulate_impact<3>(lin, a, b, approach),
                                      simulate_wall_impact<3>(hz, a, approach),
                                      simulate_wall_impact<3>(lin, a, approach)}) {
                    const double gain = o.kinetic_energy_after / o.kinetic_energy_before - 1.0;
                    worst_gain = std::max(worst_gain, gain);
                    ++impacts;
                }
            }
        }
    }
    // The undamped normal impact conserves energy to ~1e-7 (velocity-Verlet): no more.
    CHECK(worst_gain < 1e-6);
    CHECK(impacts == 3 * 2 * 90 * 4);
}

TEST_CASE("law: the kinetic energy lost equals the dissipated plus the stored energy") {
    const ElasticMaterial alumina{3.8e11, 0.23, 4000.0};
    const ImpactSphere s = ImpactSphere::from_density(2.5e-3, 4000.0);
    const HertzFriction hz{HertzMindlin{alumina, rigid_wall, 0.5}, Coulomb{0.3}};
    const LinearFriction lin{LinearSpringDashpot{1e5, 0.5}, Coulomb{0.3}};
    // Oblique, spinning, damped: sticks, then slides.
    const Approach<3> approach{3.9, 0.3, Vec<3>{0.0, 0.0, 100.0}};
    const auto residual = [](const ImpactOutcome<3>& o) {
        const double lost = o.kinetic_energy_before - o.kinetic_energy_after;
        return std::abs(lost - o.dissipated_energy - o.stored_energy_after) / lost;
    };
    ImpactOptions<3> coarse, fine;
    coarse.steps_per_contact = 2000.0;
    fine.steps_per_contact = 8000.0;
    for (const double r_coarse : {residual(simulate_wall_impact<3>(hz, s, approach, coarse)),
                                  residual(simulate_wall_impact<3>(lin, s, approach, coarse))}) {
        CHECK(r_coarse < 1e-3);
    }
    // The residual is the integrator's (first order in dt: the dashpots see half-step
    // velocities), not a leak in the model: it falls 4x with 4x smaller steps.
    const double hz_coarse = residual(simulate_wall_impact<3>(hz, s, approach, coarse));
    const double hz_fine = residual(simulate_wall_impact<3>(hz, s, approach, fine));
    CHECK(hz_fine < 0.3 * hz_coarse);
    const double lin_coarse = residual(simulate_wall_impact<3>(lin, s, approach, coarse));
    const double lin_fine = residual(simulate_wall_impact<3>(lin, s, approach, fine));
    CHECK(lin_fine < 0.3 * lin_coarse);
}

TEST_CASE("law: interact() splits the force into elastic and dissipative parts") {
    const HertzFriction law{HertzMindlin{glass, glass, 0.6}, Coulomb{0.3}};
    const auto c =
        sphere_sphere<3>(Vec<3>::Zero(), Vec<3>{1.998e-3, 0, 0}, Vec<3>{0.5, 0.01, 0},
                         Vec<3>::Zero(), Vec<3>::Zero(), Vec<3>::Zero(), 1e-3, 1e-3, 1e-5, 1e-5);
    HertzFriction::History<3> h{};
    const auto f = law.interact(c, h, 1e-8);
    CHECK(f.touching);
    CHECK((f.elastic_force + f.dissipative_force - f.force).norm() <= 1e-15 * f.force.norm());
    // Elastic along -n is the Hertz force 4/3 E* sqrt(R*) delta^(3/2).
    const double e_star = effective_youngs_modulus(glass, glass);
    CHECK(-f.elastic_force.x() ==
          Approx(4.0 / 3.0 * e_star * std::sqrt(0.5e-3) * std::pow(2e-6, 1.5)).epsilon(1e-9));
    CHECK(-f.dissipative_force.x() > 0.0); // approaching: the dashpot resists
    CHECK(f.normal_force == Approx(-f.force.x()));
    CHECK(f.stored_energy > 0.0);
    CHECK(f.dissipated_energy > 0.0);
    // Apart: nothing, and the history is cleared.
    const auto apart =
        sphere_sphere<3>(Vec<3>::Zero(), Vec<3>{2.1e-3, 0, 0}, Vec<3>::Zero(), Vec<3>::Zero(),
                         Vec<3>::Zero(), Vec<3>::Zero(), 1e-3, 1e-3, 1e-5, 1e-5);
    const auto g = law.interact(apart, h, 1e-8);
    CHECK_FALSE(g.touching);
    CHECK(g.force.isZero(0.0));
    CHECK(std::get<1>(h.parts).spring.isZero(0.0));
    CHECK(std::get<0>(h.parts).tangential_stiffness == 0.0);
}
