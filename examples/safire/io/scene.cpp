// Scene loading: every key validated, unknown keys rejected, [gas] handed on unread.

#include "scene.hpp"

#include "../../common/liquid_models.hpp"
#include "../dem/laws.hpp"
#include "scene_table.hpp"

#include <cohesive/bridge/liquid/liquid_film.hpp>
#include <cohesive/bridge/solid/neck_force.hpp>
#include <cohesive/core/material.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

namespace safire {

double Scene::particle_mass() const {
    return cohesive::sphere_mass(particle_radius(), density);
}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The file's top-level table [name], or null when absent.
const toml::table* top_table(const toml::table& root, const std::string& name,
                             const std::filesystem::path& file) {
    const toml::node* n = root.get(name);
    if (n && !n->is_table())
        throw scene_error(file.string() + ": " + name + " = " + shown(*n) +
                          " is invalid (allowed: a table [" + name + "])");
    return n ? n->as_table() : nullptr;
}

// [contact.liquid] or [contact.sintering] (not both); either asks for law = "linear", the
// thesis' spring (a sintered bond's tensile spring is the contact's k_n, 3.5.1 assumption 1).
void read_bridges(const TableReader& contact, const std::filesystem::path& file, Scene& s) {
    const toml::table* liquid = contact.table("liquid");
    const toml::table* sintering = contact.table("sintering");
    if (liquid && sintering)
        contact.fail("sintering", *contact.node("sintering"),
                     "absent when [contact.liquid] is given: one bridge kind per scene");
    if ((liquid || sintering) && s.law != LawKind::linear)
        contact.fail("law", *contact.node("law"),
                     std::string("\"linear\" with [contact.") + (liquid ? "liquid" : "sintering") +
                         "] (the thesis' spring)");
    if (liquid) {
        s.bridge = BridgeKind::liquid;
        TableReader t(
            liquid, "contact.liquid", file,
            {"model", "volume_hat", "contact_angle", "surface_tension", "half_bridges", "walls"});
        s.liquid.model = t.choice(
            "model", "table", cohesive_examples::liquid_model_names<cohesive_examples::engine>());
        s.liquid.volume_hat = t.number("volume_hat", std::nullopt, 0.0, 1.0, true, "(V / r^3)");
        s.liquid.contact_angle =
            t.number("contact_angle", 0.0, 0.0, 90.0, false, "deg") * std::numbers::pi / 180.0;
        s.liquid.surface_tension = t.number("surface_tension", 72.75e-3, 0.0, inf, true, "N/m");
        s.liquid.half_bridges = static_cast<int>(t.integer(
            "half_bridges",
            s.dimension == 2 ? cohesive::half_bridges_2d : cohesive::half_bridges_3d, 1, 64));
        s.liquid.wet_walls = t.choice("walls", "wet", {"wet", "dry"}) == "wet";
    }
    if (sintering) {
        s.bridge = BridgeKind::solid;
        TableReader t(sintering, "contact.sintering", file,
                      {"material", "temperature", "start", "normal_strength", "shear_strength",
                       "asperities", "asperity_radius", "collision_time", "bond_friction",
                       "walls"});
        t.choice("material", "iron", {"iron"});
        s.sintering.temperature = t.number("temperature", std::nullopt, 0.0, inf, true, "K");
        s.sintering.start = t.number("start", 0.0, 0.0, inf, false, "s");
        s.sintering.bond_friction = t.number("bond_friction", 0.0, 0.0, inf, false, "");
        s.sintering.normal_strength =
            t.number("normal_strength", cohesive::iron_neck_strength, 0.0, inf, true, "Pa");
        s.sintering.shear_strength =
            t.number("shear_strength", cohesive::iron_neck_strength, 0.0, inf, true, "Pa");
        s.sintering.asperities = static_cast<int>(t.integer("asperities", 9, 0, 1000));
        s.sintering.asperity_radius = t.number("asperity_radius", 10e-6, 0.0, inf, true, "m");
        s.sintering.real_collision_time =
            t.choice("collision_time", "real", {"real", "dem"}) == "real";
        s.sintering.walls = t.choice("walls", "inert", {"inert", "sinter"}) == "sinter";
    }
}

Scene read(const toml::table& root, const std::filesystem::path& file) {
    Scene s;
    s.file = file;
    const std::set<std::string> tables{"bed",    "particles", "contact", "time",
                                       "settle", "run",       "output",  "gas"};
    for (const auto& [k, v] : root)
        if (!tables.count(std::string(k.str())))
            throw scene_error(file.string() + ": unknown table or key '" + std::string(k.str()) +
                              "' (allowed: [bed], [particles], [contact], [time], [settle], "
                              "[run], [output], [gas])");

    TableReader bed(top_table(root, "bed", file), "bed", file,
                    {"dimension", "width", "depth", "height"});
    s.dimension = static_cast<int>(bed.integer("dimension", std::nullopt, 2, 3));
    s.width = bed.number("width", std::nullopt, 0.0, inf, true, "m");
    s.height = bed.number("height", std::nullopt, 0.0, inf, true, "m");
    if (s.dimension == 3)
        s.depth = bed.number("depth", std::nullopt, 0.0, inf, true, "m");
    else
        bed.forbid("depth", "a 2D bed is one particle thick");

    TableReader particles(top_table(root, "particles", file), "particles", file,
                          {"count", "diameter", "density"});
    s.count = particles.integer("count", std::nullopt, 1, 100'000'000);
    s.diameter = particles.number("diameter", std::nullopt, 0.0, inf, true, "m");
    s.density = particles.number("density", std::nullopt, 0.0, inf, true, "kg/m^3");

    TableReader contact(top_table(root, "contact", file), "contact", file,
                        {"law", "stiffness", "tangential_stiffness", "youngs_modulus",
                         "poisson_ratio", "restitution", "friction", "overlap_guard", "liquid",
                         "sintering"});
    const std::string law = contact.choice("law", "linear", {"linear", "hertz"});
    s.law = law == "hertz" ? LawKind::hertz : LawKind::linear;
    s.restitution = contact.number("restitution", std::nullopt, 0.0, 1.0, true, "");
    s.friction = contact.number("friction", std::nullopt, 0.0, inf, false, "");
    s.overlap_guard = contact.number("overlap_guard", 0.1, 0.0, 1.0, true, "of d_p");
    if (s.law == LawKind::linear) {
        s.stiffness = contact.number("stiffness", std::nullopt, 0.0, inf, true, "N/m");
        s.tangential_stiffness =
            contact.number("tangential_stiffness", s.stiffness, 0.0, inf, true, "N/m");
        contact.forbid("youngs_modulus", "only for law = \"hertz\"");
        contact.forbid("poisson_ratio", "only for law = \"hertz\"");
    } else {
        s.youngs_modulus = contact.number("youngs_modulus", std::nullopt, 0.0, inf, true, "Pa");
        s.poisson_ratio = contact.number("poisson_ratio", std::nullopt, -1.0, 0.4999999, true, "");
        contact.forbid("stiffness", "only for law = \"linear\"");
        contact.forbid("tangential_stiffness", "only for law = \"linear\"");
    }
    read_bridges(contact, file, s);

    TableReader time(top_table(root, "time", file), "time", file,
                     {"step", "accept_unstable_step", "gravity", "impact_speed"});
    s.gravity = time.number("gravity", 9.81, 0.0, inf, false, "m/s^2");
    s.impact_speed = time.number("impact_speed", 1.0, 0.0, inf, true, "m/s");
    s.accept_unstable_step = time.boolean("accept_unstable_step", false);
    const bool step_given = time.present("step");
    const double step = time.number("step", 0.0, 0.0, inf, true, "s");

    // The laws are built for the stable step and to check [contact] against the library (a
    // model's range, the printed regression's bound), so that a refusal names the scene.
    s.stable_step = stable_step(make_laws(s), s);
    s.step = step_given ? step : s.stable_step;
    if (s.step > s.stable_step) {
        std::ostringstream m;
        m.precision(4);
        m << "time.step = " << s.step << " s is above the stable step " << s.stable_step
          << " s (1/5 of a pair's contact duration with the reduced mass m/2)";
        if (!s.accept_unstable_step)
            throw scene_error(file.string() + ": " + m.str() +
                              " (allowed: <= the stable step, or set time.accept_unstable_step "
                              "= true to run it anyway)");
        s.warnings.push_back(m.str() + "; accepted by time.accept_unstable_step");
    }

    TableReader settle(top_table(root, "settle", file), "settle", file,
                       {"duration", "seed", "spacing", "speed"});
    s.settle_duration = settle.number("duration", 0.5, 0.0, inf, true, "s");
    s.seed = static_cast<std::uint64_t>(
        settle.integer("seed", 1, 0, std::numeric_limits<std::int32_t>::max()));
    s.insertion_spacing = settle.number("spacing", 1.2, 1.0, 10.0, true, "x d_p");
    s.insertion_speed = settle.number("speed", 0.1, 0.0, inf, false, "m/s");

    TableReader run(top_table(root, "run", file), "run", file, {"duration", "skin", "sort_every"});
    s.duration = run.number("duration", 1.0, 0.0, inf, true, "s");
    s.skin_fraction = run.number("skin", s.dimension == 2 ? 0.5 : 0.3, 0.0, 10.0, true, "x d_p");
    s.sort_every = static_cast<int>(
        run.integer("sort_every", s.sort_every, 0, std::numeric_limits<std::int32_t>::max()));

    TableReader output(top_table(root, "output", file), "output", file,
                       {"directory", "vtk_every", "csv_every", "png_every", "checkpoint_every"});
    s.output_directory = output.text("directory", "safire-out/" + file.stem().string());
    s.vtk_every = output.number("vtk_every", 0.0, 0.0, inf, false, "s (0 = never)");
    s.csv_every = output.number("csv_every", 0.0, 0.0, inf, false, "s (0 = never)");
    s.png_every = output.number("png_every", 0.0, 0.0, inf, false, "s (0 = never)");
    s.checkpoint_every = output.number("checkpoint_every", 0.0, 0.0, inf, false, "s (0 = never)");

    if (const toml::table* gas = top_table(root, "gas", file))
        s.gas = *gas;

    // The particles must fit the insertion lattice (checked here, not mid-run).
    const double pitch = s.insertion_spacing * s.diameter;
    const auto across = [&](double length) {
        return std::floor(length / pitch);
    };
    const double capacity =
        across(s.width) * across(s.height) * (s.dimension == 3 ? across(s.depth) : 1.0);
    if (static_cast<double>(s.count) > capacity)
        throw scene_error(file.string() + ": particles.count = " + std::to_string(s.count) +
                          " is invalid (allowed: at most " +
                          std::to_string(static_cast<long>(capacity)) +
                          " particles fit the box on the insertion lattice of pitch "
                          "settle.spacing x d_p)");
    if (s.dimension == 2 && s.width < s.diameter)
        throw scene_error(file.string() + ": bed.width is narrower than one particle");
    return s;
}

} // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& file) {
    toml::table root;
    try {
        root = toml::parse(text, file.string());
    } catch (const toml::parse_error& e) {
        std::ostringstream m;
        m << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
          << e.description();
        throw scene_error(m.str());
    }
    try {
        return read(root, file);
    } catch (const cohesive::invalid_parameter& e) {
        throw scene_error(file.string() + ": [contact] " + e.what());
    }
}

Scene load_scene(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in)
        throw scene_error("cannot read scene file '" + file.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_scene(text.str(), file);
}

} // namespace safire
