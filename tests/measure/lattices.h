#pragma once
// Hand-built snapshots with known contact networks, for the measure tests.
#include <cmath>

#include "core/snapshot.h"

namespace granbox::test {

inline BodyState disk(int id, double x, double y, double r, BodyKind kind = BodyKind::small_grain) {
  BodyState b;
  b.id = id;
  b.kind = kind;
  b.radius = r;
  b.mass = 1.0;
  b.position = Vec2(x, y);
  return b;
}

inline ContactRecord contact(int i, int j, const Vec2& normal, double fn = 1.0, double ft = 0.0) {
  ContactRecord c;
  c.i = i;
  c.j = j;
  c.normal = normal.normalized();
  c.normal_force = fn;
  c.tangential_force = ft;
  return c;
}

// n x n disks of radius r touching on a square grid (spacing 2r, first centre at (r, r)),
// nearest-neighbour contacts, and wall contacts for the outer rows and columns, so that
// every disk has exactly 4 contacts.
inline Snapshot square_lattice(int n, double r) {
  Snapshot s;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s.bodies.push_back(disk(j * n + i, r + 2 * r * i, r + 2 * r * j, r));
  auto id = [n](int i, int j) { return j * n + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) s.contacts.push_back(contact(id(i, j), id(i + 1, j), {1, 0}));
      if (j + 1 < n) s.contacts.push_back(contact(id(i, j), id(i, j + 1), {0, 1}));
      if (i == 0) s.contacts.push_back(contact(id(i, j), wall_left, {-1, 0}));
      if (i == n - 1) s.contacts.push_back(contact(id(i, j), wall_right, {1, 0}));
      if (j == 0) s.contacts.push_back(contact(id(i, j), wall_bottom, {0, -1}));
      if (j == n - 1) s.contacts.push_back(contact(id(i, j), wall_top, {0, 1}));
    }
  return s;
}

// A periodic triangular lattice of nx x ny disks (ny even): every disk has 6 contacts, at
// 0, 60 and 120 degrees and their opposites.
inline Snapshot hexagonal_lattice(int nx, int ny, double r) {
  Snapshot s;
  const double h = std::sqrt(3.0) * r;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.bodies.push_back(disk(j * nx + i, r + 2 * r * i + (j % 2) * r, r + h * j, r));
  auto id = [&](int i, int j) { return ((j + ny) % ny) * nx + (i + nx) % nx; };
  const double c = 0.5, sn = std::sqrt(3.0) / 2;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // Upper neighbours of (i, j): in an odd row shifted right by r.
      const int left_up = (j % 2) ? i : i - 1;
      s.contacts.push_back(contact(id(i, j), id(i + 1, j), {1, 0}));
      s.contacts.push_back(contact(id(i, j), id(left_up + 1, j + 1), {c, sn}));
      s.contacts.push_back(contact(id(i, j), id(left_up, j + 1), {-c, sn}));
    }
  return s;
}

}  // namespace granbox::test
