// Export of a camera motion to tools that play cameras: glTF 2.0 and CSV.
//
// Camera mapping (glTF 2.0, section "Cameras": a camera looks along its local -Z, with +Y
// up and +X right in the image): the camera node sits at rho(t) with local X = u,
// local Y = v, local Z = o, so it looks along -o, at the object at the origin, and u, v
// are its image-plane axes (u x v = o keeps the basis right-handed).
#pragma once

#include <string>
#include <vector>

#include "rmdf/numeric/quaternion.hpp"
#include "rmdf/numeric/spline.hpp"

namespace rmdf {

struct Keyframe {
    double time = 0;  ///< seconds
    double s = 0;     ///< global spline parameter in [0, segments]
    Vec3<double> position;
    Quat<double> rotation;  ///< unit quaternion (w, x, y, z) of the camera node
};

/// The unit quaternion of the rotation with columns (u, v, o).
Quat<double> camera_rotation(const Vec3<double>& u, const Vec3<double>& v, const Vec3<double>& o);

/// How a spline motion runs in time.  Node j is keyed at time key_time[j]; segment j, on
/// [T_j, T_j+1] with h_j = T_j+1 - T_j, runs its own parameter by the Moebius map
///     t = a_j s / ((1 - s) + a_j s),   s = (time - T_j) / h_j,
/// which keeps the curve and its rotation-minimizing frame (a reparametrization) and scales the
/// velocity at the segment's start by a_j and at its end by 1 / a_j.  The factors are chained so that
/// the velocity is continuous at every interior key (C1; then so is the angular velocity,
/// omega = o x o' for a rotation-minimizing directed frame): a_j a_j+1 = c_j with
/// c_j = |r_j'(1)| h_j+1 / (|r_j+1'(0)| h_j), the one free factor chosen to minimize sum (log a_j)^2
/// (docs/derivations.md, "C1 at the keys").
struct Motion_timing {
    std::vector<double> key_time;  ///< T_0 < T_1 < ... < T_n (seconds)
    std::vector<double> a;         ///< a_j per segment (1 for the plain linear map)
    std::string spacing;           ///< "given" (the nodes' times) or "chord-length" (over a duration)
};

/// The timing of a spline: the nodes' times when given (`times`, one per node), else the keys
/// spaced by chord length over `duration` from 0; the Moebius factors for C1 at every key (`c1`
/// false: every a_j = 1, the parameter linear in time within each segment).
Motion_timing key_timing(const std::vector<Spline_segment<double>>& sp, const std::vector<double>& times, double duration, bool c1 = true);

/// The pose and its time derivatives at `time` (clamped to [T_0, T_n]): velocity and o' per second.
/// At an interior key time the segment that starts there, or with `from_left` the one that ends
/// there (the two one-sided jets of a key).  `s_out`: the global parameter j + t.
Frame_jet<double> evaluate_timed(const std::vector<Spline_segment<double>>& sp, const Motion_timing& m, double time, double* s_out = nullptr,
                                 bool from_left = false);

/// Samples at every frame k / fps inside [T_0, T_n] and at every key time T_j (a key time within
/// 1e-9 s of a frame is that frame): each key's pose is in the file at its time.  Quaternion signs as
/// in keyframes() below.
std::vector<Keyframe> timed_keyframes(const std::vector<Spline_segment<double>>& sp, const Motion_timing& m, double fps);

/// The axes of a tool's world: glTF is +Y up; the input's scenes (Blender's, the examples' orbits)
/// are +Z up.  `z_up_to_y_up` maps (x, y, z) to (x, z, -y), positions and camera rotations alike.
void z_up_to_y_up(std::vector<Keyframe>& keys);

/// The most samples one exported file holds (a budget: a glTF of 10^7 keys took 4 GB to write; 10^6
/// is 69 minutes at 240 fps).
inline constexpr double max_frames = 1e6;

/// Keys at times k / fps for k = 0 .. round(fps * duration), the spline parameter
/// running uniformly in t (`by_arclength` false) or in arc length.  Quaternion signs
/// are chosen for continuity (each within 90 degrees of the previous).
std::vector<Keyframe> keyframes(const std::vector<Spline_segment<double>>& sp, double fps, double duration, bool by_arclength);

/// A .gltf file (JSON, buffer embedded as a base64 data URI) with one perspective
/// camera node animated by LINEAR translation and rotation samplers (written by tinygltf).
std::string to_gltf(const std::vector<Keyframe>& keys);
/// The same as a binary glTF (.glb).
std::string to_glb(const std::vector<Keyframe>& keys);
/// CSV: t,x,y,z,qw,qx,qy,qz with a header line.
std::string to_csv(const std::vector<Keyframe>& keys);

}  // namespace rmdf
