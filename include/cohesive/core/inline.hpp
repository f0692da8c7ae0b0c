#pragma once
// COHESIVE_HOT_INLINE: for the few functions of the per-contact hot path (sphere_sphere(),
// sphere_wall(), a law's interact() and its parts' respond()). Compilers' size heuristics leave
// them out of line, which costs the caller the inlined code's dead-code elimination (energies it
// does not read) and a return of the responses through memory; forcing them inline makes a composed
// law cost what a hand-written kernel does (bench/dry_laws.cpp).
//
// COHESIVE_FLATTEN: for a DEM code's own per-contact function (one slot of its force loop).
// Every call inside it is inlined, down to Eigen's operators, where the compiler's size limits
// would leave small callees out of line (safire's 3D dry bed: 6.6 % fewer instructions per
// step). A file that instantiates many laws can still reach GCC's limit on the growth of the
// whole file (--param inline-unit-growth, 40 % by default); safire raises it for its engines
// (cmake/SafireEngines.cmake).

#if defined(__GNUC__) || defined(__clang__)
#define COHESIVE_HOT_INLINE [[gnu::always_inline]] inline
#define COHESIVE_FLATTEN [[gnu::flatten]]
#elif defined(_MSC_VER)
#define COHESIVE_HOT_INLINE __forceinline
#define COHESIVE_FLATTEN
#else
#define COHESIVE_HOT_INLINE inline
#define COHESIVE_FLATTEN
#endif
