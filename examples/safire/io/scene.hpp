#pragma once
// A safire scene: the bed, particles, contact law, time step, settling and outputs, read from a
// TOML file. Every key is validated (an error names the key, the value and what is allowed) and
// unknown keys are rejected. The [gas] table is not read here: it is handed, raw, to the gas
// phase, which validates it.

#include "../dem/errors.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace safire {

enum class LawKind { linear, hertz };

// What the contacts carry besides the dry law: nothing, a liquid bridge (Mikami 1998, 3.4) or a
// sintered neck (3.5).
enum class BridgeKind { none, liquid, solid };

// [contact.liquid]: pendular bridges from particle films (Mikami 1998, 3.4.1).
struct LiquidSettings {
    // The force model: a name of examples/common/liquid_models.hpp with an engine; the exact
    // Laplace-Young table by default.
    std::string model = "table";
    double volume_hat = 0.0;           // V^ = V / r^3 of a bridge of two full drops
    double contact_angle = 0.0;        // theta (rad); read in degrees
    double surface_tension = 72.75e-3; // gamma (N/m): water at 20 C (Mikami 1998, 2.2)
    int half_bridges = 0;              // n_k drops per film: 6 in 2D, 12 in 3D by default
    bool wet_walls = true;             // a wall gives a drop of its own (3.4.1, item 7)
};

// [contact.sintering]: iron necks growing at contacts (Mikami 1998, 3.5.1, Table 3.8).
struct SinteringSettings {
    double temperature = 0.0;        // (K)
    double start = 0.0;              // sintering starts this long into a run (s)
    double normal_strength = 0.0;    // sigma_n (Pa), Eq. 3.27
    double shear_strength = 0.0;     // sigma_t (Pa), Eq. 3.28
    int asperities = 9;              // necks per contact; 0: smooth spheres, one neck
    double asperity_radius = 10e-6;  // curvature radius of an asperity (m)
    bool real_collision_time = true; // credit collisions with the real modulus' duration
    double bond_friction = 0.0;      // mu: shear a neck carries without load (0: Eq. 3.28 as is)
    bool walls = false;              // walls and distributor sinter to the particles too
};

struct Scene {
    std::filesystem::path file; // where it was read from ("" for a scene built in code)

    // [bed]: the box; x is the width, the last axis points up (y in 2D, z in 3D).
    int dimension = 2;
    double width = 0.0;  // (m)
    double depth = 0.0;  // (m), 3D only; a 2D bed is one particle thick
    double height = 0.0; // (m)

    // [particles]
    long count = 0;
    double diameter = 0.0; // (m)
    double density = 0.0;  // (kg/m^3)

    // [contact]
    LawKind law = LawKind::linear;
    double stiffness = 0.0;            // k_n (N/m), linear
    double tangential_stiffness = 0.0; // k_t (N/m), linear; defaults to k_n
    double youngs_modulus = 0.0;       // (Pa), hertz
    double poisson_ratio = 0.0;        // hertz
    double restitution = 1.0;
    double friction = 0.0;
    double overlap_guard = 0.1; // fraction of d_p (Mikami 1998, 3.3.2)
    BridgeKind bridge = BridgeKind::none;
    LiquidSettings liquid;       // bridge == liquid
    SinteringSettings sintering; // bridge == solid

    // [time]
    double step = 0.0;        // the step used (s)
    double stable_step = 0.0; // 1/5 of the pair's contact duration, reduced mass m/2 (s)
    bool accept_unstable_step = false;
    double gravity = 9.81;     // (m/s^2), along -up
    double impact_speed = 1.0; // approach speed for a Hertzian contact duration (m/s)

    // [settle]: random insertion and settling without gas (Mikami 1998, 3.2.3)
    double settle_duration = 0.5; // (s)
    std::uint64_t seed = 1;
    double insertion_spacing = 1.2; // lattice pitch / d_p of the jittered insertion
    double insertion_speed = 0.1;   // amplitude of the random initial velocities (m/s)

    // [run]
    double duration = 1.0; // simulated time of a run (s)
    // Verlet skin / d_p, beyond the law's reach. Results do not depend on it, only the speed.
    // A scene file's default is 0.5 in 2D and 0.3 in 3D (scene.cpp), the fastest of 0.1-0.8
    // for bubbling beds (docs/performance.md, "Engine design choices, measured"); a Scene
    // built in code starts at 0.3 whatever its dimension.
    double skin_fraction = 0.3;
    // Steps between renumberings of the particles along the cells (EngineConfig::sort_every;
    // 0 = never), LAMMPS's default interval. Results depend on it at the rounding level only.
    int sort_every = 1000;

    // [output]
    std::filesystem::path output_directory;
    double vtk_every = 0.0; // (s of simulated time); 0 = never
    double csv_every = 0.0;
    double png_every = 0.0;
    double checkpoint_every = 0.0;

    // [gas], unread: the gas phase validates it.
    std::optional<toml::table> gas;

    // Non-fatal remarks (an accepted unstable step): print them.
    std::vector<std::string> warnings;

    // The settled bed saved by `safire settle`, that later runs start from.
    std::filesystem::path bed_file() const { return output_directory / "settled.bed"; }
    // A run's checkpoint (output.checkpoint_every): the particles, and with gas the gas beside
    // them (io/gas_state.hpp). `safire dem` and `safire run` write these; `safire umf` adds the
    // prefix "umf_", so that a u_mf experiment and a run of one scene keep their own.
    std::filesystem::path checkpoint_file(const std::string& prefix = "") const {
        return output_directory / (prefix + "checkpoint.state");
    }
    std::filesystem::path gas_checkpoint_file(const std::string& prefix = "") const {
        return output_directory / (prefix + "gas_checkpoint.state");
    }
    double particle_radius() const { return 0.5 * diameter; }
    double particle_mass() const;
};

// Reads and validates a scene file; throws scene_error.
Scene load_scene(const std::filesystem::path& file);

// The same from TOML text (file only names the source in messages and resolves nothing).
Scene parse_scene(const std::string& text, const std::filesystem::path& file = "scene.toml");

} // namespace safire
