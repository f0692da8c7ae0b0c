#pragma once
// Engine<Dim, Law> (engine.hpp): the step, the force pass over the contact slots and the gather of
// each particle's slots.

#include "engine.hpp"

namespace safire {

template <int Dim, class Law>
void Engine<Dim, Law>::step() {
    if (!lists_valid_)
        start();
    const double dt = config_.step, half = 0.5 * dt;
    const std::int64_t n = size();
    double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2) if (parallel())
    for (std::int64_t p = 0; p < n; ++p) {
        v_[p] += half * acceleration(p);
        w_[p] += half * inverse_inertia_[p] * t_[p];
        x_[p] += dt * v_[p];
        moved2 = std::max(moved2, (x_[p] - x_reference_[p]).squaredNorm());
    }
    if (tracking_)
        book_external_work(dt);
    time_ += dt;
    ++steps_;
    const bool renumber = config_.sort_every > 0 && steps_ % config_.sort_every == 0;
    const cohesive::SinteringStep sintering = sintering_step();
    if (renumber || 4.0 * moved2 > config_.skin * config_.skin || necks_outgrow_lists(sintering))
        rebuild(renumber);
    compute_forces(sintering);
    if (tracking_)
        book_slot_energies();
    // A particle's gather reads all its slots: a dense region's particles cost more.
    const int threads = parallel() ? omp_get_max_threads() : 1;
    gather_ranges_.prepare(n, threads);
    std::int64_t bad = n;
#pragma omp parallel num_threads(threads) reduction(min : bad)
    gather_ranges_.run_mine([&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t p = begin; p < end; ++p) {
            gather(p);
            v_[p] += half * acceleration(p);
            w_[p] += half * inverse_inertia_[p] * t_[p];
            if (!std::isfinite(v_[p].squaredNorm() + x_[p].squaredNorm()) && p < bad)
                bad = p;
        }
    });
    gather_ranges_.rebalance();
    if (bad < n)
        fail_non_finite(bad);
    if (tracking_)
        book_step_energy();
}

template <int Dim, class Law>
void Engine<Dim, Law>::start() {
    for (std::size_t p = 0; p < size(); ++p)
        check_inside(p, x_[p], r_[p], Inside::pressing);
    rebuild();
    // The forces of the initial state, without advancing the histories (or films) by a step.
    const std::vector<History> pairs = pair_history_, walls = wall_history_;
    const Films films = films_;
    compute_forces(sintering_step());
    pair_history_ = pairs;
    wall_history_ = walls;
    films_ = films;
    const std::int64_t n = size();
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t p = 0; p < n; ++p)
        gather(p);
}

template <int Dim, class Law>
void Engine<Dim, Law>::compute_forces(const cohesive::SinteringStep& sintering) {
    const double dt = config_.step;
    necks_.growth_time += sintering.coefficient * dt;
    if (tracking_) {
        pair_before_ = pair_history_;
        wall_before_ = wall_history_;
    }
    if constexpr (liquid) {
        forces_and_liquid_bridges(dt, sintering);
    } else {
        const cohesive::SinteringStep wall_sintering =
            config_.sintering_walls ? sintering : cohesive::SinteringStep{dt, 0.0, 0.0};
        const std::int64_t walls = wall_key_.size();
        const int threads = parallel() ? omp_get_max_threads() : 1;
        pair_ranges_.prepare(static_cast<std::int64_t>(pair_key_.size()), threads);
#pragma omp parallel num_threads(threads)
        {
            pair_ranges_.run_mine([&](std::int64_t begin, std::int64_t end) {
                for (std::int64_t k = begin; k < end; ++k)
                    pair_slot_force(k, dt, sintering);
            });
#pragma omp for schedule(static)
            for (std::int64_t k = 0; k < walls; ++k)
                wall_slot_force(k, dt, wall_sintering);
        }
        pair_ranges_.rebalance();
    }
}

template <int Dim, class Law>
void Engine<Dim, Law>::pair_slot_force(std::int64_t k, double dt,
                                       const cohesive::SinteringStep& sintering) {
    const std::uint32_t i = pair_i(k), j = pair_j(k);
    // Without a bridge (always, for a dry law) a slot acts only in contact: skip the geometry
    // of the rest. Its history is that of no contact and no bridge (the law would reset it so,
    // but for the energy a rupture released, which only energy tracking reads, from a copy of
    // the history: book_slot_energies).
    const double touch = r_[i] + r_[j];
    if (!bridged(pair_history_[k]) && (x_[j] - x_[i]).squaredNorm() >= touch * touch)
        clear_pair_slot(k);
    else
        pair_interaction(k, i, j, dt, sintering);
}

template <int Dim, class Law>
void Engine<Dim, Law>::pair_interaction(std::int64_t k, std::uint32_t i, std::uint32_t j, double dt,
                                        const cohesive::SinteringStep& sintering) {
    const auto c = contact_between(i, j);
    const auto out = particle_law_.interact(c, pair_history_[k], dt);
    if constexpr (solid)
        if (sintering.temperature > 0.0)
            particle_law_.update(c, pair_history_[k], sintering, out);
    pair_out_[k] = PairOut{out.force, out.torque_i, out.torque_j};
}

template <int Dim, class Law>
void Engine<Dim, Law>::wall_slot_force(std::int64_t k, double dt,
                                       const cohesive::SinteringStep& sintering) {
    const auto c = wall_contact(k);
    if (!bridged(wall_history_[k]) && c.gap >= 0.0) {
        wall_history_[k] = History{};
        wall_out_[k] = WallOut{};
        return;
    }
    const auto out = wall_law_.interact(c, wall_history_[k], dt);
    if constexpr (solid)
        if (sintering.temperature > 0.0) {
            // Over an opening the neck does not grow, but is still checked and broken.
            const bool open = std::ranges::any_of(config_.wall_openings, [&](const auto& o) {
                return o.wall == wall_index(k) &&
                       o.covers(x_[wall_particle(k)], config_.walls[o.wall].normal);
            });
            wall_law_.update(
                c, wall_history_[k],
                open ? cohesive::SinteringStep{dt, sintering.temperature, 0.0} : sintering, out);
        }
    wall_out_[k] = WallOut{out.force, out.torque_i};
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::gather(std::int64_t p) {
    Vec f = Vec::Zero();
    Spin t = cohesive::zero_spin<Dim>();
    for (std::uint32_t k = pair_first_[p]; k < pair_first_[p + 1]; ++k) {
        f += pair_out_[k].force;
        t += pair_out_[k].torque_i;
    }
    for (std::uint32_t s = j_first_[p]; s < j_first_[p + 1]; ++s) {
        const PairOut& o = pair_out_[j_slots_[s]];
        f -= o.force;
        t += o.torque_j;
    }
    for (std::uint32_t k = wall_first_[p]; k < wall_first_[p + 1]; ++k) {
        f += wall_out_[k].force;
        t += wall_out_[k].torque;
    }
    f_[p] = f;
    t_[p] = t;
}

} // namespace safire
