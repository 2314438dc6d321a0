#include "rmdf/export.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

namespace rmdf {

using json = nlohmann::json;

Quat<double> camera_rotation(const Vec3<double>& u, const Vec3<double>& v, const Vec3<double>& o) {
    // m = [u v o] (columns); Shepperd's method
    const double m[3][3] = {{u.x, v.x, o.x}, {u.y, v.y, o.y}, {u.z, v.z, o.z}};
    const double tr = m[0][0] + m[1][1] + m[2][2];
    Quat<double> q;
    if (tr > 0) {
        const double s = std::sqrt(tr + 1) * 2;
        q = {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const double s = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
        q = {(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
    } else if (m[1][1] > m[2][2]) {
        const double s = std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
        q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s};
    } else {
        const double s = std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
        q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4};
    }
    return q / std::sqrt(norm2(q));
}

std::vector<Keyframe> keyframes(const std::vector<Spline_segment<double>>& sp, double fps, double duration, bool by_arclength) {
    const int n = std::max(1, static_cast<int>(std::lround(fps * duration)));
    const double S = static_cast<double>(sp.size());
    // arc length table: 256 chords per segment
    std::vector<double> ss, len;
    if (by_arclength) {
        const int m = 256 * static_cast<int>(sp.size());
        Vec3<double> prev = evaluate_spline(sp, 0).position;
        ss.push_back(0);
        len.push_back(0);
        for (int k = 1; k <= m; ++k) {
            const double s = S * k / m;
            const Vec3<double> p = evaluate_spline(sp, s).position;
            ss.push_back(s);
            len.push_back(len.back() + norm(p - prev));
            prev = p;
        }
    }
    std::vector<Keyframe> keys;
    for (int k = 0; k <= n; ++k) {
        Keyframe key;
        key.time = duration * k / n;
        double s = S * k / n;
        if (by_arclength) {
            const double target = len.back() * k / n;
            std::size_t a = 0, b = len.size() - 1;
            while (b - a > 1) {
                const std::size_t c = (a + b) / 2;
                (len[c] <= target ? a : b) = c;
            }
            const double f = len[b] > len[a] ? (target - len[a]) / (len[b] - len[a]) : 0;
            s = ss[a] + f * (ss[b] - ss[a]);
        }
        key.s = std::min(s, S);
        const Frame_jet<double> j = evaluate_spline(sp, key.s);
        key.position = j.position;
        key.rotation = camera_rotation(j.u, j.v, j.o);
        if (!keys.empty() && dot(key.rotation, keys.back().rotation) < 0) key.rotation = -key.rotation;
        keys.push_back(key);
    }
    return keys;
}

namespace {

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                           static_cast<unsigned char>(in[i + 2]);
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += t[(v >> 6) & 63];
        out += t[v & 63];
    }
    if (i + 1 == in.size()) {
        const unsigned v = static_cast<unsigned char>(in[i]) << 16;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += t[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

void put(std::string& buf, float x) {
    char b[4];
    std::memcpy(b, &x, 4);  // glTF buffers are little-endian, as is this machine
    buf.append(b, 4);
}

}  // namespace

std::string to_gltf(const std::vector<Keyframe>& keys) {
    const std::size_t n = keys.size();
    std::string buf;
    std::vector<float> tmin(1, 1e30f), tmax(1, -1e30f), pmin(3, 1e30f), pmax(3, -1e30f), qmin(4, 1e30f), qmax(4, -1e30f);
    auto mm = [](std::vector<float>& lo, std::vector<float>& hi, int c, float x) {
        lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], x);
        hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], x);
    };
    for (const Keyframe& k : keys) {
        put(buf, static_cast<float>(k.time));
        mm(tmin, tmax, 0, static_cast<float>(k.time));
    }
    for (const Keyframe& k : keys)
        for (int c = 0; c < 3; ++c) {
            put(buf, static_cast<float>(k.position[c]));
            mm(pmin, pmax, c, static_cast<float>(k.position[c]));
        }
    for (const Keyframe& k : keys) {
        // glTF order (x, y, z, w), renormalised in float
        float q[4] = {static_cast<float>(k.rotation.x), static_cast<float>(k.rotation.y), static_cast<float>(k.rotation.z),
                      static_cast<float>(k.rotation.w)};
        const float l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int c = 0; c < 4; ++c) {
            q[c] /= l;
            put(buf, q[c]);
            mm(qmin, qmax, c, q[c]);
        }
    }
    const std::size_t bt = 4 * n, bp = 12 * n, bq = 16 * n;
    json g = {
        {"asset", {{"version", "2.0"}, {"generator", "rmdf export"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"name", "rmdf camera"}, {"camera", 0}}}},
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}}}},
        {"buffers", {{{"byteLength", buf.size()}, {"uri", "data:application/octet-stream;base64," + base64(buf)}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bt}},
          {{"buffer", 0}, {"byteOffset", bt}, {"byteLength", bp}},
          {{"buffer", 0}, {"byteOffset", bt + bp}, {"byteLength", bq}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "SCALAR"}, {"min", tmin}, {"max", tmax}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}, {"min", pmin}, {"max", pmax}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", n}, {"type", "VEC4"}, {"min", qmin}, {"max", qmax}}}},
        {"animations",
         {{{"name", "rmdf motion"},
           {"channels",
            {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
             {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}}},
           {"samplers",
            {{{"input", 0}, {"output", 1}, {"interpolation", "LINEAR"}},
             {{"input", 0}, {"output", 2}, {"interpolation", "LINEAR"}}}}}}}};
    return g.dump(1) + "\n";
}

std::string to_csv(const std::vector<Keyframe>& keys) {
    std::string out = "t,x,y,z,qw,qx,qy,qz\n";
    char line[512];
    for (const Keyframe& k : keys) {
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k.time, k.position.x, k.position.y,
                      k.position.z, k.rotation.w, k.rotation.x, k.rotation.y, k.rotation.z);
        out += line;
    }
    return out;
}

}  // namespace rmdf
