// Named, versioned histories (core/history_fields.hpp): a composed law's history lists its parts
// in the law's order with their versions and fields, and for_each_history_value visits exactly
// the values the layout names, in its order, so a history written value by value reads back
// equal.

#include <cohesive/cohesive.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace cohesive;

namespace {
using WetLaw = ContactLaw<LinearSpringDashpot, Coulomb, LiquidBridge<TabulatedExact>>;
using SolidLaw = ContactLaw<LinearSpringDashpot, Coulomb, SolidBridge<SurfaceDiffusion>>;
using StickyLaw = ContactLaw<HertzMindlin, Coulomb, JkrAdhesion, VanDerWaals>;

// How many values of each size a history visits, from its layout: "f64" and "i64" fields are
// 8 bytes, "bool" 1, "f64xN" N doubles.
std::size_t layout_bytes(const std::vector<std::string>& parts) {
    std::size_t bytes = 0;
    for (const std::string& p : parts)
        for (std::size_t at = p.find(':'); at != std::string::npos; at = p.find(':', at + 1)) {
            const std::string type = p.substr(at + 1, p.find_first_of(",)", at) - at - 1);
            if (type.starts_with("(")) // a nested struct: its fields follow
                continue;
            const std::size_t x = type.find('x');
            const std::size_t count = x == std::string::npos ? 1 : std::stoul(type.substr(x + 1));
            bytes += count * (type == "bool" ? 1 : std::stoul(type.substr(1, x - 1)) / 8);
        }
    return bytes;
}

// Writes every value of h in visiting order as the numbers 1, 2, 3, ... (flags alternate).
template <class H>
void number_values(H& h) {
    int n = 0;
    for_each_history_value(h, [&](auto& x) {
        ++n;
        if constexpr (std::is_same_v<std::remove_reference_t<decltype(x)>, bool>)
            x = n % 2 == 1;
        else
            x = static_cast<std::remove_reference_t<decltype(x)>>(n);
    });
}
} // namespace

TEST_CASE("a composed law's history layout names each part, its version and its fields") {
    CHECK(part_layouts<WetLaw::History<3>>() ==
          std::vector<std::string>{
              "linear-spring-dashpot/1()", "coulomb/1(spring:f64x3)",
              "liquid-bridge/1(from_i:i64,from_j:i64,volume_hat:f64,rupture_gap:f64,"
              "stored_energy:f64,last_gap:f64,last_pull:f64,released_energy:f64)"});
    // The 2D tangential spring is a scalar along the in-plane tangent.
    CHECK(part_layouts<WetLaw::History<2>>()[1] == "coulomb/1(spring:f64)");
    CHECK(part_layouts<SolidLaw::History<3>>()[2] ==
          "solid-bridge/1(growth:f64,neck_radius:f64,contact_time:f64,sintering_time:f64,"
          "fracture_energy:f64,clock:(collision_duration:f64,time_ratio:f64),broken:bool)");
    CHECK(part_layouts<StickyLaw::History<3>>() ==
          std::vector<std::string>{"hertz-mindlin/1(tangential_stiffness:f64)",
                                   "coulomb/1(spring:f64x3)",
                                   "jkr/1(path:(stored_energy:f64,last_gap:f64,last_pull:f64))",
                                   "van-der-waals/1(path:(stored_energy:f64,last_gap:f64,"
                                   "last_pull:f64))"});
}

TEST_CASE("the values visited are the ones the layout names, and the look-up is not saved") {
    CHECK(saved_history_bytes<WetLaw::History<3>>() ==
          layout_bytes(part_layouts<WetLaw::History<3>>()));
    CHECK(saved_history_bytes<SolidLaw::History<2>>() ==
          layout_bytes(part_layouts<SolidLaw::History<2>>()));
    CHECK(saved_history_bytes<StickyLaw::History<3>>() ==
          layout_bytes(part_layouts<StickyLaw::History<3>>()));
    // The table's look-up (three doubles and an offset) is remade from V^ when a file is read.
    CHECK(saved_history_bytes<WetLaw::History<3>>() < sizeof(WetLaw::History<3>));
}

TEST_CASE("a history written value by value reads back equal, field by field") {
    WetLaw::History<3> written;
    number_values(written);
    const auto& bridge = std::get<2>(written.parts);
    CHECK(std::get<1>(written.parts).spring == Vec<3>(1.0, 2.0, 3.0));
    CHECK(bridge.from_i == 4);
    CHECK(bridge.from_j == 5);
    CHECK(bridge.released_energy == 11.0);

    std::vector<double> values;
    for_each_history_value(std::as_const(written),
                           [&](const auto& x) { values.push_back(static_cast<double>(x)); });
    WetLaw::History<3> read;
    std::size_t k = 0;
    for_each_history_value(read, [&](auto& x) {
        x = static_cast<std::remove_reference_t<decltype(x)>>(values.at(k++));
    });
    CHECK(k == values.size());
    CHECK(std::get<1>(read.parts).spring == std::get<1>(written.parts).spring);
    CHECK(std::get<2>(read.parts).from_j == bridge.from_j);
    CHECK(std::get<2>(read.parts).rupture_gap == bridge.rupture_gap);
    CHECK(std::get<2>(read.parts).released_energy == bridge.released_energy);

    SolidLaw::History<2> solid;
    number_values(solid);
    const auto& neck = std::get<2>(solid.parts);
    CHECK(neck.clock.time_ratio == 8.0);
    CHECK(neck.broken == true); // the ninth value
}
