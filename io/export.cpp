#include "rmdf/io/export.hpp"

#include "rmdf/numeric/errors.hpp"
#include "rmdf/numeric/frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rmdf {

Quat<double> camera_rotation(const Vec3<double>& u, const Vec3<double>& v, const Vec3<double>& o) { return rotation_of_columns(u, v, o); }

std::vector<Keyframe> keyframes(const std::vector<Spline_segment<double>>& sp, double fps, double duration, bool by_arclength) {
    if (!(fps * duration <= max_frames)) throw Input_error("fps", "fps * duration above 1e6 frames (a file holds at most 1e6)");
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

Motion_timing key_timing(const std::vector<Spline_segment<double>>& sp, const std::vector<double>& times, double duration, bool c1) {
    Motion_timing m;
    const std::size_t n = sp.size();
    if (!times.empty()) {
        if (times.size() != n + 1) throw Input_error("nodes", "key times: one per node");
        m.key_time = times;
        m.spacing = "given";
    } else {
        // chord-length spacing: each segment's share of the duration is its chord's share of the polyline
        std::vector<double> cum{0};
        for (std::size_t j = 0; j < n; ++j)
            cum.push_back(cum.back() +
                          norm(evaluate_spline(sp, static_cast<double>(j + 1)).position - evaluate_spline(sp, static_cast<double>(j)).position));
        for (double c : cum) m.key_time.push_back(duration * c / cum.back());  // (cum.back() > 0: consecutive keys differ, o_f != o_i)
        m.key_time.back() = duration;
        m.spacing = "chord-length";
    }
    m.a.assign(n, 1.0);
    if (!c1 || n < 2) return m;
    // log a_j + log a_j+1 = L_j: log a_j = s_j x + d_j, s_j = (-1)^j; x minimizes sum (log a_j)^2
    std::vector<double> d(n, 0.0), sgn(n, 1.0);
    for (std::size_t j = 0; j + 1 < n; ++j) {
        const Solution<double>& A = sp[j].c.solution[sp[j].chosen];
        const Solution<double>& B = sp[j + 1].c.solution[sp[j + 1].chosen];
        const double hj = m.key_time[j + 1] - m.key_time[j], hk = m.key_time[j + 2] - m.key_time[j + 1];
        const double L = std::log(norm(evaluate(A, 1.0).velocity) * hk / (norm(evaluate(B, 0.0).velocity) * hj));
        d[j + 1] = L - d[j];
        sgn[j + 1] = -sgn[j];
    }
    double sd = 0;
    for (std::size_t j = 0; j < n; ++j) sd += sgn[j] * d[j];
    const double x = -sd / static_cast<double>(n);
    for (std::size_t j = 0; j < n; ++j) m.a[j] = std::exp(sgn[j] * x + d[j]);
    return m;
}

Frame_jet<double> evaluate_timed(const std::vector<Spline_segment<double>>& sp, const Motion_timing& m, double time, double* s_out, bool from_left) {
    const std::vector<double>& T = m.key_time;
    time = std::min(std::max(time, T.front()), T.back());
    std::size_t j = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), time) - T.begin());
    j = j == 0 ? 0 : std::min(j - 1, sp.size() - 1);
    if (from_left && j > 0 && time == T[j]) --j;  // (the segment that ends at this key)
    const double h = T[j + 1] - T[j], s = std::min(1.0, std::max(0.0, (time - T[j]) / h)), a = m.a[j];
    const double den = (1 - s) + a * s;
    const double t = a * s / den, dt = a / (den * den) / h;  // dt/dtime
    Frame_jet<double> f = evaluate_segment(sp[j], t);        // (segment j's own curve, also at t = 1)
    if (s_out) *s_out = static_cast<double>(j) + t;
    f.velocity = f.velocity * dt;
    f.do_ = f.do_ * dt;
    f.du = f.du * dt;
    f.dv = f.dv * dt;
    return f;
}

std::vector<Keyframe> timed_keyframes(const std::vector<Spline_segment<double>>& sp, const Motion_timing& m, double fps) {
    const std::vector<double>& T = m.key_time;
    std::vector<double> times;
    const double first = std::ceil(T.front() * fps - 1e-9) + 0.0, last = std::floor(T.back() * fps + 1e-9);  // (+ 0.0: no -0)
    for (std::size_t j = 0; j + 1 < T.size(); ++j)
        if (!(T[j + 1] - T[j] >= 1e-6))
            throw Input_error(m.spacing == "given" ? "nodes[" + std::to_string(j + 1) + "].time" : "duration",
                              "keys " + std::to_string(j) + " and " + std::to_string(j + 1) + " less than 1e-6 s apart");
    if (last - first > max_frames)
        throw Input_error("fps", "fps times the key times' span above 1e6 frames (a file holds at most 1e6, and the key times)");
    for (double k = first; k <= last; ++k) times.push_back(k / fps);
    for (double t : T) times.push_back(t);
    std::sort(times.begin(), times.end());
    // a key time within 1e-9 s of a frame is that frame (and keeps the key's exact time)
    std::vector<double> merged;
    for (double t : times) {
        if (!merged.empty() && t - merged.back() < 1e-9) {
            if (std::binary_search(T.begin(), T.end(), t)) merged.back() = t;
            continue;
        }
        merged.push_back(t);
    }
    std::vector<Keyframe> keys;
    for (double t : merged) {
        Keyframe key;
        key.time = t;
        const Frame_jet<double> j = evaluate_timed(sp, m, t, &key.s);
        key.position = j.position;
        key.rotation = camera_rotation(j.u, j.v, j.o);
        if (!keys.empty() && dot(key.rotation, keys.back().rotation) < 0) key.rotation = -key.rotation;
        keys.push_back(key);
    }
    return keys;
}

void z_up_to_y_up(std::vector<Keyframe>& keys) {
    // (x, y, z) -> (x, z, -y) is the rotation by -90 degrees about +X: q = (cos 45, -sin 45, 0, 0)
    const double c = std::sqrt(0.5);
    const Quat<double> q(c, -c, 0, 0);
    for (Keyframe& k : keys) {
        k.position = Vec3<double>(k.position.x, k.position.z, -k.position.y);
        k.rotation = q * k.rotation;
    }
}

std::string to_csv(const std::vector<Keyframe>& keys) {
    std::string out = "t,x,y,z,qw,qx,qy,qz\n";
    char line[512];
    for (const Keyframe& k : keys) {
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k.time, k.position.x, k.position.y, k.position.z,
                      k.rotation.w, k.rotation.x, k.rotation.y, k.rotation.z);
        out += line;
    }
    return out;
}

}  // namespace rmdf
