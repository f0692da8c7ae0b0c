// docs/scenes.md documents exactly the keys safire's scene parser accepts: a key the parser
// takes that the reference lacks, or a documented key the parser rejects, fails here.

#include "scene_keys.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

namespace {

const std::filesystem::path source(COHESIVE_SOURCE_DIR);

const scene_doc::KeysByTable& parser() {
    static const auto keys = scene_doc::parser_keys(source / "examples/safire/scenes/default.toml");
    return keys;
}
const scene_doc::KeysByTable& documented() {
    static const auto keys = scene_doc::documented_keys(source / "docs/scenes.md");
    return keys;
}

std::string shown(const std::string& table, const std::string& key) {
    return table.empty() ? "[" + key + "]" : table + "." + key;
}

} // namespace

TEST_CASE("the probe finds the parser's tables and keys") {
    const auto& keys = parser();
    CHECK(keys.size() >= 13); // the top level, 8 tables and the 4 sub-tables
    CHECK(keys.at("bed").count("dimension"));
    CHECK(keys.at("contact.sintering").count("temperature"));
    CHECK(keys.at("gas.umf").count("ramp"));
    CHECK(keys.at("gas.pulse").count("velocity"));
}

TEST_CASE("every key the parser accepts is in docs/scenes.md") {
    const auto& doc = documented();
    for (const auto& [table, keys] : parser())
        for (const auto& key : keys) {
            INFO("undocumented: " << shown(table, key));
            CHECK((doc.count(table) && doc.at(table).count(key)));
        }
}

TEST_CASE("every key docs/scenes.md documents is one the parser accepts") {
    const auto& keys = parser();
    for (const auto& [table, documented_keys] : documented())
        for (const auto& key : documented_keys) {
            INFO("documented, but the parser rejects it: " << shown(table, key));
            CHECK((keys.count(table) && keys.at(table).count(key)));
        }
}
