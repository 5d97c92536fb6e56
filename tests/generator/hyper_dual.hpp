// Hyper-dual numbers a + b e1 + c e2 + d e1e2 (e1^2 = e2^2 = 0): evaluating a
// function on them yields its first and second partial derivatives exactly, to
// rounding, with no step size. The tests use them as an oracle that shares no
// code with the symbolic differentiator.
#pragma once

#include <cmath>

namespace rumex::test {

struct HyperDual {
  double a = 0, b = 0, c = 0, d = 0;
  HyperDual() = default;
  HyperDual(double value) : a(value) {}  // NOLINT: constants mix in freely
  HyperDual(double a_, double b_, double c_, double d_) : a(a_), b(b_), c(c_), d(d_) {}
};

// f(x) for a function with value f0 and derivatives f1, f2 at x.a.
inline HyperDual lift(const HyperDual& x, double f0, double f1, double f2) {
  return {f0, f1 * x.b, f1 * x.c, f1 * x.d + f2 * x.b * x.c};
}

inline HyperDual operator+(const HyperDual& x, const HyperDual& y) { return {x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d}; }
inline HyperDual operator-(const HyperDual& x, const HyperDual& y) { return {x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d}; }
inline HyperDual operator-(const HyperDual& x) { return {-x.a, -x.b, -x.c, -x.d}; }
inline HyperDual operator*(const HyperDual& x, const HyperDual& y) {
  return {x.a * y.a, x.a * y.b + x.b * y.a, x.a * y.c + x.c * y.a, x.a * y.d + x.b * y.c + x.c * y.b + x.d * y.a};
}
inline HyperDual reciprocal(const HyperDual& y) { return lift(y, 1 / y.a, -1 / (y.a * y.a), 2 / (y.a * y.a * y.a)); }
inline HyperDual operator/(const HyperDual& x, const HyperDual& y) { return x * reciprocal(y); }

inline HyperDual sin(const HyperDual& x) { return lift(x, std::sin(x.a), std::cos(x.a), -std::sin(x.a)); }
inline HyperDual cos(const HyperDual& x) { return lift(x, std::cos(x.a), -std::sin(x.a), -std::cos(x.a)); }
inline HyperDual tan(const HyperDual& x) {
  const double t = std::tan(x.a);
  return lift(x, t, 1 + t * t, 2 * t * (1 + t * t));
}
inline HyperDual exp(const HyperDual& x) { const double e = std::exp(x.a); return lift(x, e, e, e); }
inline HyperDual log(const HyperDual& x) { return lift(x, std::log(x.a), 1 / x.a, -1 / (x.a * x.a)); }
inline HyperDual sqrt(const HyperDual& x) {
  const double s = std::sqrt(x.a);
  return lift(x, s, 0.5 / s, -0.25 / (s * x.a));
}
inline HyperDual tanh(const HyperDual& x) {
  const double t = std::tanh(x.a);
  return lift(x, t, 1 - t * t, -2 * t * (1 - t * t));
}
inline HyperDual square(const HyperDual& x) { return x * x; }
inline HyperDual pow(const HyperDual& x, int n) {
  return lift(x, std::pow(x.a, n), n * std::pow(x.a, n - 1), n * (n - 1) * std::pow(x.a, n - 2));
}
inline HyperDual atan2(const HyperDual& y, const HyperDual& x) {
  // atan2(y, x) = atan(y/x) + const where smooth; d atan(u) = u'/(1+u^2).
  const HyperDual u = y / x;
  const double v = 1 + u.a * u.a;
  HyperDual r = lift(u, 0.0, 1 / v, -2 * u.a / (v * v));
  r.a = std::atan2(y.a, x.a);
  return r;
}
inline HyperDual abs(const HyperDual& x) { return x.a < 0 ? -x : x; }
inline HyperDual fabs(const HyperDual& x) { return abs(x); }
inline bool operator<(const HyperDual& x, const HyperDual& y) { return x.a < y.a; }
inline bool operator<=(const HyperDual& x, const HyperDual& y) { return x.a <= y.a; }
inline bool operator>(const HyperDual& x, const HyperDual& y) { return x.a > y.a; }
inline bool operator>=(const HyperDual& x, const HyperDual& y) { return x.a >= y.a; }
inline bool equal(const HyperDual& x, const HyperDual& y) { return x.a == y.a; }
inline HyperDual select(bool condition, const HyperDual& t, const HyperDual& f) { return condition ? t : f; }
inline HyperDual min(const HyperDual& x, const HyperDual& y) { return x <= y ? x : y; }
inline HyperDual max(const HyperDual& x, const HyperDual& y) { return y <= x ? x : y; }

// sinc and its first two derivatives, written independently of the generator:
// Taylor series (to x^10) below |x| = 0.1, closed forms above.
inline HyperDual sinc(const HyperDual& x) {
  const double t = x.a;
  double s0, s1, s2;
  if (std::fabs(t) < 0.1) {
    const double t2 = t * t;
    s0 = 1 - t2 / 6 + t2 * t2 / 120 - t2 * t2 * t2 / 5040 + t2 * t2 * t2 * t2 / 362880;
    s1 = t * (-1.0 / 3 + t2 / 30 - t2 * t2 / 840 + t2 * t2 * t2 / 45360 - t2 * t2 * t2 * t2 / 3991680);
    s2 = -1.0 / 3 + t2 / 10 - t2 * t2 / 168 + t2 * t2 * t2 / 6480 - t2 * t2 * t2 * t2 * 90 / 39916800;
  } else {
    const double s = std::sin(t), c = std::cos(t);
    s0 = s / t;
    s1 = (t * c - s) / (t * t);
    s2 = ((2 - t * t) * s - 2 * t * c) / (t * t * t);
  }
  return lift(x, s0, s1, s2);
}

}  // namespace rumex::test
