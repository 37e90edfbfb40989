// A 3-vector of any number type the contact law runs on (lanes.hpp), with the operations the
// law needs. On double its arithmetic is Eigen's for Vector3d, sum for sum, in the same order
// (a dot product is x0 y0 + (x1 y1 + x2 y2), as Eigen's unrolled reduction), so the law
// written on Vec3 gives the bits it gave written on Eigen.
#pragma once

#include <Eigen/Core>

#include "suffusion/dem/lanes.hpp"

namespace suffusion::dem {

template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T>
inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
inline Vec3<T> operator*(const T& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
inline Vec3<T> operator/(const Vec3<T>& a, const T& s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + (a.y * b.y + a.z * b.z);
}
template <class T>
inline T squared_norm(const Vec3<T>& a) {
  return dot(a, a);
}
template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class Mask>
inline Vec3<T> select(const Mask& mask, const Vec3<T>& a, const Vec3<T>& b) {
  return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}

inline Vec3<double> vec3(const Eigen::Vector3d& a) { return {a.x(), a.y(), a.z()}; }
inline Eigen::Vector3d eigen(const Vec3<double>& a) { return {a.x, a.y, a.z}; }

// W contacts' vectors in the lanes of one (value(l): lane l's), and lane `lane` of one back.
template <int W, class Value>
[[gnu::always_inline]] inline Vec3<Lanes<W>> lanes_of(const Value& value) {
  Vec3<Lanes<W>> out;
  for (int l = 0; l < W; ++l) {
    const Eigen::Vector3d& a = value(l);
    out.x.v[l] = a.x();
    out.y.v[l] = a.y();
    out.z.v[l] = a.z();
  }
  return out;
}
template <int W>
inline Eigen::Vector3d lane(const Vec3<Lanes<W>>& a, int lane) {
  return {a.x[lane], a.y[lane], a.z[lane]};
}

}  // namespace suffusion::dem
