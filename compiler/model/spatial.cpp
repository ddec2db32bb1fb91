#include "compiler/model/spatial.h"

#include "compiler/model/rotation.h"

namespace sinew::spatial {

using GiNaC::ex;
using GiNaC::matrix;

Vec cross(const Vec& a, const Vec& b) { return cross3(a, b); }

ex dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

namespace {

Vec plus(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec times(const ex& k, const Vec& a) { return {k * a[0], k * a[1], k * a[2]}; }

}  // namespace

Inertia body_inertia(const ex& mass, const Vec& com, const matrix& inertia_com) {
  Inertia in;
  in.m = mass;
  in.h = times(mass, com);
  const ex c2 = dot(com, com);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      in.I(i, j) = inertia_com(i, j) + mass * ((i == j ? c2 : ex(0)) - com[i] * com[j]);
  return in;
}

Motion to_child(const Pose& x, const Motion& parent) {
  return {mul_transposed(x.R, parent.w), mul_transposed(x.R, plus(parent.v, cross(parent.w, x.p)))};
}

Force to_parent(const Pose& x, const Force& child) {
  const Vec f = mul(x.R, child.f);
  return {plus(mul(x.R, child.n), cross(x.p, f)), f};
}

Inertia to_parent(const Pose& x, const Inertia& child) {
  Inertia out;
  out.m = child.m;
  const Vec h = mul(x.R, child.h);
  out.h = plus(h, times(child.m, x.p));
  const matrix rot = x.R.mul(child.I).mul(x.R.transpose());
  const ex p2 = dot(x.p, x.p), ph = 2 * dot(x.p, h);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      out.I(i, j) = rot(i, j) + child.m * ((i == j ? p2 : ex(0)) - x.p[i] * x.p[j]) +
                    (i == j ? ph : ex(0)) - h[i] * x.p[j] - x.p[i] * h[j];
  return out;
}

Inertia translate_to_parent(const Vec& p, const Vec& pm, const ex& p2, const ex& pm_h,
                            const Inertia& child) {
  Inertia out;
  out.m = child.m;
  const Vec& h = child.h;
  out.h = plus(h, times(child.m, p));
  const ex ph = 2 * pm_h;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      out.I(i, j) = child.I(i, j) + child.m * ((i == j ? p2 : ex(0)) - pm[i] * pm[j]) +
                    (i == j ? ph : ex(0)) - h[i] * pm[j] - pm[i] * h[j];
  return out;
}

Inertia sum(const Inertia& a, const Inertia& b) {
  Inertia s;
  s.m = a.m + b.m;
  s.h = plus(a.h, b.h);
  s.I = a.I.add(b.I);
  return s;
}

Motion sum(const Motion& a, const Motion& b) { return {plus(a.w, b.w), plus(a.v, b.v)}; }
Force sum(const Force& a, const Force& b) { return {plus(a.n, b.n), plus(a.f, b.f)}; }

Force apply(const Inertia& in, const Motion& m) {
  return {plus(mul(in.I, m.w), cross(in.h, m.v)), plus(times(in.m, m.v), cross(m.w, in.h))};
}

Motion cross(const Motion& a, const Motion& b) {
  return {cross(a.w, b.w), plus(cross(a.w, b.v), cross(a.v, b.w))};
}

Force cross(const Motion& a, const Force& f) {
  return {plus(cross(a.w, f.n), cross(a.v, f.f)), cross(a.w, f.f)};
}

ex dot(const Motion& m, const Force& f) { return dot(m.w, f.n) + dot(m.v, f.f); }

}  // namespace sinew::spatial
