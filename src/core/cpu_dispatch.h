#pragma once
// SWOOP_AVX2_CLONE before a function compiles it twice, for AVX2 and for plain
// x86-64, and the loader picks one by the CPU it runs on (function
// multi-versioning): wider vectors where a loop has them, one binary for every
// x86-64 machine. Empty on other targets and under Clang (14 cannot clone a
// member template).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SWOOP_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#else
#define SWOOP_AVX2_CLONE
#endif
