// The data of the scheme as a user gives them, over any scalar: a segment (section 7) and the
// keyed poses of a spline.  (No construction here: the independent checker reads data too.)
#pragma once

#include "rmdf/numeric/vec3.hpp"

namespace rmdf {

/// The input of one segment (section 7): p = d o, the frames (o, u, v) with o = p/|p|,
/// and the initial direction of motion t_i.
template <class T> struct Segment { Vec3<T> p_i, u_i, v_i, p_f, u_f, v_f, t_i; };

/// One keyed camera pose: position p and image-plane axes u, v (o = p/|p|).
template <class T> struct Node { Vec3<T> p, u, v; };

}  // namespace rmdf
