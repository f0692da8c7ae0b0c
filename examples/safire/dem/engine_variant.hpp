#pragma once
// From a scene to an engine: the law and the dimension are chosen once, here, by visiting a
// std::variant of the instantiations safire supports; everything inside runs static code.
//
//   safire::with_engine(scene, [&](auto& engine) {
//       safire::start_from_bed(engine, scene);   // the bed `safire settle` saved
//       while (engine.time() < t_end) {
//           auto f = engine.external_forces();  // drag + pressure gradient (N)
//           ... read engine.positions(), velocities(), radii() ...
//           engine.step();
//       }
//   });

#include "../io/checkpoint_files.hpp"
#include "../io/scene.hpp"
#include "../io/state_io.hpp"
#include "engine.hpp"
#include "engine_instances.hpp"
#include "laws.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <variant>

namespace safire {

template <int Dim>
EngineConfig<Dim> make_config(const Scene& s) {
    EngineConfig<Dim> c;
    c.lo.setZero();
    if constexpr (Dim == 2)
        c.hi = cohesive::Vec<2>{s.width, s.height};
    else
        c.hi = cohesive::Vec<3>{s.width, s.depth, s.height};
    c.walls = box_walls<Dim>(c.lo, c.hi);
    c.gravity = -s.gravity * cohesive::Vec<Dim>::Unit(Dim - 1);
    c.step = s.step;
    c.skin = s.skin_fraction * s.diameter;
    c.sort_every = s.sort_every;
    c.sintering_walls = s.bridge == BridgeKind::solid && s.sintering.walls;
    return c;
}

namespace detail {
template <class Laws>
struct EnginesOf;
template <class... Pairs>
struct EnginesOf<std::variant<Pairs...>> {
    using type = std::variant<Engine<2, typename Pairs::law_type>...,
                              Engine<3, typename Pairs::law_type>...>;
};
} // namespace detail

// One engine per law and dimension (engine_instances.hpp compiles each once in the program).
using AnyEngine = detail::EnginesOf<AnyLaws>::type;

// An engine for the scene's law and dimension, without particles.
inline AnyEngine make_engine(const Scene& s) {
    return std::visit(
        [&](const auto& laws) -> AnyEngine {
            using Law = typename std::decay_t<decltype(laws)>::law_type;
            if (s.dimension == 2)
                return Engine<2, Law>(laws.particle, laws.wall, make_config<2>(s));
            return Engine<3, Law>(laws.particle, laws.wall, make_config<3>(s));
        },
        make_laws(s));
}

// Builds the scene's engine and calls f(engine) with its concrete type; returns what f returns.
template <class F>
decltype(auto) with_engine(const Scene& s, F&& f) {
    AnyEngine engine = make_engine(s);
    return std::visit(std::forward<F>(f), engine);
}

template <class E>
std::string law_name_of(const E&) {
    return law_name<typename E::law_type>();
}

// Turns the scene's bridges on for a bed settled without them: a bed settles dry and cold
// (Mikami 1998, 3.2.3 settles without gas; 3.5.2 sinters only after the first 0.5 s; 3.4 says
// nothing of wetting during settling, so the films are given to the settled bed, and bridges
// form at its contacts on the first step). A bed whose films hold liquid already (a
// checkpoint) keeps them.
template <class E>
void start_bridges(E& engine, const Scene& s) {
    if constexpr (E::liquid) {
        if (engine.liquid_units() == 0)
            engine.wet(s.liquid.half_bridges);
    }
    if constexpr (E::solid)
        engine.set_temperature(s.sintering.temperature, engine.time() + s.sintering.start);
}

// Loads the settled bed of the scene (written by `safire settle`) and starts its bridges; the
// clock starts at 0.
template <class E>
void start_from_bed(E& engine, const Scene& s) {
    const std::filesystem::path bed = s.bed_file();
    if (!std::filesystem::exists(bed))
        throw run_error("no settled bed at '" + bed.string() + "': run `safire settle " +
                        s.file.string() + "` first");
    load_state(engine, law_name_of(engine), bed);
    start_bridges(engine, s);
}

// The particles' file of a checkpoint, as a restart looks for it.
inline CheckpointPart particle_checkpoint(std::filesystem::path file) {
    return {std::move(file), "safire state file", &detail::state_magic};
}

// A run's start: the scene's settled bed, or with `restart` the newest complete checkpoint of
// `parts` (parts[0] the particles', with their bridges and clock as they were). Returns the
// files of the checkpoint chosen (none without restart), for a coupled code's own parts.
template <class E>
std::vector<std::filesystem::path> start_or_restart(E& engine, const Scene& s, bool restart,
                                                    const std::vector<CheckpointPart>& parts) {
    if (!restart) {
        start_from_bed(engine, s);
        return {};
    }
    auto files = newest_complete_checkpoint(parts);
    load_state(engine, law_name_of(engine), files.front());
    return files;
}

} // namespace safire
