#pragma once
// Floating-point types of the engine. Every numerical class is a template on Real and is
// instantiated for double and long double (x87 80-bit, 64-bit mantissa): DESIGN.md section 2 shows
// that the paper's force balance of 1e-14 at N = 64-256 is out of reach in double.
#include <Eigen/Core>
#include <string>

namespace jamscope {

template <class Real>
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
template <class Real>
using Vec2 = Eigen::Matrix<Real, 2, 1>;
template <class Real>
using Mat2 = Eigen::Matrix<Real, 2, 2>;

enum class Precision { Double, LongDouble };

inline std::string toString(Precision p) {
    return p == Precision::Double ? "double" : "long";
}

/// Parses "double" or "long" (also "long-double"); throws BadInput otherwise.
Precision parsePrecision(const std::string& name);

template <class Real>
constexpr Precision precisionOf();
template <>
constexpr Precision precisionOf<double>() {
    return Precision::Double;
}
template <>
constexpr Precision precisionOf<long double>() {
    return Precision::LongDouble;
}

/// Calls f.template operator()<Real>() with Real matching the run-time precision.
template <class F>
decltype(auto) withPrecision(Precision p, F&& f) {
    if (p == Precision::LongDouble)
        return f(static_cast<long double>(0));
    return f(0.0);
}

} // namespace jamscope
