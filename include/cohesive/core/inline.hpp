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
//
// Under AddressSanitizer (GCC's __SANITIZE_ADDRESS__, clang's __has_feature) both force nothing:
// COHESIVE_HOT_INLINE is plain `inline` and COHESIVE_FLATTEN empty. The code is instrumented all
// the same; only the inlining is left to the compiler. Flattened, each force-loop function holds
// the whole law with every inlined temporary's stack slot poisoned and unpoisoned
// (use-after-scope), and GCC 12 at -O2 took 285 s of CPU (user + sys, one job, CMakePresets.json's
// asan flags) to compile safire's engines_wet_b.cpp, against 23 s in Release. Without the
// attributes it takes 54 s; without flatten only, 84 s; keeping both with
// -fno-sanitize-address-use-after-scope, 108 s.

#if defined(__SANITIZE_ADDRESS__)
#define COHESIVE_DETAIL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COHESIVE_DETAIL_ASAN 1
#endif
#endif

#if defined(COHESIVE_DETAIL_ASAN)
#define COHESIVE_HOT_INLINE inline
#define COHESIVE_FLATTEN
#elif defined(__GNUC__) || defined(__clang__)
#define COHESIVE_HOT_INLINE [[gnu::always_inline]] inline
#define COHESIVE_FLATTEN [[gnu::flatten]]
#elif defined(_MSC_VER)
#define COHESIVE_HOT_INLINE __forceinline
#define COHESIVE_FLATTEN
#else
#define COHESIVE_HOT_INLINE inline
#define COHESIVE_FLATTEN
#endif
