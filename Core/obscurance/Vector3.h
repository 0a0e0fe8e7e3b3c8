// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Vector3.h
 * @brief  A 3-vector of doubles: directions and spacings in the core.
 *
 * The operations are those the directions, the line geometry and the phantoms need, each
 * written as GLM writes it (the library used before the core), so that the results are the
 * same bits: Normalize multiplies by 1 / sqrt(dot), Dot adds the products left to right.
 */
#ifndef obscurance_Vector3_h
#define obscurance_Vector3_h

#include <cmath>

namespace obscurance
{
struct Vector3
{
  double x = 0.0, y = 0.0, z = 0.0;

  Vector3() = default;
  /// All three components `s` (GLM's scalar constructor).
  explicit Vector3(double s)
    : x(s)
    , y(s)
    , z(s)
  {
  }
  Vector3(double x_, double y_, double z_)
    : x(x_)
    , y(y_)
    , z(z_)
  {
  }

  double operator[](int i) const { return i == 0 ? this->x : (i == 1 ? this->y : this->z); }
  double& operator[](int i) { return i == 0 ? this->x : (i == 1 ? this->y : this->z); }

  Vector3 operator-() const { return { -this->x, -this->y, -this->z }; }
  Vector3 operator+(const Vector3& o) const
  {
    return { this->x + o.x, this->y + o.y, this->z + o.z };
  }
  Vector3 operator-(const Vector3& o) const
  {
    return { this->x - o.x, this->y - o.y, this->z - o.z };
  }
  /// Component by component (a direction in voxel units: direction / spacing).
  Vector3 operator/(const Vector3& o) const
  {
    return { this->x / o.x, this->y / o.y, this->z / o.z };
  }
  Vector3 operator*(double s) const { return { this->x * s, this->y * s, this->z * s }; }
};

inline Vector3 operator*(double s, const Vector3& v)
{
  return { s * v.x, s * v.y, s * v.z };
}

/// GLM's cross product, term for term.
inline Vector3 Cross(const Vector3& a, const Vector3& b)
{
  return { a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y };
}

inline double Dot(const Vector3& a, const Vector3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline double Length(const Vector3& v)
{
  return std::sqrt(Dot(v, v));
}

inline double Distance(const Vector3& a, const Vector3& b)
{
  return Length(b - a);
}

inline Vector3 Normalize(const Vector3& v)
{
  return v * (1.0 / std::sqrt(Dot(v, v)));
}
} // namespace obscurance

#endif
