#pragma once
// Scene tables of the thesis' glass beads (Mikami 1998, Table 3.1: 1 mm, 2650 kg/m^3,
// k = 800 N/m, e = 0.9, mu = 0.3), shared by the safire tests.

#include <string>

namespace safire_test {

// The [particles] and [contact] tables for count beads.
inline std::string thesis_particles(int count) {
    return "[particles]\ncount = " + std::to_string(count) + R"(
diameter = 1.0e-3
density = 2650.0
[contact]
stiffness = 800.0
restitution = 0.9
friction = 0.3
)";
}

// 300 beads in a 3D box of 8 x 8 x 20 mm, inserted at up to 0.3 m/s: contacts form and part
// from the first steps. No [run] table: a test may add one.
inline std::string small_3d_bed() {
    return "[bed]\ndimension = 3\nwidth = 0.008\ndepth = 0.008\nheight = 0.02\n" +
           thesis_particles(300) + "[settle]\nspeed = 0.3\n";
}

} // namespace safire_test
