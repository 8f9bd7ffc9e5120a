// NADIR_VECTOR_CLONES: compiles a hot loop twice, for AVX2 and for the base
// x86-64 instruction set, and picks one when the program loads (GCC function
// multi-versioning). AVX2 only, never FMA: every clone rounds exactly as the
// plain code does, so results do not depend on the machine.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define NADIR_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define NADIR_VECTOR_CLONES
#endif
