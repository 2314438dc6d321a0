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
    double time = 0;   ///< seconds
    double s = 0;      ///< global spline parameter in [0, segments]
    Vec3<double> position;
    Quat<double> rotation;  ///< unit quaternion (w, x, y, z) of the camera node
};

/// The unit quaternion of the rotation with columns (u, v, o).
Quat<double> camera_rotation(const Vec3<double>& u, const Vec3<double>& v, const Vec3<double>& o);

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
