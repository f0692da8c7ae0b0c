#pragma once
// Named, versioned per-contact histories, for codes that keep them in files (checkpoints,
// restarts). Each part's History<Dim> says what it holds:
//
//   static constexpr HistoryFormat format{"coulomb", 1};
//   static constexpr auto fields() { return std::tuple{field("spring", &History::spring)}; }
//
// A file can then hold a history value by value (for_each_history_value) beside its layout
// (history_layout, e.g. "coulomb/1(spring:f64x3)"). A reader whose histories differ in a part's
// name or version, or in any field's name, type or order, sees another layout and can refuse the
// file by naming the part, where raw bytes of the same size would be read back silently wrong.
// A part raises its version when a field keeps its name and type but changes its meaning. A
// member left out of fields() is one a reader remakes (a bridge's look-up of its model:
// LiquidBridge::restore). Nested structs list their fields() the same way, without a format.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace cohesive {

struct HistoryFormat {
    std::string_view name; // the part's, e.g. "coulomb"
    int version = 1;
};

template <class C, class T>
struct HistoryField {
    std::string_view name;
    T C::*member;
};

template <class C, class T>
constexpr HistoryField<C, T> field(std::string_view name, T C::*member) {
    return {name, member};
}

// A struct that lists its fields; a NamedHistory also names itself and its version.
template <class H>
concept HistoryWithFields = requires {
    H::fields();
};
template <class H>
concept NamedHistory = HistoryWithFields<H> && requires {
    { H::format } -> std::convertible_to<HistoryFormat>;
};

namespace detail {
template <class T>
struct is_tuple : std::false_type {};
template <class... T>
struct is_tuple<std::tuple<T...>> : std::true_type {};

template <class T>
concept FixedVector = std::is_base_of_v<Eigen::MatrixBase<T>, T> && T::ColsAtCompileTime == 1 &&
                      T::RowsAtCompileTime > 0;

template <class T>
concept HistoryLeaf = std::is_arithmetic_v<T> || std::is_enum_v<T>;

// Strings are built by appending: GCC 12 warns falsely (-Wrestrict) on "..." + std::string&&
// at -O3.
template <class T>
std::string leaf_layout() {
    std::string s;
    if constexpr (std::is_enum_v<T>) {
        s = "enum";
        s += leaf_layout<std::underlying_type_t<T>>();
    } else if constexpr (std::is_same_v<T, bool>) {
        s = "bool";
    } else {
        constexpr int size = sizeof(T) == 1 ? 0 : sizeof(T) == 2 ? 1 : sizeof(T) == 4 ? 2 : 3;
        constexpr const char* names[3][4] = {
            {"f8", "f16", "f32", "f64"}, {"i8", "i16", "i32", "i64"}, {"u8", "u16", "u32", "u64"}};
        s = names[std::is_floating_point_v<T> ? 0 : std::is_signed_v<T> ? 1 : 2][size];
    }
    return s;
}
} // namespace detail

// The layout of a history, a field or a tuple of histories, as a file records it.
template <class T>
std::string history_layout() {
    std::string s;
    if constexpr (detail::HistoryLeaf<T>) {
        s = detail::leaf_layout<T>();
    } else if constexpr (detail::FixedVector<T>) {
        s = detail::leaf_layout<typename T::Scalar>();
        s += 'x';
        s += std::to_string(T::RowsAtCompileTime);
    } else if constexpr (detail::is_tuple<T>::value) {
        std::apply(
            [&](const auto&... e) {
                const auto add = [&](const std::string& element) {
                    if (!s.empty())
                        s += ' ';
                    s += element;
                };
                (add(history_layout<std::decay_t<decltype(e)>>()), ...);
            },
            T{});
    } else {
        static_assert(HistoryWithFields<T>, "a saved history lists its fields()");
        if constexpr (NamedHistory<T>) {
            s = T::format.name;
            s += '/';
            s += std::to_string(T::format.version);
        }
        s += '(';
        bool first = true;
        const auto add = [&](std::string_view name, const std::string& layout) {
            if (!first)
                s += ',';
            first = false;
            s += name;
            s += ':';
            s += layout;
        };
        std::apply(
            [&](const auto&... f) {
                (add(f.name, history_layout<std::decay_t<decltype(T{}.*(f.member))>>()), ...);
            },
            T::fields());
        s += ')';
    }
    return s;
}

// The layouts of a contact law's parts, one per part in the law's order (a ContactLaw's
// History<Dim> holds them as its `parts`).
template <class LawHistory>
std::vector<std::string> part_layouts() {
    return std::apply(
        [](const auto&... p) {
            return std::vector<std::string>{history_layout<std::decay_t<decltype(p)>>()...};
        },
        decltype(LawHistory{}.parts){});
}

// Calls f(value) on every saved number of h (a history, a contact law's history, a field), in
// the order history_layout lists them; h may be const (for writing) or not (for reading).
template <class H, class F>
void for_each_history_value(H& h, F&& f) {
    using T = std::remove_const_t<H>;
    if constexpr (detail::HistoryLeaf<T>) {
        f(h);
    } else if constexpr (detail::FixedVector<T>) {
        for (Eigen::Index k = 0; k < T::RowsAtCompileTime; ++k)
            f(h[k]);
    } else if constexpr (detail::is_tuple<T>::value) {
        std::apply([&](auto&... e) { (for_each_history_value(e, f), ...); }, h);
    } else if constexpr (requires { h.parts; }) {
        for_each_history_value(h.parts, f);
    } else {
        std::apply(
            [&](const auto&... field) { (for_each_history_value(h.*(field.member), f), ...); },
            T::fields());
    }
}

// The bytes for_each_history_value visits in one history.
template <class H>
std::size_t saved_history_bytes() {
    H h{};
    std::size_t bytes = 0;
    for_each_history_value(h, [&](const auto& x) { bytes += sizeof x; });
    return bytes;
}

} // namespace cohesive
