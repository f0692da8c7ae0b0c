#pragma once
// The liquid-bridge force models the example programs offer, in one table: the name scenes,
// command lines and LAMMPS's pair_coeff use, the C++ type and how it is built, a one-line
// source, and which programs take it. safire (scene parsing, its laws and engines),
// cohesive-calc bridge, the bridge benchmarks and the LAMMPS adapter iterate the table; a model
// is added here and nowhere else (docs/architecture.md, "Adding a liquid-bridge model").
//   cohesive_examples::for_each_liquid_model([](const auto& m) { use(m.name, m.make(e)); });
//   cohesive_examples::with_liquid_model(name, [](const auto& m) { ... });

#include <cohesive/bridge/liquid/laplace_young_model.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/bridge/liquid/rabinovich.hpp>
#include <cohesive/bridge/liquid/tabulated_exact.hpp>
#include <cohesive/bridge/liquid/toroidal.hpp>
#include <cohesive/bridge/liquid/willett.hpp>
#include <cohesive/bridge/liquid/willett_full.hpp>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace cohesive_examples {

// Beyond what every program does with every model (cohesive-calc, the benchmarks, LAMMPS).
enum LiquidModelUse : unsigned {
    any_use = 0,
    engine = 1u << 0,   // safire has a wet engine for the model's type
    reference = 1u << 1 // the exact solver: every call solves (ms); the others are held to it
};

template <class Model>
struct LiquidModel {
    using type = Model;
    // Model(e), or Model{} for a model without an extrapolation policy (the exact solver's).
    static Model from_policy(cohesive::Extrapolation e) {
        if constexpr (std::is_constructible_v<Model, cohesive::Extrapolation>)
            return Model(e);
        else
            return Model{};
    }

    const char* name;
    const char* source;
    unsigned uses = any_use; // LiquidModelUse flags
    Model (*make)(cohesive::Extrapolation) = from_policy;
};

namespace liquid_model_table {
using namespace cohesive;

// Entries sharing a type (mikami, mikami-corrected) share one engine, named after the first
// of them in state files: reordering those renames a law and orphans its checkpoints.
inline constexpr std::tuple liquid_models{
    LiquidModel<LaplaceYoungModel>{"exact", "the Laplace-Young solver, solved per call", reference},
    LiquidModel<TabulatedExact>{"table", "exact solver tabulated (tabulated_exact.hpp)", engine},
    LiquidModel<MikamiRegression>{"mikami", "Mikami 1998, Eqs. 2.8-2.12, as printed", engine},
    LiquidModel<MikamiRegression>{"mikami-corrected",
                                  "Eqs. 2.8-2.12 with two coefficients corrected", engine,
                                  [](Extrapolation e) {
                                      return MikamiRegression(e, MikamiCoefficients::corrected());
                                  }},
    LiquidModel<Willett>{"willett", "Willett et al. 2000, simple form, own rupture gap", engine},
    LiquidModel<WillettFull>{"willett-full", "Willett et al. 2000, full form, own rupture gap"},
    LiquidModel<Rabinovich>{"rabinovich", "Rabinovich et al. 2005, Lian 1993 rupture gap", engine},
    LiquidModel<Toroidal>{"toroidal", "Fisher 1926, gorge force, Lian 1993 rupture gap", engine},
};
} // namespace liquid_model_table
using liquid_model_table::liquid_models;

inline constexpr std::size_t liquid_model_count =
    std::tuple_size_v<std::remove_cvref_t<decltype(liquid_models)>>;

template <class... T>
struct TypeList {
    static constexpr std::size_t size = sizeof...(T);
};

namespace detail {
inline constexpr auto model_uses =
    std::apply([](const auto&... m) { return std::array{m.uses...}; }, liquid_models);
inline constexpr auto model_names =
    std::apply([](const auto&... m) { return std::array{m.name...}; }, liquid_models);

template <std::size_t I>
using model_type_at = typename std::remove_cvref_t<decltype(std::get<I>(liquid_models))>::type;

constexpr bool has(std::size_t i, unsigned use) {
    return (model_uses[i] & use) == use;
}

template <class List, class T>
struct append_new;
template <class... Ts, class T>
struct append_new<TypeList<Ts...>, T> {
    using type =
        std::conditional_t<(std::is_same_v<T, Ts> || ...), TypeList<Ts...>, TypeList<Ts..., T>>;
};

template <unsigned Use, std::size_t I, class Found, bool End = I == liquid_model_count>
struct types_of {
    using type = Found;
};
template <unsigned Use, std::size_t I, class Found>
struct types_of<Use, I, Found, false> {
    using next =
        std::conditional_t<has(I, Use), typename append_new<Found, model_type_at<I>>::type, Found>;
    using type = typename types_of<Use, I + 1, next>::type;
};

template <unsigned Use>
constexpr std::size_t first_of() {
    std::size_t i = 0;
    while (!has(i, Use))
        ++i;
    return i;
}

template <class R, unsigned Use, std::size_t I, class F>
R dispatch(std::string_view name, F& f);
} // namespace detail

// The distinct model types of the entries with `Use`, in table order.
template <unsigned Use = any_use>
using liquid_model_types = typename detail::types_of<Use, 0, TypeList<>>::type;

// The names of the entries with `Use`, in table order.
template <unsigned Use = any_use>
std::vector<std::string> liquid_model_names() {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < liquid_model_count; ++i)
        if (detail::has(i, Use))
            names.emplace_back(detail::model_names[i]);
    return names;
}

// The name of a model type: that of its first entry.
template <class Model>
constexpr const char* liquid_model_name() {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        const char* name = nullptr;
        ((name = !name && std::is_same_v<detail::model_type_at<I>, Model> ? detail::model_names[I]
                                                                          : name),
         ...);
        return name;
    }
    (std::make_index_sequence<liquid_model_count>{});
}

namespace detail {
template <class T, class List>
struct index_in;
template <class T, class... Ts>
struct index_in<T, TypeList<Ts...>> {
    static constexpr std::size_t value = [] {
        constexpr bool same[] = {std::is_same_v<T, Ts>...};
        std::size_t i = 0;
        while (!same[i])
            ++i;
        return i;
    }();
};
} // namespace detail

// f(entry) for the entries with `Use` whose type is the Share-th, Share + Shares-th, ... of
// liquid_model_types<Use>, in table order: a program that compiles its models in several files
// gives each file a share, and entries of one type stay in one file.
template <std::size_t Share, std::size_t Shares, unsigned Use = any_use, class F>
void for_each_liquid_model_in_share(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (
            [&] {
                if constexpr (detail::has(I, Use))
                    if constexpr (detail::index_in<detail::model_type_at<I>,
                                                   liquid_model_types<Use>>::value %
                                      Shares ==
                                  Share)
                        f(std::get<I>(liquid_models));
            }(),
            ...);
    }
    (std::make_index_sequence<liquid_model_count>{});
}

// f(entry) for every entry with `Use`, in table order.
template <unsigned Use = any_use, class F>
void for_each_liquid_model(F&& f) {
    for_each_liquid_model_in_share<0, 1, Use>(f);
}

// The error for a name no entry with `Use` has, naming those that do.
template <unsigned Use = any_use>
std::invalid_argument unknown_liquid_model(std::string_view name) {
    std::string allowed;
    for (const std::string& n : liquid_model_names<Use>())
        allowed += (allowed.empty() ? "" : ", ") + n;
    return std::invalid_argument("unknown liquid bridge model '" + std::string(name) + "' (" +
                                 allowed + ")");
}

// f(entry) for the entry named `name` among those with `Use`; std::invalid_argument naming the
// allowed ones if there is none. Returns what f returns (the same type for every entry).
template <unsigned Use = any_use, class F>
decltype(auto) with_liquid_model(std::string_view name, F&& f) {
    using R = std::invoke_result_t<F&, decltype(std::get<detail::first_of<Use>()>(liquid_models))>;
    return detail::dispatch<R, Use, 0>(name, f);
}

namespace detail {
template <class R, unsigned Use, std::size_t I, class F>
R dispatch(std::string_view name, F& f) {
    if constexpr (I == liquid_model_count) {
        throw unknown_liquid_model<Use>(name);
    } else {
        if constexpr (has(I, Use))
            if (name == model_names[I])
                return f(std::get<I>(liquid_models));
        return dispatch<R, Use, I + 1>(name, f);
    }
}
} // namespace detail

} // namespace cohesive_examples
