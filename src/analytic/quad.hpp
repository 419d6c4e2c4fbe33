// The quad-precision scalar of the analytic model: IEEE binary128 (113-bit
// significand, ε = 1.9e-34) through GCC's __float128 and libquadmath, as
// Boost.Multiprecision's float128. Measured on arm3's fast forward
// dynamics: 18.8 µs per call against 62 µs for cpp_bin_float_quad (the same
// format in software) and 0.36 µs for double (/tmp scratch benchmark;
// bench_analytic's BM_Reference* give the reference's cost per precision).
//
// Include this header only where quad is used: it brings in Eigen's
// NumTraits for Boost.Multiprecision and odeint's value-type trait for it.
#pragma once

#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/numeric/odeint/algebra/detail/extract_value_type.hpp>

namespace crossdyn::analytic {

using Quad = boost::multiprecision::float128;

}  // namespace crossdyn::analytic

// odeint walks a type's value_type chain to find its scalar; a
// Boost.Multiprecision number names itself as its value_type, so the walk
// never ends. Stop it at Quad.
namespace boost::numeric::odeint::detail {
template <>
struct extract_value_type<crossdyn::analytic::Quad, void> {
  typedef crossdyn::analytic::Quad type;
};
}  // namespace boost::numeric::odeint::detail
