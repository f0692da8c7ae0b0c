// The van der Waals part against Hamaker's (1937) exact energy of two spheres,
//   U(d) = -A/6 [2 R1 R2 / (d^2 - (R1 + R2)^2) + 2 R1 R2 / (d^2 - (R1 - R2)^2)
//                + ln((d^2 - (R1 + R2)^2) / (d^2 - (R1 - R2)^2))],
// differentiated here: Derjaguin's A R* / (6 D^2) is its limit for D << R*, approached at first
// order in D / R*. In contact it pulls with DMT's 2 pi W R*, W = A / (12 pi D_0^2).

#include "powder.hpp"

#include <cohesive/adhesion/dmt_adhesion.hpp>
#include <cohesive/adhesion/van_der_waals.hpp>
#include <cohesive/elastic/hertz_mindlin.hpp>
#include <cohesive/law/contact_law.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;

namespace {

constexpr double hamaker = 6.5e-20; // silica in air (J)
const VanDerWaals vdw{{.hamaker_constant = hamaker, .cutoff_distance = 20e-9}};

// dU/dd of Hamaker's two-sphere energy at centre distance d (> 0 pulls).
double hamaker_pull(double r1, double r2, double d) {
    const double s = d * d, p = (r1 + r2) * (r1 + r2), q = (r1 - r2) * (r1 - r2);
    const double k = 2.0 * r1 * r2;
    return -hamaker / 6.0 * 2.0 * d *
           (-k / ((s - p) * (s - p)) - k / ((s - q) * (s - q)) + 1.0 / (s - p) - 1.0 / (s - q));
}

// |Derjaguin / Hamaker - 1| at gap D between spheres of 5 um and 8 um (a cut-off beyond).
double derjaguin_error(double gap) {
    const VanDerWaals far{{.hamaker_constant = hamaker, .cutoff_distance = 1.0}};
    const double r1 = 5e-6, r2 = 8e-6;
    const double d = r1 + r2 + gap;
    return std::abs(far.pull(effective_radius(r1, r2), gap) / hamaker_pull(r1, r2, d) - 1.0);
}

} // namespace

TEST_CASE("adhesion: the van der Waals pull is Hamaker's sphere-sphere force for small gaps") {
    const double r_star = effective_radius(5e-6, 8e-6);
    // The limit: a wrong prefactor or radius would be off by O(1).
    CHECK(derjaguin_error(1e-4 * r_star) < 1e-3);
    // First order in D / R*: a tenth of the gap, a tenth of the error.
    for (const double gap_hat : {1e-2, 1e-3}) {
        INFO("D / R* = " << gap_hat);
        const double coarse = derjaguin_error(gap_hat * r_star);
        const double fine = derjaguin_error(0.1 * gap_hat * r_star);
        CHECK(fine == Approx(0.1 * coarse).epsilon(0.05));
    }
}

TEST_CASE("adhesion: van der Waals acts up to its cut-off, and in contact as DMT") {
    CHECK(vdw.reach(powder::radius, powder::radius) == 20e-9);
    CHECK(vdw.pull(powder::r_star, 20e-9) == 0.0);
    CHECK(vdw.pull(powder::r_star, 19.99e-9) > 0.0);
    // Below D_0 the pull is A R* / (6 D_0^2) = 2 pi W R* with W = A / (12 pi D_0^2).
    const double d_0 = vdw.minimum_separation();
    const double w = hamaker / (12.0 * std::numbers::pi * d_0 * d_0);
    const HertzMindlin hertz = powder::elastic_hertz();
    const ContactLaw<HertzMindlin, VanDerWaals> with_vdw{hertz, vdw};
    const ContactLaw<HertzMindlin, DmtAdhesion> dmt{hertz, DmtAdhesion{w}};
    for (const double delta : {-0.5 * d_0, 0.0, 1e-10, 1e-9}) {
        INFO("overlap " << delta << " m");
        decltype(with_vdw)::History<3> h_vdw;
        decltype(dmt)::History<3> h_dmt;
        const double f = with_vdw.interact(powder::contact_at(delta), h_vdw, 0.0).normal_force;
        const double expected =
            delta > 0.0 ? dmt.interact(powder::contact_at(delta), h_dmt, 0.0).normal_force
                        : -dmt.part<DmtAdhesion>().pull_off_force(powder::r_star);
        CHECK(f == Approx(expected).epsilon(1e-12));
    }
}

TEST_CASE("adhesion: van der Waals rejects a cut-off inside the minimum separation or infinite") {
    CHECK_THROWS_AS(VanDerWaals({.hamaker_constant = hamaker, .cutoff_distance = 1e-10}),
                    invalid_parameter);
    // An infinite cut-off would be an infinite reach: neighbor lists of the whole box.
    CHECK_THROWS_WITH(VanDerWaals({.hamaker_constant = hamaker,
                                   .cutoff_distance = std::numeric_limits<double>::infinity()}),
                      Catch::Contains("cutoff_distance") && Catch::Contains("finite"));
    CHECK_THROWS_AS(VanDerWaals({.hamaker_constant = -1.0, .cutoff_distance = 1e-8}),
                    invalid_parameter);
}
