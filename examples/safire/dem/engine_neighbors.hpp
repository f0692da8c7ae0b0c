#pragma once
// Engine<Dim, Law> (engine.hpp): the neighbor lists: the search within the cutoff, the rebuild with
// its carried-over histories, the renumbering along the cells and the slots' indices per particle.

#include "cell_grid.hpp"
#include "engine.hpp"

namespace safire {

template <int Dim, class Law>
std::vector<std::uint64_t> Engine<Dim, Law>::pairs_within_cutoff(std::span<const Vec> x) const {
    const double r_max = largest_radius();
    const double skin = config_.skin;
    CellGrid<Dim> grid(config_.lo, config_.hi, 2.0 * r_max + reach_ + skin);
    grid.fill(x);

    const std::int64_t n = size();
    const int threads = parallel() ? omp_get_max_threads() : 1;
    // The particles' positions and radii in the grid's order, so that a row of cells is read
    // as one contiguous run (the search took a quarter of a slugging bed A's time reading them
    // scattered: docs/performance.md, "Engine design choices, measured").
    struct Sphere {
        Vec x;
        double r;
    };
    const std::span<const std::uint32_t> members = grid.members();
    std::vector<Sphere> spheres(n);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::int64_t m = 0; m < n; ++m)
        spheres[m] = {x[members[m]], r_[members[m]]};
    std::vector<std::vector<std::uint64_t>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
        // The thread's keys are mine[0, kept). Every candidate's key is written and kept by
        // moving past it, without a branch (a third are kept, as chance has it); mine only
        // grows, so that its new elements are zeroed seldom.
        auto& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
        std::size_t kept = 0;
        const auto [begin, end] = thread_range(n);
        for (std::int64_t p = begin; p < end; ++p) {
            const auto i = static_cast<std::uint32_t>(p);
            const Vec xi = x[i];
            const double ri = r_[i];
            const std::size_t first = kept;
            grid.for_each_near_run(i, [&](std::uint32_t run_begin, std::uint32_t run_end) {
                if (mine.size() < kept + (run_end - run_begin))
                    mine.resize(2 * (kept + (run_end - run_begin)));
                for (std::uint32_t m = run_begin; m < run_end; ++m) {
                    const std::uint32_t j = members[m];
                    const double cut = ri + spheres[m].r + reach_ + skin;
                    mine[kept] = key(i, j);
                    kept += (j > i) & ((spheres[m].x - xi).squaredNorm() < cut * cut);
                }
            });
            std::sort(mine.begin() + static_cast<std::ptrdiff_t>(first),
                      mine.begin() + static_cast<std::ptrdiff_t>(kept));
        }
        mine.resize(kept);
    }
    return concatenated(std::move(found));
}

template <int Dim, class Law>
std::vector<std::uint64_t> Engine<Dim, Law>::walls_within_cutoff(std::span<const Vec> x) const {
    const int threads = parallel() ? omp_get_max_threads() : 1;
    std::vector<std::vector<std::uint64_t>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
        auto& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
        const auto [begin, end] = thread_range(static_cast<std::int64_t>(size()));
        for (std::int64_t p = begin; p < end; ++p)
            for (std::size_t w = 0; w < config_.walls.size(); ++w) {
                const auto& wall = config_.walls[w];
                if ((x[p] - wall.point).dot(wall.normal) - r_[p] < wall_reach_ + config_.skin)
                    mine.push_back(
                        key(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(w)));
            }
    }
    return concatenated(std::move(found));
}

template <int Dim, class Law>
void Engine<Dim, Law>::rebuild(bool renumber) {
    // A particle that moved far enough to ask for new lists may have left the box (a wall
    // holds a particle only while it overlaps it): checked here, once per rebuild. The first
    // one is reported.
    const std::int64_t n = size();
    std::int64_t outside = n;
#pragma omp parallel for schedule(static) reduction(min : outside) if (parallel())
    for (std::int64_t p = 0; p < n; ++p)
        if (!inside(x_[p], r_[p], Inside::centre) && p < outside)
            outside = p;
    if (outside < n) {
        if (!std::isfinite(x_[outside].squaredNorm()))
            fail_non_finite(outside);
        check_inside(static_cast<std::size_t>(outside), x_[outside], r_[outside], Inside::centre);
    }
    if (renumber)
        sort_along_cells();
    size_reach();
    // A dropped slot's gap is beyond reach >= h_c: the last update ruptures its bridge.
    // (The drops are a liquid law's only: merge() calls them for no other.)
    merge(pairs_within_cutoff(x_), pair_key_, pair_history_, pair_spare_,
          [&](std::uint64_t k, History& h) {
              if constexpr (liquid) {
                  const auto i = static_cast<std::uint32_t>(k >> 32);
                  const auto j = static_cast<std::uint32_t>(k);
                  if (bridged(h)) {
                      const auto c = contact_between(i, j);
                      particle_law_.update(c, h, films_, i, j);
                      if (tracking_) // the energy the rupture freed
                          dropped_dissipated_ +=
                              particle_law_.interact(c, h, config_.step).dissipated_energy;
                  }
              }
          });
    merge(walls_within_cutoff(x_), wall_key_, wall_history_, wall_spare_,
          [&](std::uint64_t k, History& h) {
              if constexpr (liquid) {
                  const auto p = static_cast<std::uint32_t>(k >> 32);
                  if (bridged(h)) {
                      const auto c = contact_with_wall(p, static_cast<std::uint32_t>(k));
                      wall_law_.update(c, h, films_, p, cohesive::LiquidFilms::no_particle);
                      if (tracking_)
                          dropped_dissipated_ +=
                              wall_law_.interact(c, h, config_.step).dissipated_energy;
                  }
              }
          });

    check_overlaps();
    x_reference_ = x_;
    ++rebuilds_;
    lists_valid_ = true;
    rebuild_indices();
    resize_slots();
}

template <int Dim, class Law>
void Engine<Dim, Law>::size_reach() {
    const double r_max = largest_radius(), plate = std::numeric_limits<double>::infinity();
    reach_ = particle_law_.reach(r_max, r_max);
    wall_reach_ = wall_reach();
    if constexpr (solid) {
        constexpr std::size_t part = BridgeParts<Law>::solid_index;
        const auto& bond = particle_law_.template part<part>();
        const auto& wall_bond = wall_law_.template part<part>();
        const auto largest = [](const std::vector<History>& slots) {
            double x = 0.0;
            for (const History& h : slots)
                x = std::max(x, std::get<part>(h.parts).neck_radius);
            return x;
        };
        // Room to grow: necks 1.25 times as wide, or a thousand steps at this step's rate.
        const double ahead = 1000.0 * config_.step * sintering_step().coefficient;
        necks_ = NeckLimits{r_max, largest(pair_history_), largest(wall_history_), 0.0, 0.0, 0.0};
        necks_.pair = std::max(1.25 * necks_.pair_built,
                               bond.neck_radius_bound(necks_.pair_built, ahead, r_max, r_max));
        necks_.wall = config_.sintering_walls
                          ? std::max(1.25 * necks_.wall_built,
                                     wall_bond.neck_radius_bound(necks_.wall_built, ahead, r_max,
                                                                 plate))
                          : necks_.wall_built; // inert walls grow no neck
        // A neck's radius may overshoot its bound by 1e-9 (SolidBridge's Newton step).
        reach_ = std::min(reach_, bond.reach_at(necks_.pair) * (1.0 + 1e-6));
        wall_reach_ = std::min(wall_reach_, wall_bond.reach_at(necks_.wall) * (1.0 + 1e-6));
    }
}

template <int Dim, class Law>
template <class Drop>
inline void
Engine<Dim, Law>::merge(std::vector<std::uint64_t> keys, std::vector<std::uint64_t>& old_keys,
                        std::vector<History>& histories, std::vector<History>& spare, Drop&& drop) {
    if constexpr (liquid) {
        std::size_t k = 0;
        for (std::size_t o = 0; o < old_keys.size(); ++o) {
            for (; k < keys.size() && keys[k] < old_keys[o]; ++k) {
            }
            if (k == keys.size() || keys[k] != old_keys[o])
                drop(old_keys[o], histories[o]);
        }
    }
    spare.resize(keys.size());
    const auto n = static_cast<std::int64_t>(keys.size());
#pragma omp parallel if (parallel())
    {
        const auto [begin, end] = thread_range(n);
        auto o = static_cast<std::size_t>(
            std::lower_bound(old_keys.begin(), old_keys.end(),
                             begin < end ? keys[begin] : std::uint64_t{0}) -
            old_keys.begin());
        for (std::int64_t k = begin; k < end; ++k) {
            for (; o < old_keys.size() && old_keys[o] < keys[k]; ++o) {
            }
            spare[k] = o < old_keys.size() && old_keys[o] == keys[k] ? histories[o] : History{};
        }
    }
    old_keys = std::move(keys);
    histories.swap(spare);
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::check_overlaps() const {
    const auto slots = static_cast<std::int64_t>(pair_key_.size());
    std::int64_t first = slots;
#pragma omp parallel for schedule(static) reduction(min : first) if (parallel())
    for (std::int64_t k = 0; k < slots; ++k) {
        const auto i = static_cast<std::uint32_t>(pair_key_[k] >> 32);
        const auto j = static_cast<std::uint32_t>(pair_key_[k]);
        const double inner = std::max(r_[i], r_[j]);
        if ((x_[j] - x_[i]).squaredNorm() < inner * inner && k < first)
            first = k;
    }
    if (first == slots)
        return;
    const auto i = static_cast<std::uint32_t>(pair_key_[first] >> 32);
    const auto j = static_cast<std::uint32_t>(pair_key_[first]);
    std::ostringstream m;
    m.precision(6);
    m << "particles " << id_of(i) << " and " << id_of(j) << " overlap by "
      << r_[i] + r_[j] - (x_[j] - x_[i]).norm() << " m (radii " << r_[i] << " and " << r_[j]
      << " m: a centre inside the other sphere) at step " << steps_ << " (t = " << time_
      << " s): the bed has blown up; the step " << config_.step
      << " s may be too long, or the contact too soft for the load";
    throw run_error(m.str());
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::rebuild_indices() {
    const auto n = static_cast<std::uint32_t>(size());
    const int threads = parallel() ? omp_get_max_threads() : 1;
    first_slots(pair_key_, n, pair_first_);
    first_slots(wall_key_, n, wall_first_);
    // j's slots: a counting sort by j, each thread counting and then placing its own range
    // of slots, so that each j's slots stay in increasing order.
    const auto slots = static_cast<std::int64_t>(pair_key_.size());
    std::vector<std::vector<std::uint32_t>> next(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
        auto& mine = next[static_cast<std::size_t>(omp_get_thread_num())];
        mine.assign(n, 0);
        const auto [begin, end] = thread_range(slots);
        for (std::int64_t k = begin; k < end; ++k)
            ++mine[pair_j(k)];
    }
    j_first_.resize(n + std::size_t{1});
    std::uint32_t placed = 0;
    for (std::uint32_t p = 0; p < n; ++p) {
        j_first_[p] = placed;
        for (auto& mine : next) {
            const std::uint32_t count = mine[p];
            mine[p] = placed;
            placed += count;
        }
    }
    j_first_[n] = placed;
    j_slots_.resize(pair_key_.size());
#pragma omp parallel num_threads(threads)
    {
        auto& mine = next[static_cast<std::size_t>(omp_get_thread_num())];
        const auto [begin, end] = thread_range(slots);
        for (std::int64_t k = begin; k < end; ++k)
            j_slots_[mine[pair_j(k)]++] = static_cast<std::uint32_t>(k);
    }
}

template <int Dim, class Law>
inline void Engine<Dim, Law>::first_slots(const std::vector<std::uint64_t>& keys, std::uint32_t n,
                                          std::vector<std::uint32_t>& first) const {
    first.resize(n + std::size_t{1});
    const auto slots = static_cast<std::int64_t>(keys.size());
    // Slot k is the first of the particles after slot k - 1's up to its own.
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t k = 0; k <= slots; ++k) {
        const std::uint32_t from = k == 0 ? 0 : static_cast<std::uint32_t>(keys[k - 1] >> 32) + 1;
        const std::uint32_t to = k == slots ? n : static_cast<std::uint32_t>(keys[k] >> 32);
        for (std::uint32_t p = from; p <= to; ++p)
            first[p] = static_cast<std::uint32_t>(k);
    }
}

template <int Dim, class Law>
void Engine<Dim, Law>::sort_along_cells() {
    if (x_.empty()) // no particles, no cell edge
        return;
    // The law's reach, not the lists' (which a solid law sizes by its bonds): the renumbering
    // order must not depend on when the lists were built.
    const double r_max = largest_radius();
    CellGrid<Dim> grid(config_.lo, config_.hi, 2.0 * r_max + particle_law_.reach(r_max, r_max));
    grid.fill(x_);
    const std::span<const std::uint32_t> order = grid.members(); // new index -> old
    const std::size_t n = size();
    std::vector<std::uint32_t> rank(n); // old index -> new
    for (std::size_t q = 0; q < n; ++q)
        rank[order[q]] = static_cast<std::uint32_t>(q);
    const auto renumber = [&](auto& values) {
        if (values.size() != n) // x_reference_ before the first rebuild
            return;
        std::remove_reference_t<decltype(values)> sorted(n);
        for (std::size_t q = 0; q < n; ++q)
            sorted[q] = values[order[q]];
        values.swap(sorted);
    };
    renumber(x_), renumber(v_), renumber(w_), renumber(r_), renumber(m_);
    renumber(inverse_inertia_), renumber(f_), renumber(t_), renumber(external_);
    renumber(x_reference_), renumber(id_);

    // A slot keeps its history under its new key; a pair whose order flips takes the mirror.
    const auto resort = [](std::vector<std::uint64_t>& keys, std::vector<History>& histories) {
        std::vector<std::uint32_t> by_key(keys.size());
        for (std::uint32_t k = 0; k < by_key.size(); ++k)
            by_key[k] = k;
        std::sort(by_key.begin(), by_key.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
        std::vector<std::uint64_t> sorted_keys(keys.size());
        std::vector<History> sorted_histories(keys.size());
        for (std::size_t k = 0; k < by_key.size(); ++k) {
            sorted_keys[k] = keys[by_key[k]];
            sorted_histories[k] = histories[by_key[k]];
        }
        keys.swap(sorted_keys);
        histories.swap(sorted_histories);
    };
    for (std::size_t k = 0; k < pair_key_.size(); ++k) {
        const std::uint32_t a = rank[pair_i(k)], b = rank[pair_j(k)];
        if (a < b) {
            pair_key_[k] = key(a, b);
        } else {
            pair_key_[k] = key(b, a);
            pair_history_[k] = cohesive::mirrored_history(pair_history_[k]);
        }
    }
    resort(pair_key_, pair_history_);
    for (std::size_t k = 0; k < wall_key_.size(); ++k)
        wall_key_[k] = key(rank[wall_particle(k)], wall_index(k));
    resort(wall_key_, wall_history_);
    if constexpr (liquid) {
        std::vector<Units> units(n);
        for (std::size_t q = 0; q < n; ++q)
            units[q] = films_.units(order[q]);
        restore_films(units, films_.quantum());
    }
}

} // namespace safire
