#include "rmdf/io/export.hpp"

#include "rmdf/numeric/frames.hpp"

#include <cmath>
#include <cstdio>

namespace rmdf {

Quat<double> camera_rotation(const Vec3<double>& u, const Vec3<double>& v, const Vec3<double>& o) { return rotation_of_columns(u, v, o); }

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
