// valueOf(x): the plain double value of a double or of any (nested) Jet.
//
// Templated code may branch on a value (a series near 0, the shorter arc of a quaternion),
// never on a derivative; this reads the value without knowing the Jet type, so core/ needs
// no Ceres header. A Jet-like type is anything with a member `a` holding its value.
//
//   if (jetddp::valueOf(t2) < 1e-10) { ...series... }
#pragma once

namespace jetddp {

// A double is its own value.
inline double valueOf(double x) { return x; }

// A Jet's value part, recursively for nested Jets.
template <class T>
double valueOf(const T& x) {
  return valueOf(x.a);
}

}  // namespace jetddp
