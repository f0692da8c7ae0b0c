#pragma once
// Each engine (law x dimension) is compiled once in the program, not in every command that
// visits AnyEngine: with SAFIRE_SEPARATE_ENGINES defined (by the safire_engines object library,
// for everything that links it: cmake/SafireEngines.cmake), the engines are declared extern here
// and engines_<family>.cpp instantiates them, one file per law family so that a parallel build
// compiles them side by side. Without it (other users of the headers) every translation unit
// instantiates the engines it uses.

#include "engine.hpp"
#include "laws.hpp"

#include <cstddef>
#include <tuple>

namespace safire {

// The wet laws, one per model type with an engine in examples/common/liquid_models.hpp, by
// slot: an explicit instantiation names its type, so the files instantiate a fixed number of
// slots, and a slot beyond the registry's models holds an empty engine.
template <std::size_t Slot>
struct UnusedWetSlot {};
template <int Dim, std::size_t Slot>
class Engine<Dim, UnusedWetSlot<Slot>> {};

namespace detail {
template <class Models>
struct WetLaws;
template <class... Models>
struct WetLaws<cohesive_examples::TypeList<Models...>> {
    using type = std::tuple<WetLaw<Models>...>;
};
using EngineWetLaws =
    WetLaws<cohesive_examples::liquid_model_types<cohesive_examples::engine>>::type;

template <std::size_t Slot, bool Used = (Slot < std::tuple_size_v<EngineWetLaws>)>
struct WetSlot {
    using type = std::tuple_element_t<Slot, EngineWetLaws>;
};
template <std::size_t Slot>
struct WetSlot<Slot, false> {
    using type = UnusedWetSlot<Slot>;
};
} // namespace detail

template <std::size_t Slot>
using WetSlotLaw = typename detail::WetSlot<Slot>::type;

static_assert(std::tuple_size_v<detail::EngineWetLaws> <= 8,
              "more wet engines than slots: add slots to SAFIRE_WET_LAWS_A and _B");

} // namespace safire

// X(law) for each law family's laws, by family; the wet slots alternate between two files.
#define SAFIRE_DRY_LAWS(X) X(DryLinearLaw) X(DryHertzLaw)
#define SAFIRE_WET_LAWS_A(X) X(WetSlotLaw<0>) X(WetSlotLaw<2>) X(WetSlotLaw<4>) X(WetSlotLaw<6>)
#define SAFIRE_WET_LAWS_B(X) X(WetSlotLaw<1>) X(WetSlotLaw<3>) X(WetSlotLaw<5>) X(WetSlotLaw<7>)
#define SAFIRE_SOLID_LAWS(X) X(SolidLaw)

#define SAFIRE_EXTERN_ENGINES(...)                                                                 \
    extern template class Engine<2, __VA_ARGS__>;                                                  \
    extern template class Engine<3, __VA_ARGS__>;
#define SAFIRE_INSTANTIATE_ENGINES(...)                                                            \
    template class Engine<2, __VA_ARGS__>;                                                         \
    template class Engine<3, __VA_ARGS__>;

#ifdef SAFIRE_SEPARATE_ENGINES
namespace safire {
SAFIRE_DRY_LAWS(SAFIRE_EXTERN_ENGINES)
SAFIRE_WET_LAWS_A(SAFIRE_EXTERN_ENGINES)
SAFIRE_WET_LAWS_B(SAFIRE_EXTERN_ENGINES)
SAFIRE_SOLID_LAWS(SAFIRE_EXTERN_ENGINES)
} // namespace safire
#endif
