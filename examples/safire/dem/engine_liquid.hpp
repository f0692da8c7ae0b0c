#pragma once
// Engine<Dim, Law> (engine.hpp): liquid bridges: the films, the pass that updates the bridges that
// form or rupture serially in slot order, and the films and bridges of a loaded state.

#include "engine.hpp"

namespace safire {

// A bridge forms only at gap <= 0 and ruptures only at gap >= h_c: a slot clearly outside both
// cannot change (the margin keeps the test conservative; the part decides on the exact gap).
// The outcome is pair_slot_force's for every slot that is not a candidate: one without a bridge
// is then apart, and one with a bridge is computed.
template <int Dim, class Law>
bool Engine<Dim, Law>::pair_force_unless_candidate(
    std::int64_t k, double dt,
    const cohesive::SinteringStep& sintering) requires BridgeParts<Law>::liquid {
    const std::uint32_t i = pair_i(k), j = pair_j(k);
    const auto& bridge = std::get<BridgeParts<Law>::liquid_index>(pair_history_[k].parts);
    const double touch = r_[i] + r_[j], distance2 = (x_[j] - x_[i]).squaredNorm();
    const double margin = 1e-9 * touch;
    if (bridge.bridged()) {
        const double held = touch + bridge.rupture_gap - margin;
        if (distance2 >= held * held)
            return true;
        pair_interaction(k, i, j, dt, sintering);
        return false;
    }
    if (distance2 <= (touch + margin) * (touch + margin))
        return true;
    clear_pair_slot(k);
    return false;
}

template <int Dim, class Law>
void Engine<Dim, Law>::forces_and_liquid_bridges(
    double dt, const cohesive::SinteringStep& sintering) requires BridgeParts<Law>::liquid {
    constexpr std::size_t part = BridgeParts<Law>::liquid_index;
    // The slots whose bridges cannot change in this step (pair_force_unless_candidate) have
    // their forces computed at once, in parallel. The others, the candidates, are
    // set aside in slot order (each thread's in its contiguous range), then updated serially, as
    // the films they share require, each followed by its force. A slot's force reads only its
    // own history, so this is the order "update every slot, then every force" to the bit, in
    // one pass over the slots instead of two.
    // A candidate without a bridge whose films are empty cannot form one (an empty film gives
    // nothing: liquid_bridge.hpp), so its update changes nothing. Films gain liquid only when a
    // bridge ruptures, so such a candidate, flagged in the parallel pass, stays a no-op in the
    // serial one until the first rupture; from then on its films are checked when its turn
    // comes. The no-ops' forces are computed in a second parallel pass. Without that, a bed whose
    // films are empty or spent (a wet scene settling dry: every touching pair a candidate)
    // computes its contacts on one thread.
    constexpr std::uint32_t filmless = std::uint32_t{1} << 31, slot = filmless - 1;
    // The walls' form of pair_force_unless_candidate's test (wall slots are few: not fused).
    const auto wall_may_change = [&](std::int64_t k) {
        const std::uint32_t p = wall_particle(k);
        const auto& bridge = std::get<part>(wall_history_[k].parts);
        const auto& wall = config_.walls[wall_index(k)];
        const double gap = (x_[p] - wall.point).dot(wall.normal) - r_[p];
        const double margin = 1e-9 * r_[p];
        return bridge.bridged() ? gap >= bridge.rupture_gap - margin : gap <= margin;
    };
    const auto pair_filmless = [&](std::int64_t k) {
        return !bridged(pair_history_[k]) && films_.units(pair_i(k)) == 0 &&
               films_.units(pair_j(k)) == 0;
    };
    const auto wall_filmless = [&](std::int64_t k) {
        return !bridged(wall_history_[k]) && films_.units(wall_particle(k)) == 0;
    };
    const std::int64_t pairs = pair_key_.size(), walls = wall_key_.size();
    if (pairs >= filmless || walls >= filmless)
        throw run_error("more than 2^31 contact slots: the liquid bridges' candidate lists "
                        "cannot index them");
    const int threads = parallel() ? omp_get_max_threads() : 1;
    pair_candidates_.resize(static_cast<std::size_t>(threads));
    wall_candidates_.resize(static_cast<std::size_t>(threads));
    pair_ranges_.prepare(pairs, threads);
#pragma omp parallel num_threads(threads)
    {
        // Each thread fills a vector of its own, moved in and out of the shared list: the list's
        // vector headers of two threads share a cache line, and a push_back into them makes
        // the threads take it from each other (the wet 2D bed settled 1.25x slower).
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        std::vector<std::uint32_t> my_pairs = std::move(pair_candidates_[t]);
        std::vector<std::uint32_t> my_walls = std::move(wall_candidates_[t]);
        my_pairs.clear();
        my_walls.clear();
        // The candidates stay in slot order: the ranges are contiguous and in thread order.
        pair_ranges_.run_mine([&](std::int64_t begin, std::int64_t end) {
            for (std::int64_t k = begin; k < end; ++k)
                if (pair_force_unless_candidate(k, dt, sintering))
                    my_pairs.push_back(static_cast<std::uint32_t>(k) |
                                       (pair_filmless(k) ? filmless : 0));
        });
        const auto [wall_begin, wall_end] = thread_range(walls);
        for (std::int64_t k = wall_begin; k < wall_end; ++k) {
            if (wall_may_change(k))
                my_walls.push_back(static_cast<std::uint32_t>(k) |
                                   (wall_filmless(k) ? filmless : 0));
            else
                wall_slot_force(k, dt, sintering);
        }
        pair_candidates_[t] = std::move(my_pairs);
        wall_candidates_[t] = std::move(my_walls);
    }
    pair_ranges_.rebalance();
    // Serially, in slot order; a flagged candidate that has become able to form a bridge loses
    // its flag and is updated here.
    bool refilled = false;     // has a rupture given liquid back in this pass?
    bool flagged_left = false; // are flagged candidates left for the parallel pass below?
    const auto serial = [&](std::vector<std::vector<std::uint32_t>>& lists,
                            const auto& still_filmless, const auto& update_and_force,
                            const auto& is_bridged) {
        for (auto& candidates : lists)
            for (std::uint32_t& entry : candidates) {
                const std::uint32_t k = entry & slot;
                if ((entry & filmless) && (!refilled || still_filmless(k))) {
                    flagged_left = true;
                    continue;
                }
                entry = k;
                const bool was_bridged = is_bridged(k);
                update_and_force(k);
                refilled = refilled || (was_bridged && !is_bridged(k));
            }
    };
    serial(
        pair_candidates_, pair_filmless,
        [&](std::uint32_t k) {
            particle_law_.update(pair_contact(k), pair_history_[k], films_, pair_i(k), pair_j(k));
            if (tracking_)
                pair_before_[k] = pair_history_[k];
            pair_slot_force(k, dt, sintering);
        },
        [&](std::uint32_t k) { return bridged(pair_history_[k]); });
    serial(
        wall_candidates_, wall_filmless,
        [&](std::uint32_t k) {
            wall_law_.update(wall_contact(k), wall_history_[k], films_, wall_particle(k),
                             cohesive::LiquidFilms::no_particle);
            if (tracking_)
                wall_before_[k] = wall_history_[k];
            wall_slot_force(k, dt, sintering);
        },
        [&](std::uint32_t k) { return bridged(wall_history_[k]); });
    // The flagged candidates left: their updates would have changed nothing; their forces now.
    if (!flagged_left)
        return;
#pragma omp parallel num_threads(threads)
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        for (const std::uint32_t entry : pair_candidates_[t])
            if (entry & filmless)
                pair_slot_force(entry & slot, dt, sintering);
        for (const std::uint32_t entry : wall_candidates_[t])
            if (entry & filmless)
                wall_slot_force(entry & slot, dt, sintering);
    }
}

template <int Dim, class Law>
void Engine<Dim, Law>::wet(int half_bridges) requires BridgeParts<Law>::liquid {
    if (bridge_count() > 0)
        throw run_error("cannot wet a bed whose contacts already hold liquid bridges");
    if (half_bridges < 1)
        throw run_error("wetting needs at least one half bridge per particle");
    const double volume_hat =
        particle_law_.template part<BridgeParts<Law>::liquid_index>().volume_hat();
    double smallest = std::numeric_limits<double>::infinity();
    for (const double r : r_)
        smallest = std::min(smallest, cohesive::half_bridge_volume(r, volume_hat));
    if (size() == 0)
        return;
    cohesive::LiquidFilms films(size(), cohesive::LiquidFilms::quantum_for(smallest));
    for (std::size_t p = 0; p < size(); ++p)
        films.fill_half_bridges(p, r_[p], volume_hat, half_bridges);
    films_ = std::move(films);
}

template <int Dim, class Law>
auto Engine<Dim, Law>::bridge_units() const -> Units requires BridgeParts<Law>::liquid {
    constexpr std::size_t part = BridgeParts<Law>::liquid_index;
    using Bridge = std::decay_t<decltype(particle_law_.template part<part>())>;
    Units u = 0;
    for (const History& h : pair_history_)
        u += Bridge::held_units(std::get<part>(h.parts));
    for (const History& h : wall_history_)
        u += Bridge::held_units(std::get<part>(h.parts));
    return u;
}

// The films as a state file stored them, with what each particle lent to the live bridges.
template <int Dim, class Law>
void Engine<Dim, Law>::restore_films(const std::vector<Units>& units,
                                     double quantum) requires BridgeParts<Law>::liquid {
    constexpr std::size_t part = BridgeParts<Law>::liquid_index;
    if (units.size() != x_.size() || !(quantum > 0.0) || !std::isfinite(quantum))
        throw run_error("corrupt state file: the liquid films do not match the particles");
    std::vector<Units> lent(units.size(), 0);
    // A bridge's units from the file: each in [0, max_units - what the film lent already].
    const auto lend = [&](std::uint32_t p, Units u) {
        if (u < 0 || u > cohesive::LiquidFilms::max_units - lent[p])
            throw run_error("corrupt state file: a bridge holds " + std::to_string(u) +
                            " liquid units");
        lent[p] += u;
    };
    for (std::size_t k = 0; k < pair_key_.size(); ++k) {
        const auto& b = std::get<part>(pair_history_[k].parts);
        lend(pair_i(k), b.from_i);
        lend(pair_j(k), b.from_j);
    }
    for (std::size_t k = 0; k < wall_key_.size(); ++k)
        lend(wall_particle(k), std::get<part>(wall_history_[k].parts).from_i);
    try {
        films_ = cohesive::LiquidFilms::restored(quantum, units, lent);
    } catch (const cohesive::invalid_parameter& e) {
        throw run_error(std::string("corrupt state file: the liquid films do not restore (") +
                        e.what() + ")");
    }
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::restore_bridges() requires BridgeParts<Law>::liquid {
    constexpr std::size_t part = BridgeParts<Law>::liquid_index;
    const auto restore = [](const auto& bridge, std::vector<History>& slots, bool wall) {
        for (History& h : slots)
            if (!bridge.restore(std::get<part>(h.parts), wall))
                throw run_error("corrupt state file: a liquid bridge of volume " +
                                std::to_string(std::get<part>(h.parts).volume_hat));
    };
    restore(particle_law_.template part<part>(), pair_history_, false);
    restore(wall_law_.template part<part>(), wall_history_, true);
}

} // namespace safire
