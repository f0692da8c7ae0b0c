#pragma once
// SolidBridge<NeckGrowth>: a sintered bond as a ContactLaw cohesion part (Mikami 1998, 3.5.1).
//
//   using HotLaw = ContactLaw<LinearSpringDashpot, Coulomb, SolidBridge<SurfaceDiffusion>>;
//   SolidBridgeParameters p;                        // 9 necks of 10 um, 20 MPa, real time
//   p.tensile_stiffness = 800.0;                    // the bond in tension: the DEM's k_n
//   p.clock = CollisionClock::linear_spring(iron().elastic, 800.0);
//   HotLaw law{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3},
//              SolidBridge<SurfaceDiffusion>{SurfaceDiffusion{iron()}, p}};
//   // every DEM step:
//   const SinteringStep step = law.part<2>().step(dt, temperature); // once per step, validates
//   for each pair in the neighbor list:
//       Interaction<3> f = law.interact(c, h, dt);
//       law.update(c, h, step, f);                  // grows, breaks, forgets
//
// Life of a bond:
//  - grows while the surfaces touch or the bond holds: each of the contact's n necks advances
//    x^n by C(T) a^m times the step's credited sintering time (neck_growth.hpp: exact at
//    constant temperature, stable from x = 0; collision_clock.hpp: the real contact time).
//    Growth stops at x = a, beyond the initial-stage model.
//  - carries, while bonded, tension and shear: in tension (gap > 0) a spring of stiffness k_b
//    pulls the surfaces back (the thesis' assumption 1: the bond's spring is the contact's);
//    tangentially CohesionResponse::bonded keeps the law's tangential spring engaged with no
//    Coulomb limit (the thesis' "infinite friction", assumption 8). While the surfaces are
//    apart the bond's own spring carries the shear, also of stiffness k_b
//    (CohesionResponse::shear_stiffness), undamped. (A spring frozen at its force while apart,
//    as this part first had it, did work on every pair that slid or rolled in tension: a
//    bonded pair rattling across gap 0 at 0.5 mm/s gained 5e6 times its energy in 0.02 s.)
//  - breaks, all n necks at once (assumption 7), when the step's tensile load exceeds
//    sigma_n A or its tangential load exceeds sigma_t A + mu F_n (Eqs. 3.27-3.28; the printed
//    Eq. 3.28 repeats 3.27, it is meant for the tangential direction with sigma_t), with
//    A = n pi x^2 and F_n the compressive normal force. mu = 0 (default) is the thesis'
//    criterion; mu = the slider's friction coefficient lets a young neck keep the shear that
//    friction alone would have held (without it a fresh neck in a loaded packing breaks at
//    once). A load exactly at the strength holds.
//  - after breaking it does not re-form until the surfaces have parted: a new contact starts a
//    new neck from zero (and a new collision clock).
// The bond's spring energy at breakage is reported as dissipated at the next interact().

#include <cohesive/bridge/solid/collision_clock.hpp>
#include <cohesive/bridge/solid/neck_force.hpp>
#include <cohesive/bridge/solid/neck_growth.hpp>
#include <cohesive/bridge/solid/roughness.hpp>
#include <cohesive/core/concepts.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cohesive {

struct SolidBridgeParameters {
    Roughness roughness = Roughness::asperities(); // 9 necks of 10 um (Mikami 1998, 3.5.1)
    double normal_strength = iron_neck_strength;   // sigma_n (Pa), Eq. 3.27
    double shear_strength = iron_neck_strength;    // sigma_t (Pa), Eq. 3.28
    double tensile_stiffness = 0.0;                // k_b (N/m), > 0: required
    double friction = 0.0; // mu: shear carried without loading the necks (see above)
    CollisionClock clock = CollisionClock::real_time();

    const SolidBridgeParameters& validate() const {
        require_positive("normal_strength", normal_strength);
        require_positive("shear_strength", shear_strength);
        require_positive("tensile_stiffness", tensile_stiffness);
        require_non_negative("friction", friction);
        return *this;
    }
};

// One DEM step's sintering conditions. Build it with SolidBridge::step() (which validates)
// once per step for a bed at one temperature, or per contact for local temperatures.
struct SinteringStep {
    double dt;          // (s)
    double temperature; // over the step (K); the mid-step value when it changes
    double coefficient; // the growth law's C(T) (m^(n-m)/s)
};

template <NeckGrowth Growth>
class SolidBridge {
public:
    using part_kind = cohesion_part_tag;

    template <int Dim>
    struct History {
        double growth = 0.0;           // x^n of each neck (m^n)
        double neck_radius = 0.0;      // x of each neck (m)
        double contact_time = 0.0;     // since the surfaces met (s)
        double sintering_time = 0.0;   // credited by the collision clock (s)
        double fracture_energy = 0.0;  // bond energy released at breakage, not yet reported (J)
        CollisionClock::Start clock{}; // recorded when the surfaces met
        bool broken = false;           // broke while touching: no neck until the surfaces part

        bool bonded() const { return neck_radius > 0.0; }

        static constexpr HistoryFormat format{"solid-bridge", 1};
        static constexpr auto fields() {
            return std::tuple{field("growth", &History::growth),
                              field("neck_radius", &History::neck_radius),
                              field("contact_time", &History::contact_time),
                              field("sintering_time", &History::sintering_time),
                              field("fracture_energy", &History::fracture_energy),
                              field("clock", &History::clock),
                              field("broken", &History::broken)};
        }
    };

    SolidBridge(Growth growth, const SolidBridgeParameters& parameters)
        : growth_(std::move(growth)), p_(parameters.validate()) {}

    const Growth& growth() const { return growth_; }
    const SolidBridgeParameters& parameters() const { return p_; }

    // Validated conditions of a step of length dt (s) at temperature T (K).
    SinteringStep step(double dt, double temperature) const {
        require_non_negative("dt", dt);
        require_positive("temperature", temperature);
        return {dt, temperature, growth_.coefficient(temperature)};
    }

    // Total neck cross-section A = n pi x^2 (m^2) of a contact.
    template <int Dim>
    double neck_area(const History<Dim>& h) const {
        return cohesive::neck_area(p_.roughness.neck_count(), h.neck_radius);
    }
    // Eq. 2.19 with sigma_n: the tensile load the contact's necks hold (N).
    template <int Dim>
    double tensile_strength(const History<Dim>& h) const {
        return neck_force(p_.normal_strength, neck_area(h));
    }

    template <int Dim>
    CohesionResponse respond(const Contact<Dim>& c, History<Dim>& h, double /*dt*/) const {
        CohesionResponse r;
        r.dissipated_energy = h.fracture_energy;
        h.fracture_energy = 0.0;
        if (!h.bonded())
            return r;
        r.bonded = true;
        r.shear_stiffness = p_.tensile_stiffness;
        if (c.gap > 0.0) {
            r.elastic_pull = p_.tensile_stiffness * c.gap;
            r.stored_energy = 0.5 * r.elastic_pull * c.gap;
        }
        return r;
    }

    // Grow, break or forget, from this step's conditions and the interaction it produced.
    template <int Dim>
    void update(const Contact<Dim>& c, History<Dim>& h, const SinteringStep& step,
                const Interaction<Dim>& last) const {
        const bool touching = c.gap < 0.0;
        if (!touching && !h.bonded()) {
            const double released = h.fracture_energy;
            h = History<Dim>{}; // apart: the next contact is a new one
            h.fracture_energy = released;
            return;
        }
        if (h.broken)
            return;
        if (h.bonded() && overloaded(c, h, last)) {
            const double released = c.gap > 0.0 ? 0.5 * p_.tensile_stiffness * c.gap * c.gap : 0.0;
            h = History<Dim>{};
            h.broken = touching;
            h.fracture_energy = released;
            return;
        }
        if (h.contact_time == 0.0)
            h.clock = p_.clock.start(c.effective_mass, c.effective_radius, c.normal_velocity());
        const double credited = CollisionClock::credited(h.clock, h.contact_time, step.dt);
        h.contact_time += step.dt;
        h.sintering_time += credited;
        const double a = p_.roughness.curvature_radius(c.radius_i, c.radius_j);
        const double full = power<Growth::neck_exponent>(a); // x = a: growth stops
        const double previous = h.growth;
        const double increment = step.coefficient * power<Growth::curvature_exponent>(a) * credited;
        h.growth = std::min(full, previous + increment);
        h.neck_radius = neck_radius_of(h.growth, previous, h.neck_radius);
    }

    // Largest gap (m) at which an intact bond can still hold: its full-grown tensile strength
    // sigma_n n pi a^2 over k_b. Neighbor lists must keep bonded pairs this far apart.
    double reach(double ri, double rj) const {
        return reach_at(p_.roughness.curvature_radius(ri, rj));
    }
    // Largest gap (m) at which a bond of necks of radius x (m) can still hold: sigma_n n pi x^2
    // over k_b (Eq. 3.27 with the bond's spring). A bond of younger necks breaks nearer.
    double reach_at(double neck_radius) const {
        return neck_force(p_.normal_strength,
                          cohesive::neck_area(p_.roughness.neck_count(), neck_radius)) /
               p_.tensile_stiffness;
    }
    // An upper bound (m) on the neck radius of a contact of spheres ri, rj whose necks were at
    // most x (m), after steps whose growth coefficients times their dt sum to `growth_time`
    // (the sum of SinteringStep::coefficient * dt): a step adds at most C(T) a^m dt to x^n, as
    // the collision clock never credits more than dt, and growth stops at x = a. Lets a
    // neighbor list reach only as far as the bonds that can exist before its next rebuild.
    double neck_radius_bound(double x, double growth_time, double ri, double rj) const {
        const double a = p_.roughness.curvature_radius(ri, rj);
        const double bound =
            power<Growth::neck_exponent>(x) + power<Growth::curvature_exponent>(a) * growth_time;
        return std::min(a, std::pow(bound, 1.0 / Growth::neck_exponent));
    }

private:
    template <int N>
    static double power(double x) {
        double r = 1.0;
        for (int k = 0; k < N; ++k)
            r *= x;
        return r;
    }

    // x = growth^(1/n). A DEM step changes x^n by a tiny fraction, so one Newton step from the
    // previous radius replaces the pow(): for a change eps = d(x^n)/x^n it is off by
    // (n - 1)/2 (eps/n)^2 relative, < 1e-9 below the eps = 1e-4 it is used for, and the next
    // step's Newton iteration removes that error again (it does not accumulate).
    static double neck_radius_of(double growth, double previous_growth, double previous_radius) {
        constexpr int n = Growth::neck_exponent;
        if (growth == previous_growth)
            return previous_radius;
        if (growth - previous_growth > 1e-4 * previous_growth)
            return std::pow(growth, 1.0 / n);
        const double x_n1 = power<n - 1>(previous_radius);
        return previous_radius - (x_n1 * previous_radius - growth) / (n * x_n1);
    }

    template <int Dim>
    bool overloaded(const Contact<Dim>& c, const History<Dim>& h,
                    const Interaction<Dim>& last) const {
        const double area = neck_area(h);
        const double tension = std::max(0.0, -last.normal_force);
        const Vec<Dim> shear = last.force - last.force.dot(c.normal) * c.normal;
        const double friction_share = p_.friction * std::max(0.0, last.normal_force);
        return tension > neck_force(p_.normal_strength, area) ||
               shear.norm() > neck_force(p_.shear_strength, area) + friction_share;
    }

    Growth growth_;
    SolidBridgeParameters p_;
};

static_assert(Cohesion<SolidBridge<SurfaceDiffusion>>);
static_assert(Cohesion<SolidBridge<VolumeDiffusion>>);

} // namespace cohesive
