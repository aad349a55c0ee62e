// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Products that stay products. The codec is bit-exact: the encoder's predictions and the
// decoder's must agree to the last bit, also when the two were compiled apart, by another
// compiler or with other flags (the package is header-only: the consumer compiles the decoder).
// IEEE-754 double addition, multiplication, division and square root are exactly rounded
// everywhere; what a compiler may change is a product followed by a sum, fused into one
// multiply-add (GCC in its GNU modes and Clang at -ffp-contract=fast, on any FMA target, e.g.
// -march=native), which rounds once instead of twice. Every product of the prediction and
// reconstruction paths goes through `rounded_product()`, whose result the compiler cannot fuse,
// so the decoded values do not depend on -ffp-contract, -march or the optimisation level.
// What is assumed, and what is refused at compile time: the manual, Codec chapter,
// "Compiler flags: bit-exact prediction".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ROUNDED_ARITHMETIC_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ROUNDED_ARITHMETIC_H

#include <cfloat>
#include <limits>

// What cannot be made exact from inside a header is refused where it can be seen:
// value-changing optimisations, and doubles evaluated in a wider format (x87 without SSE2).
#if defined(__FAST_MATH__) || defined(_M_FP_FAST)
#error "Mesh_sequence_compression: -ffast-math / -Ofast (MSVC: /fp:fast) reorders the codec's arithmetic; streams would not decode exactly. Compile the translation units that include the codec without it."
#endif
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && FLT_EVAL_METHOD != -1
#error "Mesh_sequence_compression: doubles are evaluated in a wider format here (FLT_EVAL_METHOD != 0, e.g. x87 without -mfpmath=sse); the codec needs IEEE-754 double arithmetic."
#endif
static_assert(std::numeric_limits<double>::is_iec559, "Mesh_sequence_compression needs IEEE-754 double");

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// `a * b` rounded to the nearest double, never fused with a neighbouring sum into a
/// multiply-add: the empty assembly statement makes the rounded product a value the optimiser
/// must take as it is (it costs no instruction; it only keeps the product out of an FMA).
inline double rounded_product(double a, double b)
{
  double p = a * b;
#if defined(__GNUC__) && (defined(__x86_64__) || (defined(__i386__) && defined(__SSE2_MATH__)))
  __asm__("" : "+x"(p));
#elif defined(__GNUC__) && (defined(__aarch64__) || defined(__arm__))
  __asm__("" : "+w"(p));
#elif defined(__GNUC__)
  __asm__("" : "+m"(p));
#else
  // no inline assembly (MSVC): a volatile round trip
  volatile double q = p;
  p = q;
#endif
  return p;
}

/// `a[0] b[0] + a[1] b[1] + a[2] b[2]`, summed left to right, each product rounded.
inline double rounded_dot3(const double* a, double b0, double b1, double b2)
{
  return (rounded_product(a[0], b0) + rounded_product(a[1], b1)) + rounded_product(a[2], b2);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_ROUNDED_ARITHMETIC_H
