// The engines of the wet laws in the odd slots (Mikami's regressions and Rabinovich's force),
// 2D and 3D, compiled once (engine_instances.hpp).

#include "engine_instances.hpp"

namespace safire {
SAFIRE_WET_LAWS_B(SAFIRE_INSTANTIATE_ENGINES)
} // namespace safire
