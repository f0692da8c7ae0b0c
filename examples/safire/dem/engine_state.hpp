#pragma once
// Engine<Dim, Law> (engine.hpp): the state of a checkpoint: save, load and the checks a loaded
// state passes before anything indexes it.

#include "engine.hpp"

#include <cohesive/core/history_fields.hpp>

#include <string>
#include <vector>

namespace safire {

template <int Dim, class Law>
template <class Archive>
inline void Engine<Dim, Law>::save(Archive& a) const {
    a(x_, v_, w_, r_, m_, inverse_inertia_, f_, t_, external_, x_reference_, id_, pair_key_);
    const std::vector<std::string> layouts = cohesive::part_layouts<History>();
    a(static_cast<std::uint64_t>(layouts.size()));
    for (const std::string& part : layouts)
        a(std::vector<char>(part.begin(), part.end()));
    a(pair_history_, wall_key_, wall_history_, time_, steps_, rebuilds_, reach_);
    if constexpr (liquid) {
        const std::vector<Units> units(films_.data(), films_.data() + films_.size());
        a(units, films_.quantum());
    }
    if constexpr (solid)
        a(temperature_, sintering_from_);
}

template <int Dim, class Law>
template <class Archive>
inline void Engine<Dim, Law>::load(Archive& a) {
    a(x_, v_, w_, r_, m_, inverse_inertia_, f_, t_, external_, x_reference_, id_, pair_key_);
    check_history_layouts(a);
    a(pair_history_, wall_key_, wall_history_, time_, steps_, rebuilds_, reach_);
    check_loaded_arrays();
    if constexpr (liquid) {
        std::vector<Units> units;
        double quantum = 0.0;
        a(units, quantum);
        restore_bridges();
        restore_films(units, quantum);
    }
    if constexpr (solid)
        a(temperature_, sintering_from_);
    for (std::size_t p = 0; p < size(); ++p)
        check_inside(p, x_[p], r_[p], Inside::pressing);
    if (x_reference_.size() != size()) { // saved before its first step: it has no lists
        lists_valid_ = false;
        return;
    }
    // The file's lists were built for its writer's skin and reach. They serve this engine
    // as they are (so that a restart continues bit for bit) only if they hold every slot
    // this engine's cutoff finds at the positions they were built at; else rebuild now.
    size_reach();
    const auto holds = [](const std::vector<std::uint64_t>& list,
                          const std::vector<std::uint64_t>& needed) {
        return std::includes(list.begin(), list.end(), needed.begin(), needed.end());
    };
    rebuild_indices();
    resize_slots();
    lists_valid_ = true;
    if (!holds(pair_key_, pairs_within_cutoff(x_reference_)) ||
        !holds(wall_key_, walls_within_cutoff(x_reference_)))
        rebuild();
}

// The file's contact histories must hold what this build's parts hold, part by part
// (cohesive/core/history_fields.hpp): the first part that differs is named.
template <int Dim, class Law>
template <class Archive>
inline void Engine<Dim, Law>::check_history_layouts(Archive& a) {
    const std::vector<std::string> ours = cohesive::part_layouts<History>();
    std::uint64_t parts = 0;
    a(parts);
    const std::string remedy = " (written by another version of safire): run `safire settle` "
                               "again";
    if (parts != ours.size())
        throw run_error("the state file's contacts have histories of " + std::to_string(parts) +
                        " parts, this build's law has " + std::to_string(ours.size()) + remedy);
    for (std::size_t k = 0; k < ours.size(); ++k) {
        std::vector<char> part;
        a(part);
        const std::string theirs(part.begin(), part.end());
        if (theirs != ours[k])
            throw run_error("part " + std::to_string(k + 1) +
                            " of the state file's contact histories is '" + theirs +
                            "', this build's is '" + ours[k] + "'" + remedy);
    }
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::check_loaded_arrays() const {
    const std::size_t n = size();
    const bool sizes = n >= 1 && n < (std::size_t{1} << 32) && v_.size() == n && w_.size() == n &&
                       r_.size() == n && m_.size() == n && inverse_inertia_.size() == n &&
                       f_.size() == n && t_.size() == n && external_.size() == n &&
                       id_.size() == n && (x_reference_.empty() || x_reference_.size() == n) &&
                       pair_history_.size() == pair_key_.size() &&
                       wall_history_.size() == wall_key_.size();
    const auto keys_valid = [&](const std::vector<std::uint64_t>& keys, std::uint64_t seconds,
                                bool pairs) {
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::uint64_t first = keys[k] >> 32, second = keys[k] & 0xffffffffu;
            if (first >= n || second >= seconds || (pairs && second <= first) ||
                (k > 0 && keys[k] <= keys[k - 1]))
                return false;
        }
        return true;
    };
    bool references = sizes;
    for (std::size_t p = 0; references && p < x_reference_.size(); ++p)
        references = inside(x_reference_[p], r_[p], Inside::centre);
    // The laws scale by r^3 (a bridge's V^ = V / r^3): a radius of 1e-300 m makes it 0 / 0.
    for (std::size_t p = 0; references && p < n; ++p)
        references = r_[p] * r_[p] * r_[p] > 0.0;
    if (!references || !keys_valid(pair_key_, n, true) ||
        !keys_valid(wall_key_, config_.walls.size(), false))
        throw run_error("corrupt state file: its particle arrays or contact slots do not fit "
                        "together");
}

} // namespace safire
