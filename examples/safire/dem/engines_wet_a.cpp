// The engines of the wet laws in the even slots (the table's, Willett's and the toroidal
// force's), 2D and 3D, compiled once (engine_instances.hpp).

#include "engine_instances.hpp"

namespace safire {
SAFIRE_WET_LAWS_A(SAFIRE_INSTANTIATE_ENGINES)
} // namespace safire
