#pragma once
// How much sintering time a DEM step of a contact is worth (Mikami 1998, 3.5.1, assumption 3).
//
// A DEM code softens its springs to afford a longer time step, so its collisions last far
// longer than real ones (200 um iron at 0.5 m/s: 14 us with k = 800 N/m, 1.0 us with the real
// modulus) and a neck grown over the soft duration would be too thick. The clock credits
// each contact, during its first soft collision duration t_soft(v), with t_real(v) / t_soft(v)
// of every step (v the approach speed when the surfaces met), and with real time afterwards:
//   - a collision that rebounds within t_soft sinters for exactly t_real, the Hertzian duration
//     from the real modulus (HertzMindlin::contact_duration, Johnson 1985, 11.4);
//   - a contact that outlives t_soft (a particle at rest in the bed) sinters for its elapsed
//     time less t_soft - t_real, i.e. for practically all of it.
// A contact that forms without approach (v <= 0) is enduring from the start: real time.
// Durations are undamped; a dashpot changes both by a few per cent.
//
// Eq. 3.25 of the thesis, T = 1.15 (m^2 / (alpha^2 v))^(1/5) with Eq. 3.26's
// alpha = E sqrt(d) / (3 (1 - nu)), is not Hertz's duration: Appendix B's stiffness
// k_n = E sqrt(d) / (3 (1 - nu^2)) is right (it is 4/3 E* sqrt(R*) for two equal spheres), and
// with it the analytic duration is 2.439 (m^2 / (k_n^2 v))^(1/5) for m the mass of one sphere
// (3.218 with the pair's reduced mass m/2). mikami_printed_collision_duration() keeps the
// printed form so a test can show the difference (0.43 times Hertz as printed, 0.47 with
// 1 - nu^2).

#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/material.hpp>
#include <cohesive/elastic/hertz_mindlin.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

namespace cohesive {

class CollisionClock {
public:
    // The DEM runs with the real modulus (or the user wants plain elapsed time): no correction.
    static CollisionClock real_time() { return CollisionClock(); }

    // The DEM's normal law is a linear spring of stiffness k (N/m); collisions last
    // pi sqrt(m*/k). `real` is the particles' real material (both spheres; a wall of it too).
    static CollisionClock linear_spring(const ElasticMaterial& real, double stiffness) {
        return CollisionClock(real, LinearSpringDashpot(stiffness, 1.0));
    }

    // The DEM's normal law is Hertzian with a softened material.
    static CollisionClock soft_hertz(const ElasticMaterial& real, const ElasticMaterial& soft) {
        return CollisionClock(real, HertzMindlin(soft, soft, 1.0));
    }

    bool corrects() const { return real_.has_value(); }

    // What a contact records when its surfaces meet: how long its soft collision lasts and
    // which fraction of real time each of its steps is worth meanwhile. m* (kg) and R* (m) of
    // the pair, approach speed (m/s) when the surfaces met.
    struct Start {
        double collision_duration = 0.0; // t_soft (s); 0: enduring from the start
        double time_ratio = 1.0;         // t_real / t_soft, <= 1

        static constexpr auto fields() {
            return std::tuple{field("collision_duration", &Start::collision_duration),
                              field("time_ratio", &Start::time_ratio)};
        }
    };
    Start start(double effective_mass, double effective_radius, double approach_speed) const {
        if (!real_ || !(approach_speed > 0.0))
            return {};
        const double soft = std::visit(
            [&](const auto& law) -> double {
                if constexpr (std::is_same_v<std::decay_t<decltype(law)>, std::monostate>)
                    return 0.0; // unreachable: real_ is set together with a soft law
                else
                    return law.contact_duration(effective_mass, effective_radius, approach_speed);
            },
            soft_);
        const double real =
            real_->contact_duration(effective_mass, effective_radius, approach_speed);
        return {soft, std::min(1.0, real / soft)};
    }

    // Sintering time (s) credited for the step [t, t + dt] of a contact started as `s`.
    // Hot path: no checks, no throw.
    static double credited(const Start& s, double contact_time, double dt) {
        const double young = std::clamp(s.collision_duration - contact_time, 0.0, dt);
        return young * s.time_ratio + (dt - young);
    }

private:
    CollisionClock() = default;
    template <class Soft>
    CollisionClock(const ElasticMaterial& real, Soft soft)
        : real_(HertzMindlin(real, real, 1.0)), soft_(std::move(soft)) {}

    std::optional<HertzMindlin> real_; // the real modulus; empty: real time, no correction
    std::variant<std::monostate, LinearSpringDashpot, HertzMindlin> soft_; // the DEM's law
};

// Mikami 1998, Eqs. 3.25-3.26 exactly as printed: T = 1.15 (m^2 / (alpha^2 v))^(1/5),
// alpha = E sqrt(d) / (3 (1 - nu)). m: the mass of one sphere (kg), v: approach speed (m/s),
// d: diameter (m). Kept only to show the misprint by test; never use it for a neck.
inline double mikami_printed_collision_duration(double mass, double speed, double youngs_modulus,
                                                double poisson_ratio, double diameter) {
    const double alpha = youngs_modulus * std::sqrt(diameter) / (3.0 * (1.0 - poisson_ratio));
    return 1.15 * std::pow(mass * mass / (alpha * alpha * speed), 0.2);
}

} // namespace cohesive
