#include "rmdf/io/track.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rmdf/numeric/errors.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/numeric/utf8.hpp"

namespace rmdf {

using json = nlohmann::json;
using V = Vec3<double>;
using Q = Quat<double>;

namespace {

/// A decimal number as JSON writes one (sign, digits, fraction, exponent): strtod alone also read "0x10" as 16 and
/// "0x1.99p-4" (the fifteenth red team's T2b), which no other track reader does.
bool is_decimal(const std::string& t) {
    std::size_t i = 0, digits = 0;
    const auto run = [&] {
        std::size_t n = 0;
        while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++n;
        return n;
    };
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    digits += run();
    if (i < t.size() && t[i] == '.') ++i, digits += run();
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
        if (run() == 0) return false;
    }
    return i == t.size();
}

double num(const json& j, const std::string& f) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {  // (strtod, not stod: a subnormal such as 1e-310 is a finite number, stod's out_of_range)
        const std::string& t = j.get_ref<const std::string&>();
        const double d = is_decimal(t) ? std::strtod(t.c_str(), nullptr) : NAN;
        if (std::isfinite(d)) return d;
    }
    throw Input_error(f, "expected a finite decimal number");
}

/// Signed angle from a to b about the unit axis n (a, b orthogonal to n).
double angle_about(const V& a, const V& b, const V& n) { return std::atan2(dot(cross(a, b), n), dot(a, b)); }

/// A JSON track read as it is parsed, with no document in memory (the fourteenth red team's T4: a
/// 63 MB track whose ignored member held 21 million empty arrays took 2 GB as a document, and its
/// 1 M samples alone 1 GB): {"samples": [{"t": T, "position": [x, y, z], "rotation": [w, x, y, z]}, ...]},
/// other members of the top object skipped unread (numbers may be strings, as num() reads them).
class Track_sax : public nlohmann::json_sax<json> {
public:
    std::vector<Track_sample> samples;
    std::string error, field;  ///< (the first failure: its field and cause)
    bool seen_samples = false;

    bool null() override { return scalar("null"); }
    bool boolean(bool b) override { return scalar(b ? "true" : "false"); }
    bool number_integer(number_integer_t v) override { return number(static_cast<double>(v), nullptr); }
    bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v), nullptr); }
    bool number_float(number_float_t v, const string_t&) override { return number(v, nullptr); }
    bool string(string_t& x) override { return number(0, &x); }
    bool binary(binary_t&) override { return fail("track", "binary values are not JSON"); }
    bool start_object(std::size_t) override {
        if (skip_ > 0 || (depth_ == 1 && key_ != "samples")) return ++skip_, ++depth_, true;
        if (depth_ == 0) return ++depth_, true;
        if (depth_ == 2 && in_samples_) {  // a sample
            sample_ = Track_sample{};
            have_ = 0;
            ++depth_;
            return true;
        }
        return misplaced("an object");
    }
    bool key(string_t& k) override {
        if (skip_ > 0) return true;
        key_ = k;
        if (depth_ == 1 && k == "samples") {
            if (seen_samples) return fail("samples", "given twice");
            seen_samples = true;
        }
        if (depth_ == 3 && k != "t" && k != "position" && k != "rotation")
            return fail(sample_field(), "holds \"" + utf8_prefix(k, 40) + "\": expected only t, position and rotation");
        return true;
    }
    bool end_object() override {
        --depth_;
        if (skip_ > 0) return --skip_, true;
        if (depth_ == 2) {
            if (have_ != 7) return fail(sample_field(), "expected {\"t\", \"position\": [x, y, z], \"rotation\": [w, x, y, z]}");
            if (samples.size() >= max_track_samples)
                return fail("track", "holds more than " + std::to_string(max_track_samples) + " samples (11.5 hours at 24 fps); audit it in parts");
            samples.push_back(sample_);
        }
        return true;
    }
    bool start_array(std::size_t) override {
        if (skip_ > 0 || (depth_ == 1 && key_ != "samples")) return ++skip_, ++depth_, true;
        if (depth_ == 1) return in_samples_ = true, ++depth_, true;
        if (depth_ == 3 && (key_ == "position" || key_ == "rotation")) {
            if (have_ & (key_ == "position" ? 2 : 4)) return fail(sample_field() + "." + key_, "given twice");
            count_ = 0;
            ++depth_;
            return true;
        }
        return misplaced("an array");
    }
    bool end_array() override {
        --depth_;
        if (skip_ > 0) return --skip_, true;
        if (depth_ == 1) return in_samples_ = false, true;
        if (depth_ == 3) {
            const bool pos = key_ == "position";
            if (count_ != (pos ? 3 : 4)) return fail(sample_field() + "." + key_, pos ? "expected [x, y, z]" : "expected [w, x, y, z]");
            have_ |= pos ? 2 : 4;
        }
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
        if (error.empty()) field = "json", error = ex.what();
        return false;
    }

private:
    int depth_ = 0, skip_ = 0, have_ = 0, count_ = 0;
    bool in_samples_ = false;
    std::string key_;
    Track_sample sample_{};

    bool fail(const std::string& f, const std::string& why) {
        if (error.empty()) field = f, error = why;
        return false;
    }
    std::string sample_field() const { return "track sample " + std::to_string(samples.size()); }
    bool scalar(const char* found) {
        if (skip_ > 0 || (depth_ == 1 && key_ != "samples")) return true;
        return misplaced(found);
    }
    /// A value where the track holds another: the member it stands for, what is expected there and what was found.
    bool misplaced(const std::string& found) {
        const std::string was = ", found " + found;
        if (depth_ == 0) return fail("track", "expected an object {\"samples\": [...]}" + was);
        if (depth_ == 1) return fail("samples", "expected an array of samples" + was);
        if (depth_ == 2) return fail(sample_field(), "expected an object {\"t\", \"position\", \"rotation\"}" + was);
        if (depth_ == 3 && key_ == "t") return fail(sample_field() + ".t", "expected a number" + was);
        if (depth_ == 3) return fail(sample_field() + "." + key_, (key_ == "position" ? "expected [x, y, z]" : "expected [w, x, y, z]") + was);
        return fail(sample_field() + "." + key_ + "[" + std::to_string(count_) + "]", "expected a number" + was);
    }
    bool number(double v, const string_t* text) {
        if (skip_ > 0 || (depth_ == 1 && key_ != "samples")) return true;
        if (depth_ == 0) return fail("track", "expected an object {\"samples\": [...]}");
        if (depth_ == 3 && key_ == "t") {
            if (have_ & 1) return fail(sample_field() + ".t", "given twice");
            sample_.t = text ? num(json(*text), sample_field() + ".t") : v;
            if (!std::isfinite(sample_.t)) return fail(sample_field() + ".t", "expected a finite decimal number");
            have_ |= 1;
            return true;
        }
        if (depth_ == 4) {
            const bool pos = key_ == "position";
            const std::string f = sample_field() + "." + key_;
            if (count_ >= (pos ? 3 : 4)) return fail(f, pos ? "expected [x, y, z]" : "expected [w, x, y, z]");
            const double x = text ? num(json(*text), f) : v;
            if (!std::isfinite(x)) return fail(f, "expected a finite decimal number");
            if (pos) sample_.position[count_] = x;
            else sample_.rotation[count_] = x;
            ++count_;
            return true;
        }
        return misplaced(text ? "a string" : "a number");
    }
};

}  // namespace

std::vector<Track_sample> read_track(const std::string& text, const std::string& format, const std::string& camera, const std::string& base_dir,
                                     const std::string& target_node, std::vector<std::string>* warnings) {
    if (!target_node.empty() && format != "gltf") throw Input_error("target_node", "names a node of a glTF file; a " + format + " track has none");
    std::vector<Track_sample> s;
    if (format == "csv") {
        // a header line (any first line that is not numbers), then lines of 8 numbers
        if (text.find_first_not_of(" \t\r\n") == std::string::npos)
            throw Input_error("track", "empty: expected a CSV track (lines t,x,y,z,qw,qx,qy,qz, a header first)");
        std::istringstream in(text);
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.empty() ||
                (n == 1 && !std::isdigit(static_cast<unsigned char>(line[0])) && line[0] != '-' && line[0] != '+' && line[0] != '.')) {
                if (n == 1 && std::count(line.begin(), line.end(), ',') != 7)
                    throw Input_error(
                        "line 1", "not a CSV track: expected the header t,x,y,z,qw,qx,qy,qz or 8 numbers, found \"" + utf8_prefix(line, 40) + "\"");
                continue;
            }
            double v[8];
            std::istringstream ls(line);
            std::string cell;
            int k = 0;
            // (the column named too: a nan on a line named only the line, the thirteenth run-through's F17)
            static const char* const columns[8] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz"};
            while (k < 8 && std::getline(ls, cell, ',')) {
                v[k] = num(json(cell), "line " + std::to_string(n) + ", column " + columns[k]);
                ++k;
            }
            if (k != 8 || std::getline(ls, cell, ',')) throw Input_error("line " + std::to_string(n), "expected 8 numbers t,x,y,z,qw,qx,qy,qz");
            s.push_back({v[0], V(v[1], v[2], v[3]), Q(v[4], v[5], v[6], v[7]), std::nullopt});
        }
    } else if (format == "json") {
        if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
            throw Input_error("json", "byte " + std::to_string(nul) + " is NUL: JSON text holds no NUL byte");
        if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)  // (as every JSON input of rmdf's: input.cpp)
            throw Input_error("json", "the text starts with a byte-order mark (save it as UTF-8 without BOM)");
        Track_sax sax;
        if (!json::sax_parse(text, &sax) || !sax.error.empty())
            throw Input_error(sax.field.empty() ? "json" : sax.field,
                              sax.field == "json" || sax.field.empty() ? json_syntax_error(text, sax.error) : sax.error);
        if (!sax.seen_samples)
            throw Input_error("samples", "missing: not a JSON track (expected {\"samples\": [{\"t\", \"position\", \"rotation\"}, ...]})");
        s = std::move(sax.samples);
    } else {
        s = read_gltf_track(text, base_dir, camera, target_node, warnings);
    }
    if (s.size() > max_track_samples)
        throw Input_error("track", "holds " + std::to_string(s.size()) + " samples: at most " + std::to_string(max_track_samples) +
                                       " (11.5 hours at 24 fps); audit it in parts");
    if (s.size() < 3)
        throw Input_error("track", "holds " + std::to_string(s.size()) + " sample" + (s.size() == 1 ? "" : "s") + ": a track needs at least 3");
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (!(norm(s[k].position) > 0)) throw Input_error("track sample " + std::to_string(k), "the camera is at the origin");
        const double n = std::sqrt(norm2(s[k].rotation));
        if (!(n > 0.5 && n < 2)) throw Input_error("track sample " + std::to_string(k), "rotation is not a unit quaternion");
        s[k].rotation = s[k].rotation / n;
        if (k > 0 && !(s[k].t > s[k - 1].t)) throw Input_error("track sample " + std::to_string(k), "times must increase");
    }
    return s;
}

namespace {
/// The samples about the target, each checked: finite, a unit rotation (normalized), not at the
/// target, the line of sight not along the image x-axis.
std::vector<Track_sample> about_target(const std::vector<Track_sample>& in, const V& target) {
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.z)) throw Input_error("target", "not a finite point");
    std::vector<Track_sample> s = in;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const std::string f = "track sample " + std::to_string(k);
        Track_sample& x = s[k];
        const Quat<double>& q = x.rotation;
        if (!std::isfinite(x.t)) throw Input_error(f + ".t", "not a finite number");
        if (!std::isfinite(x.position.x) || !std::isfinite(x.position.y) || !std::isfinite(x.position.z))
            throw Input_error(f + ".position", "not finite");
        if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
            throw Input_error(f + ".rotation", "not finite");
        const double qn = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
        if (!(std::abs(qn - 1) <= 1e-4))
            throw Input_error(f + ".rotation", "not a unit quaternion (|q| = " + std::to_string(qn) + "): not an orthonormal frame");
        x.rotation = Quat<double>(q.w / qn, q.x / qn, q.y / qn, q.z / qn);
        const V at = x.target ? *x.target : target;
        if (!std::isfinite(at.x) || !std::isfinite(at.y) || !std::isfinite(at.z)) throw Input_error(f + ".target", "not finite");
        // (two finite points can lie further apart than the largest double: halved, exactly, their difference is finite)
        const V rel = x.position - at;
        x.position = std::isfinite(rel.x) && std::isfinite(rel.y) && std::isfinite(rel.z) ? rel : x.position * 0.5 - at * 0.5;
        if (x.position.x == 0 && x.position.y == 0 && x.position.z == 0)
            throw Input_error(f + ".position", "the camera is at the target: no line of sight");
        // (only the direction from the target is used below: |p| may exceed the largest double)
        x.position = direction_of(x.position);
        const V o = x.position, cam_u = sandwich(x.rotation, V::i());
        if (!(norm(cam_u - dot(cam_u, o) * o) > 1e-9))
            throw Input_error(f + ".rotation", "the line of sight lies along the image x-axis: the roll about it is undefined");
    }
    return s;
}
}  // namespace

Track_audit audit_track(const std::vector<Track_sample>& samples, double half_fov, const Vec3<double>& target) {
    if (samples.size() < 2) throw Input_error("samples", "a track needs at least 2 samples");
    const std::vector<Track_sample> s = about_target(samples, target);
    Track_audit a;
    a.half_fov = half_fov;
    a.target = target;
    a.method =
        "parallel transport of u along the great-circle arcs between the sampled polar directions o_k = p_k/|p_k| "
        "(minimal rotation o_k -> o_{k+1}); O(h^2) from the RMDF of the sampled path";
    V o = s[0].position;  // (about_target: the unit directions from the target)
    // initial RM frame: the camera's own u, made orthogonal to o
    V cu = sandwich(s[0].rotation, V::i());
    V u = cu - dot(cu, o) * o;
    u = u / norm(u);
    double unwrap = 0, prev = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const V ok = s[k].position;
        if (k > 0) {
            // minimal rotation taking o to ok, applied to u (Rodrigues)
            const V axis = cross(o, ok);
            const double sn = norm(axis), cs = dot(o, ok);
            // (o and ok opposite: a half turn about any axis normal to o takes one to the other, and the transported
            // roll would be any number)
            if (cs < 0 && sn < 1e-6)
                throw Input_error("track sample " + std::to_string(k) + ".position",
                                  "seen from the target, opposite to sample " + std::to_string(k - 1) +
                                      " (within 1e-6 rad): the least rotation between them is not unique; sample the track more finely");
            if (sn > 0) {
                const V n = axis / sn;
                u = cs * u + sn * cross(n, u) + (1 - cs) * dot(n, u) * n;
            }
            u = u - dot(u, ok) * ok;
            u = u / norm(u);
            o = ok;
        }
        const V cam_u = sandwich(s[k].rotation, V::i()), cam_z = sandwich(s[k].rotation, V::k());
        // off-axis angle: the camera looks along -Z; the target is along -o
        a.off_axis.push_back(std::atan2(norm(cross(cam_z, o)), dot(cam_z, o)));  // accurate near 0, unlike acos
        V pu = cam_u - dot(cam_u, o) * o;
        const double roll = angle_about(u, pu / norm(pu), o);
        if (k == 0) prev = roll;
        double d = roll - prev;
        while (d > 3.141592653589793) d -= 2 * 3.141592653589793;
        while (d < -3.141592653589793) d += 2 * 3.141592653589793;
        unwrap += d;
        prev = roll;
        a.t.push_back(s[k].t);
        a.excess_roll.push_back(unwrap);
        if (k > 0) a.total_variation += std::abs(d);
    }
    const std::size_t n = s.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 == n ? n - 1 : k + 1;
        a.roll_rate.push_back((a.excess_roll[hi] - a.excess_roll[lo]) / (a.t[hi] - a.t[lo]));
    }
    a.total_excess = std::abs(a.excess_roll.back());
    for (double x : a.off_axis) a.max_off_axis = std::max(a.max_off_axis, x);
    a.keeps_target_in_view = a.max_off_axis < half_fov;
    return a;
}

json track_json(const Track_audit& a) {
    return {{"method", a.method},
            {"samples", a.t.size()},
            {"total_excess_roll", a.total_excess},
            {"total_variation_of_excess_roll", a.total_variation},
            {"mean_excess_roll_rate", a.mean_rate()},
            {"max_off_axis_angle", a.max_off_axis},
            {"half_field_of_view", a.half_fov},
            {"keeps_target_in_view", a.keeps_target_in_view},
            {"warnings", a.warnings},
            {"target", a.target_node.empty() ? json::array({a.target.x, a.target.y, a.target.z}) : json(a.target_node)},
            {"t", a.t},
            {"excess_roll", a.excess_roll},
            {"excess_roll_rate", a.roll_rate}};
}

namespace {
std::string target_text(const Track_audit& a) {
    if (!a.target_node.empty()) return "node '" + a.target_node + "'";
    char b[200];
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", a.target.x, a.target.y, a.target.z);
    return b;
}
}  // namespace

std::string track_table(const Track_audit& a) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%12s %18s %16s %15s\n", "t (s)", "excess roll (rad)", "rate (rad/s)", "off-axis (rad)");
    out += line;
    const std::size_t step = std::max<std::size_t>(1, a.t.size() / 16);
    for (std::size_t k = 0; k < a.t.size(); k += step) {
        std::snprintf(line, sizeof line, "%12.6g %18.6e %16.6e %15.6e\n", a.t[k], a.excess_roll[k], a.roll_rate[k], a.off_axis[k]);
        out += line;
    }
    if (step > 1) {  // (an unlabelled subsample: the thirteenth run-through's F15)
        std::snprintf(line, sizeof line, "(one sample in %zu of the %zu; --json holds every one)\n", step, a.t.size());
        out += line;
    }
    std::snprintf(line, sizeof line,
                  "total excess roll %.6e rad, total variation %.6e rad, mean rate %.6e rad/s; target %s %s (max off-axis %.4g rad, half fov %.4g)\n",
                  a.total_excess, a.total_variation, a.mean_rate(), target_text(a).c_str(), a.keeps_target_in_view ? "in view" : "NOT in view",
                  a.max_off_axis, a.half_fov);
    out += line;
    return out + "method: " + a.method + "\n";
}

}  // namespace rmdf
