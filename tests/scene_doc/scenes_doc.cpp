// docs/scenes.md documents exactly the keys safire's scene parser accepts: a key the parser
// takes that the reference lacks, or a documented key the parser rejects, fails here.

#include "scene_keys.hpp"

#include "dem/errors.hpp"
#include "io/scene.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

TEST_CASE("docs/scenes.md lists the liquid models the parser accepts, in its order") {
    // The parser's list, from its error for an unknown model in the default scene.
    std::ifstream in(source / "examples/safire/scenes/default.toml");
    std::stringstream text;
    text << in.rdbuf();
    const std::string model = "model = \"table\"";
    std::string scene = text.str();
    REQUIRE(scene.find(model) != std::string::npos);
    scene.replace(scene.find(model), model.size(), "model = \"zz\"");
    std::string error;
    try {
        safire::parse_scene(scene);
    } catch (const safire::scene_error& e) {
        error = e.what();
    }
    const std::string head = "(allowed: one of ";
    REQUIRE(error.find(head) != std::string::npos);
    const auto from = error.find(head) + head.size();
    const std::string parsed = error.substr(from, error.rfind(')') - from);
    // The documented list: the row of `model` in docs/scenes.md, its fourth column unquoted.
    std::ifstream doc(source / "docs/scenes.md");
    std::string row;
    while (std::getline(doc, row) && row.rfind("| `model` |", 0) != 0) {
    }
    std::istringstream cells(row);
    std::string cell;
    for (int k = 0; k < 5; ++k)
        std::getline(cells, cell, '|');
    std::string documented;
    for (const char c : cell)
        if (c != '`')
            documented += c;
    CHECK(" " + parsed + " " == documented);
}
