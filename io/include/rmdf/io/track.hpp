// `rmdf audit-track`: the roll of a camera track beyond the rotation-minimizing minimum.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/numeric/quaternion.hpp"

namespace rmdf {

/// One sample of a camera track: time, position, and the camera's orientation as the
/// unit quaternion of its node in the glTF convention (the camera looks along its local
/// -Z, image axes local +X right, +Y up).
struct Track_sample {
    double t = 0;
    Vec3<double> position;
    Quat<double> rotation;
    std::optional<Vec3<double>> target;  ///< the point imaged at this sample (glTF --target-node), if the track says
};

/// a / |a| for a finite a whose |a| may exceed the largest double: a = (1.7e308, 0, 1.7e308) has |a| = inf, and
/// a / |a| = 0 (the eighth red team: a camera there was "in view, 0 rad off axis"). Scaled by its largest component
/// first; the zero vector stays zero, a vector not finite gives NaN.
inline Vec3<double> direction_of(const Vec3<double>& a) {
    const double m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
    if (!(m > 0) || !std::isfinite(m)) return m == 0 ? a : Vec3<double>(NAN, NAN, NAN);
    const Vec3<double> b(a.x / m, a.y / m, a.z / m);  // the largest component +-1: |b| in [1, sqrt 3]
    return b / norm(b);
}

/// The most a track may hold: a file of 64 MiB (audit-track reads it whole), 1,000,000 samples
/// (11.5 hours at 24 fps) -- a bound on time and memory (about 2 s and 0.5 GB at the limit).
inline constexpr std::size_t max_track_bytes = std::size_t(64) << 20;
inline constexpr std::size_t max_track_samples = 1000000;
/// The deepest node a glTF track's camera or target may be (each sample composes the chain from the root).
inline constexpr std::size_t max_track_depth = 64;
/// The node transforms a glTF track's samples may compose: sample times times the animated nodes of the
/// camera's and the target's chains (8 animated parents through 1M samples; about 2 s).
inline constexpr std::size_t max_track_transforms = std::size_t(1) << 23;

/// Reads a track: "csv" (t,x,y,z,qw,qx,qy,qz, a header line), "json"
/// ({"samples": [{"t", "position": [x,y,z], "rotation": [w,x,y,z]}]}), or "gltf" (read_gltf_track:
/// .gltf or .glb).  \throws Input_error naming the field or line.
std::vector<Track_sample> read_track(const std::string& bytes, const std::string& format, const std::string& camera = "",
                                     const std::string& base_dir = "", const std::string& target_node = "",
                                     std::vector<std::string>* warnings = nullptr);
/// The camera track of a glTF 2.0 file (.gltf with embedded or separate buffers, or .glb): the
/// world transform of the camera node (`camera`: its name or its camera's; empty: the only
/// one) composed through its parents, sampled at every key time of every channel that moves
/// the node or a parent (LINEAR, STEP; CUBICSPLINE keys subdivided 16 times).  Separate buffers
/// are read from `base_dir` (relative URIs only).  With `target_node` (a node's name), each sample
/// holds that node's world position at its time (its channels' key times are sampled too).
/// \throws Input_error naming the field.
std::vector<Track_sample> read_gltf_track(const std::string& bytes, const std::string& base_dir, const std::string& camera,
                                          const std::string& target_node = "", std::vector<std::string>* warnings = nullptr);

struct Track_audit {
    std::vector<double> t, excess_roll, roll_rate, off_axis;  ///< per sample (rate: central differences)
    double total_excess = 0;                                  ///< |excess roll at the end|
    double total_variation = 0;                               ///< sum of |changes| of the excess roll
    double max_off_axis = 0;                                  ///< largest angle between the optical axis and the direction to the target
    Vec3<double> target;                                      ///< the point imaged (the origin unless given)
    std::string target_node;                                  ///< or the glTF node whose position each sample holds (--target-node)
    std::string source;                                       ///< what was read (the file and camera), for reports
    std::vector<std::string> warnings;                        ///< what the reader found suspicious (CUBICSPLINE quaternion keys of opposite signs)
    bool keeps_target_in_view = false;                        ///< max_off_axis below the half field of view (the target: a point or a node)
    double half_fov = 0;
    std::string method;
    /// The signed excess roll at the end over the duration (times increase: the reader checks).
    double mean_rate() const { return excess_roll.back() / (t.back() - t.front()); }
};

/// The rotation-minimizing directed frame is propagated along the sampled polar
/// directions o_k = p_k/|p_k| by the minimal rotation taking o_k to o_{k+1} (parallel
/// transport along the great-circle arc; the RMDF of the piecewise-geodesic polar
/// curve, O(h^2) from the RMDF of the smooth one).  The excess roll is the angle, about
/// o, from that frame's u to the camera's image axis, relative to its initial value.
/// The camera images `target` (default the origin; a sample's own target, from --target-node, first): directions and the off-axis angle are taken
/// from it.  \throws Input_error naming the sample ("samples[k]...") for a non-finite value, a
/// rotation that is not a unit quaternion (to 1e-4), a camera at the target, or a line of sight
/// along the image x-axis (the roll is undefined there).
Track_audit audit_track(const std::vector<Track_sample>& s, double half_fov = 0.4, const Vec3<double>& target = Vec3<double>());

nlohmann::json track_json(const Track_audit& a);
std::string track_table(const Track_audit& a);

}  // namespace rmdf
