// The library's entry points, one per command, from input text to the command's JSON: what
// `rmdf` (cli/) and the Python module (python/) both call, so that a dict in Python and a file
// on the command line give the same answer.  Errors are the library's exceptions
// (rmdf/numeric/errors.hpp: Input_error names the field, No_interpolant says which condition
// failed); each maps to one exit code of the README's table.
#pragma once

#include <functional>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rmdf/proofs/certificate.hpp"
#include "rmdf/proofs/certify.hpp"
#include "rmdf/numeric/motion_choice.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/io/export.hpp"
#include "rmdf/io/track.hpp"

namespace rmdf::api {

using json = nlohmann::json;

/// The options the commands share (docs/commands.md).
struct Options {
    std::string arith = "double";  ///< construct, sample: double, mpfr, interval or exact
    int digits = 50;               ///< --arith mpfr: significant decimal digits printed (10 guard digits more are carried)
    double tolerance = 1e-5;       ///< of the frame checks
    long max_degree = 0;           ///< 0: no limit; else refuse an interpolant whose rho needs a larger k
    std::string parametrization;   ///< "paper" or "balanced"; empty: paper for a segment, balanced for a spline
    int samples = 11;              ///< sample: t = j/(N-1); at most 1e8 in double (streamed), 1e6 otherwise
    double exact_seconds = 3;      ///< time budget of the exact (CORE) stage
    double duration = 5;           ///< sample of a spline whose nodes carry no times: its span in seconds (chord-length spacing)
};

/// Called with each warning a command prints on stderr (an admissible branch refused by
/// max_degree); may be empty.
using Warn = std::function<void(const std::string&)>;

/// Checks the options (one line naming the option on error).  \throws Input_error
void check(const Options& o);
Parametrization parametrization(const Options& o, bool spline);
Construct_options construct_options(const Options& o, bool spline);
Certify_options certify_options(const Options& o, bool spline = false);

/// `rmdf construct`: every admissible interpolant of the segment (JSON text of its input file).
json construct(const std::string& segment_text, const Options& o, const Warn& warn = {});
/// `rmdf sample`: o.samples samples of position and frame (o, u, v) of each interpolant.
json sample(const std::string& segment_text, const Options& o, const Warn& warn = {});

/// Samples of one interpolant as arrays: n rows of (x, y, z) each, row-major, user coordinates.
struct Sampled {
    char branch = 'A';
    std::vector<double> t, position, o, u, v;
};
/// `rmdf sample` as arrays (what the Python module turns into numpy arrays): arith double
/// evaluates (13) directly; mpfr and exact give the nearest doubles of their values; interval
/// is refused (an enclosure is not one number).
std::vector<Sampled> sample_arrays(const std::string& segment_text, const Options& o, const Warn& warn = {});

/// Whether the text is a spline file's (an object with "nodes"): `rmdf sample` and Python's
/// `sample` then sample the whole motion in time.
bool is_spline_text(const std::string& text);
/// A spline's motion sampled in time: o.samples times spread evenly from the first key's time to
/// the last's (the nodes' "time" fields, else chord-length spacing over o.duration), C1 at every key
/// as exported (io/export.hpp, Motion_timing); for each, the segment it lies on (at a key time the
/// one that starts there; the last key: the last segment) and that segment's own parameter t.
struct Spline_samples {
    std::vector<double> key_time, time, t, position, o, u, v;
    std::vector<int> segment;
};
Spline_samples sample_spline(const std::string& spline_text, const Options& o);

/// `rmdf sample` streamed to `out` in memory that does not grow with o.samples: format "json"
/// (the same text as sample(...).dump(2)), "csv" (a header, then one row per sample: branch, t,
/// x, y, z, ox, oy, oz, ux, uy, uz, vx, vy, vz) or "npy" (NumPy's format 1.0: float64 of shape
/// (interpolants, n, 13), columns as the CSV's without the branch, interpolants A before B).
/// csv and npy are written in double (arith double only).
/// A spline's text: its motion in time (sample_spline), as JSON ({"kind": "spline", "key_times",
/// "samples": [{time, segment, t, position, o, u, v}]}), CSV (time, segment, t, x, y, z, ox, ..., vz)
/// or npy (float64 of shape (n, 15), the CSV's columns).
void sample_stream(const std::string& segment_text, const Options& o, const std::string& format, std::ostream& out, const Warn& warn = {});

/// The result of `rmdf certify`: the certificate file and the verdict.
struct Certified {
    json certificate;                    ///< the certificate file (segment or spline)
    std::string text;                    ///< its bytes, certificate.dump(2) + "\n": the text the checker accepted (signed: with the signature)
    std::string verdict;                 ///< proved, refuted or undecided
    std::optional<Certificate> segment;  ///< a segment's claims (none for a spline)
};
/// `rmdf certify` on a segment or spline file's text; signed with the Ed25519 PEM key file
/// `sign_key` unless empty.
Certified certify(const std::string& input_text, const Options& o, const std::string& sign_key = "");
/// `rmdf verify`: the independent check of a certificate's text (segment or spline), accepting
/// only a signature by the PEM public key file `trust` unless empty.
Verification verify(const std::string& certificate_text, const std::string& trust = "");
/// `rmdf audit`: certified verdicts on a curve computed elsewhere (its JSON text).
json audit(const std::string& data_text, const std::string& curve_text, const Options& o);
/// `rmdf audit-track` on a track's bytes: format gltf (also .glb), csv or json; camera: a
/// camera's (or its node's) name in a glTF file with several, empty for the only one;
/// base_dir: where a .gltf file's separate buffers are.
/// target: the point the camera images (default the origin); target_node: in a glTF file, the node
/// whose world position at each sample is the target instead.
Track_audit audit_track(const std::string& bytes, const std::string& format, double half_fov = 0.4, const std::string& camera = "",
                        const std::string& base_dir = "", const Vec3<double>& target = Vec3<double>(), const std::string& target_node = "");
/// The same on a file: its format from its name unless given, its buffers beside it.
Track_audit audit_track_file(const std::string& path, const std::string& format = "", double half_fov = 0.4, const std::string& camera = "",
                             const Vec3<double>& target = Vec3<double>(), const std::string& target_node = "");
/// The format of a track file from its name (.csv, .json, else glTF).
std::string track_format(const std::string& path);

/// A spline file's input with its free parameters (rolls of nodes given by p only, an absent
/// t_i) chosen by rmdf (rmdf/numeric/motion_choice.hpp): `in` as given, `resolved` with the
/// choice filled in as exact decimals, the branch label of each segment (empty: nothing free, the
/// least great-circle deviation decides).
struct Resolved_spline {
    Spline_input in, resolved;
    std::optional<Spline_choice> choice;
    std::vector<char> labels;
    int constructions = 0;  ///< the search's segment constructions (0: nothing free)
};
/// \throws Input_error, Spline_error (no motion: names the segment and what to free).
Resolved_spline resolve_spline(const std::string& spline_text, const Options& o);

/// The G1 spline (or one segment) of a spline file's text, each segment's interpolant chosen.
std::vector<Spline_segment<double>> spline(const std::string& spline_text, const Options& o);
std::vector<Spline_segment<double>> spline(const Resolved_spline& r, const Options& o);
/// `rmdf spline`: every segment, the interpolant chosen and why, rmdf's choice of the free
/// parameters, and the shape measures.
/// `warn`: each segment whose double run decided (35) within rounding of zero (the branch flown there
/// is rounding's pick, and may not be the one `certify` proves).
json spline_json(const std::string& spline_text, const Options& o, const Warn& warn = {});
/// `rmdf export`: the keys of the motion at fps.  `by` "keys" (the default): each node at its time
/// (the spline's "time" fields, or chord-length spacing over `duration`), C1 at every key
/// (io/export.hpp, Motion_timing), every key time a sample; "t" or "arclength": the old uniform maps
/// over `duration` (the velocity jumps at the keys).  `timing`, when given, receives the timing.
std::vector<Keyframe> keys(const std::string& spline_text, const Options& o, double fps, double duration, const std::string& by = "keys",
                           Motion_timing* timing = nullptr, const Warn& warn = {});
/// The motion's file bytes: "gltf", "glb" (both +Y up: `up` "z" converts the input's +Z-up
/// coordinates, "y" keeps data already +Y up) or "csv" (the input's coordinates).
std::string export_bytes(const std::vector<Keyframe>& keys, const std::string& format, const std::string& up = "z");

/// The version of the library (CMake's project version).
std::string version();

}  // namespace rmdf::api
