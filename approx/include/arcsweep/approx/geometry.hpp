#pragma once
// Floating-point plane geometry for the approximation layer: vectors, affine maps, cubic Béziers.
//
// This is the one layer allowed to round (docs/design.md, "Exactness contract"): everything here is
// double arithmetic. What leaves the layer are kernel records (Segment, ArcRecord, CircleRecord)
// whose double coordinates are then taken as exact.
#include <algorithm>
#include <array>
#include <cmath>

#include <arcsweep/kernel/point.hpp>

namespace arcsweep::approx {

using Vec = Point;  ///< a displacement; same two doubles as a point

inline Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
inline Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
inline Vec operator-(Vec a) { return {-a.x, -a.y}; }
inline Vec operator*(double s, Vec a) { return {s * a.x, s * a.y}; }
inline double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec a) { return std::hypot(a.x, a.y); }
inline Vec perp(Vec a) { return {-a.y, a.x}; }  ///< a turned by +90 degrees
/// a / |a|; the zero vector stays zero.
inline Vec unit(Vec a) {
  const double n = norm(a);
  return n > 0 ? Vec{a.x / n, a.y / n} : Vec{0, 0};
}
/// (1-t) a + t b: exact at t = 0 and t = 1 (the seed's lerp, so split points hit the ends exactly).
inline Point lerp(Point a, Point b, double t) { return {(1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y}; }
inline bool is_finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// x' = a x + c y + e,  y' = b x + d y + f   (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Point apply(Point p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Vec apply_linear(Vec v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
  /// this ∘ m: first m, then this.
  Affine operator*(const Affine& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b, a * m.c + c * m.d, b * m.c + d * m.d,
            a * m.e + c * m.f + e, b * m.e + d * m.f + f};
  }
  double det() const { return a * d - b * c; }
  bool is_identity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
  /// Largest singular value of the linear part: no distance grows by more than this factor.
  double max_stretch() const {
    const double p = a * a + b * b + c * c + d * d, q = det();
    return std::sqrt((p + std::sqrt(std::max(0.0, p * p - 4 * q * q))) / 2);
  }
  /// Whether the linear part is a rotation/reflection times a uniform scale (circles stay circles),
  /// to a relative 1e-12 (the rounding of a rotate() transform).
  bool is_similarity() const {
    const double s2 = (a * a + b * b + c * c + d * d) / 2;
    if (!(s2 > 0)) return false;
    const double e1 = std::abs(a * a + b * b - c * c - d * d), e2 = std::abs(a * c + b * d);
    return e1 <= 1e-12 * s2 && e2 <= 1e-12 * s2;
  }
  /// Uniform scale factor of a similarity (sqrt |det|).
  double similarity_scale() const { return std::sqrt(std::abs(det())); }

  static Affine translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
  static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  static Affine rotate_deg(double deg);
  static Affine skew_x_deg(double deg) { return {1, 0, std::tan(deg * kPi / 180), 1, 0, 0}; }
  static Affine skew_y_deg(double deg) { return {1, std::tan(deg * kPi / 180), 0, 1, 0, 0}; }
  static constexpr double kPi = 3.14159265358979323846;
};

/// Rotation by a multiple of 90 degrees is exact (cos/sin 0, ±1), others are rounded.
inline Affine Affine::rotate_deg(double deg) {
  const double r = std::fmod(deg, 360.0);
  double c = 0, s = 0;
  if (r == 0) {
    c = 1;
  } else if (r == 90 || r == -270) {
    s = 1;
  } else if (r == 180 || r == -180) {
    c = -1;
  } else if (r == 270 || r == -90) {
    s = -1;
  } else {
    c = std::cos(r * kPi / 180);
    s = std::sin(r * kPi / 180);
  }
  return {c, s, -s, c, 0, 0};
}

/// A cubic Bézier curve B(t) = sum C(3,i) (1-t)^(3-i) t^i p[i], t in [0, 1].
struct Cubic {
  std::array<Point, 4> p;

  Point eval(double t) const {
    const Point a = lerp(p[0], p[1], t), b = lerp(p[1], p[2], t), c = lerp(p[2], p[3], t);
    return lerp(lerp(a, b, t), lerp(b, c, t), t);
  }
  /// B'(t) = 3 sum C(2,i) ... (p[i+1] - p[i]).
  Vec derivative(double t) const {
    const Vec d0 = p[1] - p[0], d1 = p[2] - p[1], d2 = p[3] - p[2];
    const double s = 1 - t;
    return 3 * Vec{s * s * d0.x + 2 * s * t * d1.x + t * t * d2.x, s * s * d0.y + 2 * s * t * d1.y + t * t * d2.y};
  }
  Vec second_derivative(double t) const {
    const Vec e0 = p[2] - 2 * Vec{p[1].x, p[1].y} + p[0], e1 = p[3] - 2 * Vec{p[2].x, p[2].y} + p[1];
    return 6 * lerp(e0, e1, t);
  }
  Vec third_derivative() const { return 6 * (p[3] - 3 * Vec{p[2].x, p[2].y} + 3 * Vec{p[1].x, p[1].y} - p[0]); }

  /// The piece over [t0, t1] (0 <= t0 < t1 <= 1), reparametrised to [0, 1], by de Casteljau.
  Cubic sub(double t0, double t1) const;
  /// Largest |coordinate| of the control points (the scale for rounding margins).
  double magnitude() const;
};

inline Cubic Cubic::sub(double t0, double t1) const {
  auto split_right = [](const Cubic& c, double t) {  // piece over [t, 1]
    const Point a = lerp(c.p[0], c.p[1], t), b = lerp(c.p[1], c.p[2], t), d = lerp(c.p[2], c.p[3], t);
    const Point ab = lerp(a, b, t), bd = lerp(b, d, t);
    return Cubic{{lerp(ab, bd, t), bd, d, c.p[3]}};
  };
  auto split_left = [](const Cubic& c, double t) {  // piece over [0, t]
    const Point a = lerp(c.p[0], c.p[1], t), b = lerp(c.p[1], c.p[2], t), d = lerp(c.p[2], c.p[3], t);
    const Point ab = lerp(a, b, t), bd = lerp(b, d, t);
    return Cubic{{c.p[0], a, ab, lerp(ab, bd, t)}};
  };
  Cubic c = *this;
  if (t1 < 1) c = split_left(c, t1);
  if (t0 > 0) c = split_right(c, t0 / t1);
  return c;
}

inline double Cubic::magnitude() const {
  double m = 0;
  for (const Point& q : p) m = std::max({m, std::abs(q.x), std::abs(q.y)});
  return m;
}

}  // namespace arcsweep::approx
