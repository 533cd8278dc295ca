// Small helpers shared by the step modules' report lines.
#pragma once

#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace pfem
{
  using namespace dealii;

  /// A component of a vector smaller than this times its largest
  /// component is printed as 0: below the solvers' tolerances (Newton
  /// 1e-8 relative) it is round-off, and it differs between runs on 1 and 2
  /// ranks. The expected outputs of the tests then compare every printed
  /// number relatively (tests/numdiff.in).
  constexpr double printed_round_off = 1e-10;

  /// "(x, y[, z])" with 8 significant digits, round-off components as 0.
  template <int dim>
  std::string
    format_vector(const Tensor<1, dim> &v)
  {
    double largest = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      largest = std::max(largest, std::abs(v[d]));
    std::ostringstream s;
    s << std::setprecision(8) << "(";
    for (unsigned int d = 0; d < dim; ++d)
      s << (d ? ", " : "")
        << (std::abs(v[d]) <= printed_round_off * largest ? 0. : v[d]);
    s << ")";
    return s.str();
  }

  /// The column-name suffix of axis d: 'x', 'y', 'z'.
  inline char
    axis_name(const unsigned int d)
  {
    return "xyz"[d];
  }
} // namespace pfem
