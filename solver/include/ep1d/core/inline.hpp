// ep1d/core/inline.hpp — inlining directives for the hot path (no physics here).
//
// EP1D_INLINE forces inlining of a small kernel into its sweep (GCC and Clang; the supported
// compilers). The sweeps are statically typed (dispatch once per sweep); forcing the Riemann solvers
// and the EOS helpers inline lets the compiler fold the compile-time choices and drop the outputs a
// sweep does not read (e.g. the diagnostic star states of RiemannResult in the scheme's face loop).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define EP1D_INLINE [[gnu::always_inline]] inline
#else
#define EP1D_INLINE inline
#endif
