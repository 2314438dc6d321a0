// The choice of a motion's free parameters (rmdf/numeric/motion_choice.hpp): a beam search over
// the rolls of the free nodes, a grid of initial tangents, then coordinate descent on all of them.
#include "rmdf/numeric/motion_choice.hpp"
#include "rmdf/numeric/great_circle.hpp"
#include "rmdf/numeric/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace rmdf {

namespace {

using V = Vec3<double>;
constexpr double pi = 3.14159265358979323846;
constexpr double infeasible = std::numeric_limits<double>::infinity();

// the search's own measure of length: 8-point Gauss-Legendre on [0, 1/2] and [1/2, 1] (rmdf/numeric/quadrature.hpp;
// the shape it reports is measured with the refined rule there)
using quadrature::gw;
using quadrature::gx;

/// One segment's best interpolant: the least cost (its length, plus `floor_weight` times how far it
/// dips below the floor, the lowest key); `ok` false when none is admissible.
struct Piece {
    bool ok = false;
    double length = 0;
    double cost = 0;
    char label = 'A';
    V t_f;           ///< final unit tangent (user's coordinates)
    double low = 0;  ///< the lowest height at the sampled points (user's z)
};

/// How a piece's lowest height (its floor penalty) is found: `samples`, at the 33 heights of the search's
/// own cost (16 Gauss points and t = q/16), which miss a shallow dip between them (1e-5 to 4e-4 of the
/// keys' distance in natural scenes); `searched`, the coordinate descent's: 33 samples t = q/32 and rho's
/// boundary layer, then a golden-section search about each local minimum down to brackets of 1e-6;
/// `measured`, as the shape is measured (measure_shape, the checker: 65 samples, brackets of 1e-15).
enum class Low { samples, searched, measured };
Piece piece(const V& pi_, const V& ui, const V& vi, const V& pf, const V& uf, const V& vf, const V& t, double tol, const Construct_options& opt,
            int& count, double floor, double floor_weight, Low low_by = Low::samples) {
    Piece best;
    int chosen = -1;
    Prepared<double> p;
    try {
        p = prepare(Segment<double>{pi_, ui, vi, pf, uf, vf, t}, tol);
    } catch (const Input_error&) {
        return best;  // e.g. a tangent along o_i: not a motion
    }
    Context<double> ctx;
    Construction<double> c;
    try {
        construct(p.data, ctx, c, opt);
    } catch (const No_interpolant&) {
        // (o_f = o_i to double's eye: a fact about double, not the data -- the search goes on, and a segment that no
        // motion gets through is said to be along one ray within 1e-12, a limit of double; it escaped as "no
        // interpolant", exit 4, of keys one ulp off a ray: the nineteenth red team's S1)
        ++count;
        return best;
    }
    ++count;
    for (int n = 0; n < c.count; ++n) {
        const Solution<double>& s = c.solution[n];
        // the length (16-point Gauss) and the lowest height at the same points and the end (user's z)
        double len = 0, low = floor;
        V x, dx;
        for (int h = 0; h < 2; ++h)
            for (int q = 0; q < 8; ++q) {
                position_velocity(s, 0.5 * h + 0.25 * (gx[q] + 1), x, dx);
                len += 0.25 * gw[q] * norm(dx);
                low = std::min(low, dot(p.R.row[2], x));
            }
        if (floor_weight > 0)  // (the lowest point between the Gauss points too: 17 more heights)
            for (int q = 0; q <= 16; ++q) {
                position_velocity(s, q / 16.0, x, dx);
                low = std::min(low, dot(p.R.row[2], x));
            }
        const double cost = len + (floor_weight > 0 ? floor_weight * (floor - low) : 0.0);
        if (!(cost < infeasible) || (best.ok && cost >= best.cost)) continue;
        position_velocity(s, 1.0, x, dx);
        const V tf = p.R * dx;
        const double l = norm(tf);
        if (!(l > 0)) continue;
        best = {true, len, cost, s.label, tf / l, low};
        chosen = n;
    }
    if (low_by != Low::samples && best.ok) {
        const Solution<double>& s = c.solution[chosen];
        const V up = p.R.row[2];
        const double highest_minus = quadrature::refined_max(
            [&](double u) {
                V x, dx;
                position_velocity(s, u, x, dx);
                return -dot(up, x);
            },
            // (the descent's own: 33 samples, brackets to 1e-6, a height within about 1e-12 z'' of the extreme's)
            low_by == Low::measured ? quadrature::samples(static_cast<double>(s.rho.k)) : quadrature::samples(static_cast<double>(s.rho.k), 32),
            low_by == Low::measured ? 1e-15 : 1e-6);
        best.low = std::min(floor, -highest_minus);
        if (floor_weight > 0) best.cost = best.length + floor_weight * (floor - best.low);
    }
    // a branch refused by max_degree leaves the segment's completeness undecided in its certificate: such a
    // choice only where no other carries the motion on (a large cost, not infeasible)
    if (best.ok && (c.branch[0].refused || c.branch[1].refused)) best.cost += 1e6;
    return best;
}

V rolled(const std::array<V, 2>& level, double th) { return std::cos(th) * level[0] + std::sin(th) * level[1]; }

/// The initial tangent at angles (a, b) from the first chord's direction (its component off o_0).
V tangent_at(const V& chord, const V& o0, double a, double b) {
    V e1 = chord - dot(chord, o0) * o0;
    if (!(norm(e1) > 1e-12 * norm(chord))) e1 = level_frame(o0)[0];
    e1 = e1 / norm(e1);
    const V e2 = cross(o0, e1), e3 = o0;
    return std::cos(b) * (std::cos(a) * e1 + std::sin(a) * e2) + std::sin(b) * e3;
}

/// The terms on which a later step's motion (dip over the keys' mean distance, length over the chord)
/// replaces the one so far: it dips less and is at most dip_length_price times as long -- at any length
/// when it brings a dip deeper than deep_dip within it (keyed rolls that loop below the keys whatever the
/// tangent keep their length).
bool replaces(double dip_now, double length_now, double dip_new, double length_new, const Choice_options& opt) {
    const bool fixes_deep = dip_now > opt.deep_dip && !(dip_new > opt.deep_dip);
    return dip_new < dip_now && (fixes_deep || length_new <= opt.dip_length_price * length_now);
}

struct Problem {
    const Motion_freedom& m;
    double tol;
    const Choice_options& opt;
    std::vector<std::array<V, 2>> level;  // the level frame of each node
    double chord = 0;
    double floor = 0;       // the lowest key's height (z): the motion should not dip below it
    bool penalize = true;   // the cost includes the floor's penalty (false: the length alone)
    bool true_low = false;  // the floor penalty of the searched lowest point (Low::searched), not the 33 heights'
    int count = 0;
    int reached = 0;   // the most segments any motion tried got through
    double heavy = 0;  // > 0: the floor penalty's weight in place of opt.floor_weight (the descent continued from a dipping motion)
    double weight() const { return penalize ? (heavy > 0 ? heavy : opt.floor_weight) : 0.0; }

    /// The frame of node k at roll th (keyed nodes: as given).
    std::array<V, 2> frame(std::size_t k, double th) const {
        if (m.frame[k]) return *m.frame[k];
        const V o = m.p[k] / norm(m.p[k]);
        const V u = rolled(level[k], th);
        return {u, cross(o, u)};
    }

    /// The segments of the last evaluate(): a call that changes only the rolls from node j on
    /// reuses segments 0 .. j-2 (segment k depends on t0 and the rolls of nodes 1 .. k+1 alone), the
    /// same numbers added in the same order -- so the coordinate descent, which moves one roll at a
    /// time, costs O(n) segments per step only for the first nodes' rolls
    struct Memo {
        bool valid = false;
        V t0;
        double weight = 0;
        bool true_low = false;
        std::vector<double> th;
        std::vector<Piece> seg;  ///< the segments computed, in order (up to the first infeasible one)
    } memo;

    /// The motion's length over the chord with tangent t and rolls th (one per node); labels out.
    double evaluate(const V& t0, const std::vector<double>& th, std::vector<char>* labels = nullptr) {
        std::size_t k0 = 0;  // the first segment to construct
        if (memo.valid && memo.weight == weight() && memo.true_low == true_low && memo.th.size() == th.size() && memo.t0.x == t0.x &&
            memo.t0.y == t0.y && memo.t0.z == t0.z) {
            std::size_t j = 1;
            while (j < th.size() && th[j] == memo.th[j]) ++j;
            k0 = std::min(j - 1, memo.seg.size());
        }
        memo.seg.resize(k0);
        memo.valid = true;
        memo.t0 = t0;
        memo.weight = weight();
        memo.true_low = true_low;
        memo.th = th;
        V t = t0;
        double len = 0;
        for (std::size_t k = 0; k < k0; ++k) {
            if (labels) labels->push_back(memo.seg[k].label);
            len += memo.seg[k].cost;
            t = memo.seg[k].t_f;
        }
        std::array<V, 2> a = frame(k0, k0 == 0 ? 0.0 : th[k0]);
        for (std::size_t k = k0; k + 1 < m.p.size(); ++k) {
            const std::array<V, 2> b = frame(k + 1, th[k + 1]);
            const Piece s = piece(m.p[k], a[0], a[1], m.p[k + 1], b[0], b[1], t, tol, opt.construct, count, floor, weight(),
                                  true_low ? Low::searched : Low::samples);
            if (!s.ok) return infeasible;
            memo.seg.push_back(s);
            reached = std::max(reached, static_cast<int>(k) + 1);
            if (labels) labels->push_back(s.label);
            len += s.cost;
            t = s.t_f;
            a = b;
        }
        return len / chord;
    }

    /// The length over the chord (without the floor's penalty) and the dip below the lowest key over
    /// the keys' mean distance of the motion with tangent t0 and rolls th (33 heights per segment);
    /// {infinity, infinity} where a segment has no interpolant.
    std::array<double, 2> shape_of(const V& t0, const std::vector<double>& th) {
        V t = t0;
        double len = 0, low = floor, mean = 0;
        std::array<V, 2> a = frame(0, 0.0);
        for (std::size_t k = 0; k + 1 < m.p.size(); ++k) {
            const std::array<V, 2> b = frame(k + 1, th[k + 1]);
            const Piece s = piece(m.p[k], a[0], a[1], m.p[k + 1], b[0], b[1], t, tol, opt.construct, count, floor, weight(), Low::measured);
            if (!s.ok) return {infeasible, infeasible};
            len += s.length;
            low = std::min(low, s.low);
            t = s.t_f;
            a = b;
        }
        for (const V& p : m.p) mean += norm(p) / static_cast<double>(m.p.size());
        return {len / chord, (floor - low) / mean};
    }

    /// The final unit tangent at node L (L >= 1) of the motion with tangent t0 and rolls th: segment
    /// L - 1's; a zero vector where a segment before it has no interpolant.
    V tangent_at_node(const V& t0, const std::vector<double>& th, std::size_t L) {
        V t = t0;
        std::array<V, 2> a = frame(0, 0.0);
        for (std::size_t k = 0; k < L; ++k) {
            const std::array<V, 2> b = frame(k + 1, th[k + 1]);
            const Piece s =
                piece(m.p[k], a[0], a[1], m.p[k + 1], b[0], b[1], t, tol, opt.construct, count, floor, weight());  // (the branches evaluate() picks)
            if (!s.ok) return V(0, 0, 0);
            t = s.t_f;
            a = b;
        }
        return t;
    }

    struct Partial {
        double length = 0;
        V t;
        std::array<V, 2> frame;
        std::vector<double> th;
    };

    /// Beam search over the free nodes' rolls for one initial tangent; th out.  With `upto` > 0 the
    /// rolls of nodes 1 .. upto are th_out's as given, the search runs over the later ones.
    double beam(const V& t0, std::vector<double>& th_out, std::size_t upto = 0) {
        const std::size_t n = m.p.size();
        std::vector<Partial> cur{Partial{0, t0, frame(0, 0), upto > 0 ? th_out : std::vector<double>(n, 0.0)}};
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const bool free = !m.frame[k + 1] && k + 1 > upto;
            const int R = free ? opt.rolls : 1;
            std::vector<Partial> next;
            for (const Partial& P : cur)
                for (int r = 0; r < R; ++r) {
                    const double th = free ? -pi + 2 * pi * r / R : P.th[k + 1];
                    const std::array<V, 2> b = frame(k + 1, th);
                    const Piece s = piece(m.p[k], P.frame[0], P.frame[1], m.p[k + 1], b[0], b[1], P.t, tol, opt.construct, count, floor, weight());
                    if (!s.ok) continue;
                    Partial Q = P;
                    Q.length += s.cost;
                    Q.t = s.t_f;
                    Q.frame = b;
                    Q.th[k + 1] = th;
                    next.push_back(std::move(Q));
                }
            if (next.empty()) return infeasible;
            reached = std::max(reached, static_cast<int>(k) + 1);
            std::stable_sort(next.begin(), next.end(), [](const Partial& x, const Partial& y) { return x.length < y.length; });
            // keep the B shortest whose rolls at this node are at least 2.5 grid steps apart
            cur.clear();
            for (Partial& Q : next) {
                bool near = false;
                for (const Partial& P : cur) near = near || (free && std::abs(P.th[k + 1] - Q.th[k + 1]) < 2.5 * 2 * pi / R);
                if (!near) cur.push_back(std::move(Q));
                if (static_cast<int>(cur.size()) >= (free ? opt.beam : 1)) break;
            }
        }
        th_out = cur.front().th;
        return cur.front().length / chord;
    }
};

}  // namespace

std::array<Vec3<double>, 2> level_frame(const Vec3<double>& p) {
    const V o = p / norm(p);
    V u = cross(V(0, 0, 1), o);
    if (!(norm(u) > 1e-9)) u = cross(V(1, 0, 0), o);
    u = u / norm(u);
    return {u, cross(o, u)};
}

namespace {

/// The second half of search(): coordinate descent on (a, b) and the free rolls from the beam's motion,
/// then the steps that keep the motion above its lowest key.  In a tied descent the coordinates marked in
/// `tied` are not moved but solved by `tie` after each move (false where no solution is near: infeasible).
struct Refinement {
    Problem& pb;
    const Motion_freedom& m;
    const Choice_options& opt;
    const V& chord0;
    const V& o0;
    double& a;
    double& b;
    std::vector<double>& th;
    std::size_t n = m.p.size();
    double best = infeasible;
    std::vector<bool> tied = std::vector<bool>(n + 1, false);  ///< by coordinate: 0 a, 1 b, d >= 2 the roll of node d - 1
    std::function<bool(double, double&, std::vector<double>&)> tie;

    double J(double a_, double b_, const std::vector<double>& th_) { return pb.evaluate(m.t_i ? *m.t_i : tangent_at(chord0, o0, a_, b_), th_); }
    double Jt(double a_, double& b_, std::vector<double>& th_) { return tie && !tie(a_, b_, th_) ? infeasible : J(a_, b_, th_); }

    /// (past `limit` constructions, or the search's budget, no more steps: the motion so far is taken)
    void descend(double h0, int limit = std::numeric_limits<int>::max()) {
        best = Jt(a, b, th);
        for (double h = h0; h > 1e-5 && pb.count <= opt.max_constructions && pb.count <= limit;) {
            bool improved = false;
            for (std::size_t d = 0; d < n + 1 && !improved; ++d) {
                if (d < 2 ? m.t_i.has_value() : m.frame[d - 1].has_value()) continue;  // a fixed parameter (d >= 2: node d - 1)
                if (tied[d]) continue;
                for (double sg : {1.0, -1.0}) {
                    double a2 = a, b2 = b;
                    std::vector<double> th2 = th;
                    (d == 0 ? a2 : d == 1 ? b2 : th2[d - 1]) += sg * h;
                    const double j = Jt(a2, b2, th2);
                    if (j < best) {
                        best = j, a = a2, b = b2, th = th2;
                        improved = true;
                        break;
                    }
                }
            }
            if (!improved) h /= 2;
        }
    }

    /// The slope (z of the unit tangent) at node K with tangent t0 at node 0 and the rolls th_, node K's
    /// roll set to x; NaN where the motion has no tangent there.
    double slope_at(std::size_t K, const V& t0, const std::vector<double>& th_, double x) {
        std::vector<double> th2 = th_;
        th2[K] = x;
        const V t = pb.tangent_at_node(t0, th2, K);
        return norm(t) > 0 ? t.z / norm(t) : std::numeric_limits<double>::quiet_NaN();
    }

    /// The rolls of node K nearest th_[K] at which the tangent there (with tangent t0 at node 0) changes
    /// sign, nearest first, at most `most`: a scan of +-window rad in steps of 0.025, then bisection to
    /// |t.z| < 1e-13 or to the last bits of a jump where the branch changes (`jumps`: taken too, else
    /// skipped -- a motion at a jump is ill-conditioned: written as decimals it may take the other branch);
    /// a stretch without interpolant skipped.
    std::vector<double> level_rolls(std::size_t K, const V& t0, const std::vector<double>& th_, double window, std::size_t most, bool jumps) {
        auto tz = [&](double x) { return slope_at(K, t0, th_, x); };
        std::vector<double> found;
        const double guess = th_[K], z0 = tz(guess);
        if (!std::isfinite(z0)) return found;
        const int steps = static_cast<int>(window / 0.025 + 0.5);
        for (int q = 1; q <= steps && found.size() < most; ++q)
            for (double sg : {1.0, -1.0}) {
                double lo = guess + sg * 0.025 * (q - 1), hi = guess + sg * 0.025 * q, zlo = q == 1 ? z0 : tz(lo);
                const double zhi = tz(hi);
                if (!std::isfinite(zlo) || !std::isfinite(zhi) || (zhi > 0) == (zlo > 0)) continue;
                bool gap = false;
                for (int it = 0; it < 60 && std::abs(zlo) >= 1e-13 && !gap; ++it) {
                    const double mid = 0.5 * (lo + hi), zm = tz(mid);
                    if (!std::isfinite(zm)) gap = true;
                    else if ((zm > 0) == (zlo > 0)) lo = mid, zlo = zm;
                    else hi = mid;
                }
                if (!gap && (jumps || std::abs(zlo) < 1e-10) && found.size() < most) found.push_back(lo);
            }
        return found;
    }

    void flatten() {
        // a motion through its lowest key along a sloping tangent dips below it (on one side or the other):
        // where the chosen motion dips and the tangent at the lowest key is free -- t_i at node 0, the roll of
        // node L (which turns segment L - 1's final tangent) -- that tangent is made horizontal, and the motion
        // taken when it dips less and is at most dip_length_price times as long
        if (pb.penalize && opt.floor_weight > 0 && opt.flatten_lowest_tangent) {
            const V t_now = m.t_i ? *m.t_i : tangent_at(chord0, o0, a, b);
            const std::array<double, 2> now = pb.shape_of(t_now, th);
            std::size_t L = 0;
            for (std::size_t k = 1; k < n; ++k)
                if (m.p[k].z < m.p[L].z) L = k;
            if (now[1] > 0 && L == 0 && !m.t_i) {
                // tangent_at(a, b) = cos b (cos a e1 + sin a e2) + sin b o0: its z is 0 at tan b = -(cos a e1.z + sin a e2.z) / o0.z
                const V e = tangent_at(chord0, o0, a, 0.0);
                const double b0 = std::abs(o0.z) > 1e-12 ? std::atan(-e.z / o0.z) : b;
                const V t_flat = tangent_at(chord0, o0, a, b0);
                const std::array<double, 2> flat = pb.shape_of(t_flat, th);
                if (flat[1] < now[1] && flat[0] <= opt.dip_length_price * now[0]) b = b0;
            } else if (now[1] > 0 && L > 0 && !m.frame[L]) {
                std::vector<double> th2 = th;
                const std::vector<double> r = level_rolls(L, t_now, th, 0.6, 1, true);
                if (!r.empty()) {
                    th2[L] = r[0];
                    const std::array<double, 2> flat = pb.shape_of(t_now, th2);
                    if (flat[1] < now[1] && flat[0] <= opt.dip_length_price * now[0]) th = th2;
                }
            }
        }
    }

    void heavy_descent() {
        // a motion that still dips deeper than dip_allowance: the descent continued from it with the heavy
        // weight, on the same terms as the heavy search of choose_motion (which starts from its own beam and
        // ends in longer motions: from the short motion the descent finds a shallow one near it)
        if (pb.penalize && opt.heavy_floor_weight > opt.floor_weight) {
            const std::array<double, 2> now = pb.shape_of(m.t_i ? *m.t_i : tangent_at(chord0, o0, a, b), th);
            if (now[1] > opt.dip_allowance) {
                const double a0 = a, b0 = b;
                const std::vector<double> th0 = th;
                pb.heavy = opt.heavy_floor_weight;
                descend(0.05);
                const std::array<double, 2> after = pb.shape_of(m.t_i ? *m.t_i : tangent_at(chord0, o0, a, b), th);
                if (!replaces(now[1], now[0], after[1], after[0], opt)) a = a0, b = b0, th = th0, pb.heavy = 0;
            }
        }
    }

    /// Where the motion with tangent t0 and rolls th_ dips deepest (Low::measured): the segment, and the
    /// slopes (z of the unit tangent) at its two ends; segment n (none) where no segment has an interpolant.
    struct Deepest {
        std::size_t segment;
        double low, slope_start, slope_end;
    };
    Deepest deepest(const V& t0, const std::vector<double>& th_) {
        Deepest d{n, infeasible, 0, 0};
        V t = t0;
        std::array<V, 2> fa = pb.frame(0, 0.0);
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const std::array<V, 2> fb = pb.frame(k + 1, th_[k + 1]);
            const Piece s =
                piece(m.p[k], fa[0], fa[1], m.p[k + 1], fb[0], fb[1], t, pb.tol, opt.construct, pb.count, pb.floor, pb.weight(), Low::measured);
            if (!s.ok) return {n, infeasible, 0, 0};
            if (s.low < d.low) d = {k, s.low, t.z / norm(t), s.t_f.z / norm(s.t_f)};
            t = s.t_f;
            fa = fb;
        }
        return d;
    }

    /// The roll of node K solved for a horizontal tangent there (with tangent t0 at node 0) by the secant
    /// method from its value, within +-0.6 rad; false where it leaves that window or stalls.
    bool level_roll(std::size_t K, const V& t0, std::vector<double>& th_) {
        auto tz = [&](double x) { return slope_at(K, t0, th_, x); };
        const double guess = th_[K], z0 = tz(guess);
        if (!std::isfinite(z0)) return false;
        if (std::abs(z0) < 1e-13) return true;
        double x0 = guess, f0 = z0, x1 = x0 + 1e-3, f1 = tz(x1);
        for (int it = 0; it < 24 && std::isfinite(f1) && f1 != f0; ++it) {
            const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
            if (!(std::abs(x2 - guess) < 0.6)) break;
            x0 = x1, f0 = f1, x1 = x2, f1 = tz(x2);
            if (std::abs(f1) < 1e-13) {
                th_[K] = x1;
                return true;
            }
        }
        return false;
    }

    void hold_level() {
        // a motion through a low key along a sloping tangent dips below it on one side whatever the penalty
        // (by about slope^2 times the radius of curvature: the descents leave slopes of 1e-3 to 1e-6): where
        // it still dips, the descent again with the tangent held horizontal at the lowest key L -- the roll of
        // node L (or t_i's angle b at node 0) solved for it after each move by the secant method -- taken on
        // the same terms.  Where it then still dips, the node next to the deepest dip (a key just above the
        // floor left steeply downhill, or reached steeply uphill) is held level too, and the descent runs
        // again: up to three held nodes.  The newly held roll starts from the level roll nearest its value (a
        // scan of the whole turn; Choice_options::level_starts of them, the shortest motion taken).  The
        // tangent at node K depends on t_i and the rolls up to K alone: the held rolls are solved in the
        // order of the nodes.
        if (!(pb.penalize && opt.floor_weight > 0 && opt.flatten_lowest_tangent)) return;
        std::size_t L = 0;
        for (std::size_t k = 1; k < n; ++k)
            if (m.p[k].z < m.p[L].z) L = k;
        auto t_of = [&](double a_, double b_) { return m.t_i ? *m.t_i : tangent_at(chord0, o0, a_, b_); };
        auto free_tangent = [&](std::size_t K) { return K > 0 ? !m.frame[K] : !m.t_i; };
        // the held tangents made horizontal in the order of the nodes (t_i's b in closed form; a roll by the
        // secant method from its value); false where one has no solution near
        auto solve = [&](const std::vector<std::size_t>& held, double a_, double& b_, std::vector<double>& th_) {
            for (std::size_t K : held) {
                if (K == 0) {
                    // tangent_at(a, b) = cos b (cos a e1 + sin a e2) + sin b o0: its z is 0 at tan b = -(cos a e1.z + sin a e2.z) / o0.z
                    if (!(std::abs(o0.z) > 1e-12)) return false;
                    b_ = std::atan(-tangent_at(chord0, o0, a_, 0.0).z / o0.z);
                } else if (!level_roll(K, t_of(a_, b_), th_)) {
                    return false;
                }
            }
            return true;
        };
        std::vector<std::size_t> level;  // the held nodes, ascending
        std::vector<std::size_t> tried;
        std::size_t next = L;
        for (int round = 0; round < 3; ++round) {
            if (!free_tangent(next) || std::find(tried.begin(), tried.end(), next) != tried.end()) return;
            tried.push_back(next);
            const std::array<double, 2> now = pb.shape_of(t_of(a, b), th);
            if (!(now[1] > 0)) return;
            std::vector<std::size_t> held = level;
            held.insert(std::upper_bound(held.begin(), held.end(), next), next);
            const double a0 = a, b0 = b;
            const std::vector<double> th0 = th;
            // the starts: the newly held tangent level (node 0: t_i's b; else each of the nearest level rolls)
            std::vector<double> starts{0.0};
            if (next > 0) starts = level_rolls(next, t_of(a0, b0), th0, pi, opt.level_starts, false);
            double best_a = a0, best_b = b0;
            std::vector<double> best_th = th0;
            std::array<double, 2> best_after{infeasible, infeasible};
            for (double x : starts) {
                a = a0, b = b0, th = th0;
                // (the held nodes after `next` solved again; where the later segments then have no interpolant,
                // their free rolls searched again by the beam)
                std::vector<std::size_t> others;
                for (std::size_t K : held)
                    if (K != next || next == 0) others.push_back(K);
                if (next > 0) th[next] = x;
                if (!solve(others, a, b, th)) continue;
                if (!(J(a, b, th) < infeasible) && !(pb.beam(t_of(a, b), th, next) < infeasible)) continue;
                tie = [&](double a_, double& b_, std::vector<double>& th_) { return solve(held, a_, b_, th_); };
                tied.assign(n + 1, false);
                for (std::size_t K : held) tied[K == 0 ? 1 : K + 1] = true;
                // (a held descent solves its held rolls at every move: a sixteenth of the search's budget each)
                descend(0.05, pb.count + opt.max_constructions / 16);
                tie = nullptr;
                tied.assign(n + 1, false);
                if (!(best < infeasible)) continue;
                const std::array<double, 2> after = pb.shape_of(t_of(a, b), th);
                // (of the motions taken on the terms of the heavy search, the shortest of those within deep_dip, else the shortest)
                if (!replaces(now[1], now[0], after[1], after[0], opt)) continue;
                const bool deep = after[1] > opt.deep_dip, best_deep = best_after[1] > opt.deep_dip;
                if (best_after[0] == infeasible || (deep == best_deep ? after[0] < best_after[0] : !deep))
                    best_after = after, best_a = a, best_b = b, best_th = th;
            }
            const bool taken = best_after[0] < infeasible;
            if (taken) a = best_a, b = best_b, th = best_th, level = held;
            else a = a0, b = b0, th = th0;
            // the next node to hold: the end of the deepest dipping segment that leaves it downhill or reaches it uphill
            const Deepest d = deepest(t_of(a, b), th);
            if (d.segment >= n || !(d.low < pb.floor)) return;
            next = d.slope_start < 0 && !(d.slope_end > -d.slope_start) ? d.segment : d.segment + 1;
            if (!free_tangent(next) || std::find(tried.begin(), tried.end(), next) != tried.end())
                next = next == d.segment ? d.segment + 1 : d.segment;
        }
    }

    void run() {
        // twice: on the cost whose floor penalty is taken at the 33 heights, then from its optimum on the cost
        // whose penalty is the searched lowest point (Low::searched: a dip between the heights is seen).  The
        // second alone, from the beam's motion, ends in other optima, some dipping deeper.
        descend(0.05);
        pb.true_low = true;
        descend(0.05);
        flatten();
        heavy_descent();
        hold_level();
    }
};

namespace {
/// What the user gave is checked before anything is chosen, as a keyed spline's is: a keyed frame and t_i that
/// no segment can take was "no interpolant for any roll tried" (exit 4), naming no field or another node's roll.
void check_given(const Motion_freedom& m, double tolerance) {
    for (std::size_t k = 0; k < m.p.size(); ++k) {
        if (!m.frame[k]) continue;
        try {
            complete_frame(m.p[k], (*m.frame[k])[0], (*m.frame[k])[1], "i", tolerance);
        } catch (const Input_error& e) {
            const std::string node = "nodes[" + std::to_string(k) + "].";
            std::string f;  // (p_i, u_i, v_i, "u_i, v_i" as the node's fields)
            for (std::size_t at = 0; at < e.field.size(); ++at) {
                const bool name = (e.field[at] == 'p' || e.field[at] == 'u' || e.field[at] == 'v') && e.field.compare(at + 1, 2, "_i") == 0;
                f += name ? node + e.field[at] : std::string(1, e.field[at]);
                at += name ? 2 : 0;
            }
            throw Input_error(f, std::string(e.what()).substr(e.field.size() + 2));
        }
    }
    if (m.t_i) check_initial_tangent(*m.t_i, m.p[0] / norm(m.p[0]), tolerance);
}
}  // namespace

Motion_choice search(const Motion_freedom& m, double tolerance, const Choice_options& opt) {
    const std::size_t n = m.p.size();
    if (n < 2 || m.frame.size() != n) throw Input_error("nodes", "a spline needs at least 2 nodes");
    // (the search's cost grows with the square of the free rolls; with every roll keyed, t_i alone is chosen at a
    // chain of constructions a try: 64 keyed nodes take well under a second -- the fourteenth red team's C1 counted
    // 33 keyed nodes as "with rolls or t_i left free")
    std::size_t free_rolls = 0;
    for (std::size_t k = 0; k < m.frame.size(); ++k) free_rolls += !m.frame[k];
    if (free_rolls > 0 ? n > max_chosen_nodes : n > 2 * max_chosen_nodes)
        throw Input_error("nodes", std::to_string(n) + " nodes with " +
                                       (free_rolls > 0 ? std::to_string(free_rolls) + " roll(s) left free" : std::string("t_i left free")) +
                                       ": rmdf chooses them for at most " + std::to_string(free_rolls > 0 ? max_chosen_nodes : 2 * max_chosen_nodes) +
                                       " nodes (the search grows with the count" + (free_rolls > 0 ? "'s square" : "") +
                                       "); key the rolls and t_i, or split the motion");
    if (!m.frame[0]) throw Input_error("nodes[0]", "the first node's frame (u, v) must be given: the motion starts there");
    Problem pb{m, tolerance, opt, {}, 0, m.p[0].z, true, false, 0, 0, 0, {}};
    for (std::size_t k = 0; k < n; ++k) {
        pb.floor = std::min(pb.floor, m.p[k].z);
        if (!(norm(m.p[k]) > 0)) throw Input_error("nodes[" + std::to_string(k) + "].p", "zero vector (the distance |p| must be positive)");
        pb.level.push_back(level_frame(m.p[k]));
        if (k + 1 < n) pb.chord += norm(m.p[k + 1] - m.p[k]);
    }
    if (!(pb.chord > 0)) throw Input_error("nodes", "every node is at the same position");
    check_given(m, tolerance);
    const V o0 = m.p[0] / norm(m.p[0]), chord0 = m.p[1] - m.p[0];
    bool any_free = false;
    for (std::size_t k = 1; k < n; ++k) any_free = any_free || !m.frame[k];

    // the parameters: tangent angles (a, b) when t_i is free, one roll per free node
    std::vector<double> th(n, 0.0);
    double a = 0, b = 0, best = infeasible;
    // the initial directions tried, as angles (a, b) about the first chord (tangent_at): a grid around
    // it; with every roll keyed (each try is one chain of constructions) also directions spread over the
    // whole sphere, for the rolls then leave few directions a motion
    std::vector<std::array<double, 2>> tries;
    const int T = m.t_i ? 0 : (any_free ? opt.tangent_grid : opt.keyed_tangent_grid);
    const double step = T > 0 ? 0.6 / T : 0;
    for (int ia = -T; ia <= T; ++ia)
        for (int ib = -T; ib <= T; ++ib) tries.push_back({ia * step, ib * step});
    if (!m.t_i && !any_free)
        for (int k = 0; k < opt.keyed_sphere; ++k) {  // a Fibonacci lattice on the sphere, poles (along o_0) left out
            const double z = 1 - 2 * (k + 0.5) / opt.keyed_sphere;
            if (std::abs(z) < 0.999) tries.push_back({std::fmod(2.399963229728653 * k, 2 * pi) - pi, std::asin(z)});
        }
    for (const auto& ab : tries) {
        const V t = m.t_i ? *m.t_i : tangent_at(chord0, o0, ab[0], ab[1]);
        std::vector<double> x;
        const double j = pb.beam(t, x);
        if (j < best) best = j, a = ab[0], b = ab[1], th = x;
    }
    if (!(best < infeasible)) {
        const int s = pb.reached;  // the first segment no motion got through
        // (a segment whose ends lie on one ray from the object within 1e-12, o_f = o_i to double's eye: a
        // fact about double, not the data, whose exact directions may differ; the thirteenth red team's N3)
        if (s >= 0 && s + 1 < static_cast<int>(n)) {
            const std::size_t k = static_cast<std::size_t>(s);
            if (norm(m.p[k] / norm(m.p[k]) - m.p[k + 1] / norm(m.p[k + 1])) < 1e-12)
                throw Double_limit("nodes[" + std::to_string(k + 1) + "].p",
                                   "segment " + std::to_string(s) + " (nodes " + std::to_string(s) + " -> " + std::to_string(s + 1) +
                                       ") runs along one ray from the object within 1e-12, where the rolls and t_i, chosen in double, "
                                       "give no curve (o_f = o_i in double)",
                                   "give t_i and every node's u and v (a keyed spline: certify decides it exactly), or move a node off the ray");
        }
        std::string why = "no interpolant for any ";
        why += m.t_i ? "roll tried" : (any_free ? "initial tangent and roll tried" : "initial tangent tried");
        if (s + 1 < static_cast<int>(n) && m.frame[static_cast<std::size_t>(s) + 1])
            why += "; node " + std::to_string(s + 1) + "'s roll is keyed: freeing it (give its p only) lets rmdf choose it";
        if (m.t_i) why += "; leaving t_i out lets rmdf choose the initial tangent";
        throw Spline_error(s, why);
    }
    Refinement{pb, m, opt, chord0, o0, a, b, th, n, infeasible, std::vector<bool>(n + 1, false), nullptr}.run();
    Motion_choice c;
    c.t_i = m.t_i ? *m.t_i : tangent_at(chord0, o0, a, b);
    for (std::size_t k = 0; k < n; ++k) {
        const std::array<V, 2> f = pb.frame(k, th[k]);
        c.u.push_back(f[0]);
        c.v.push_back(f[1]);
    }
    // (the labels of the chosen cost; the length alone, without the floor's penalty)
    pb.evaluate(c.t_i, th, &c.labels);
    const double chosen_weight = pb.weight();
    pb.penalize = false;
    c.length_over_chord = 0;
    {
        V t = c.t_i;
        double low = pb.floor, mean = 0;
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const Piece s = piece(m.p[k], c.u[k], c.v[k], m.p[k + 1], c.u[k + 1], c.v[k + 1], t, tolerance, opt.construct, pb.count, pb.floor,
                                  chosen_weight, Low::measured);  // (the branches of the chosen cost; the lowest point as the shape measures it)
            c.length_over_chord += s.length / pb.chord;
            low = std::min(low, s.low);
            t = s.t_f;
        }
        for (std::size_t k = 0; k < n; ++k) mean += norm(m.p[k]) / static_cast<double>(n);
        c.dip_relative = (pb.floor - low) / mean;
    }
    c.constructions = pb.count;
    return c;
}

}  // namespace

namespace {

Motion_choice choose_at(const Motion_freedom& m, double tolerance, const Choice_options& opt) {
    // the least length with a light floor penalty; where that motion still dips deeper than
    // Choice_options::dip_allowance, the search again with the heavy weight, whose motion is taken when
    // it dips less and is at most dip_length_price times as long, or whatever its length when it brings
    // a dip deeper than deep_dip within it.  A heavy weight from the start costs
    // length everywhere (scripts/natural_keys.py: p90 of length over chord 1.14 -> 1.52 at weight 100):
    // its beam keeps other partial motions and the descent stops in longer optima
    Motion_choice light = search(m, tolerance, opt);
    if (!(light.dip_relative > opt.dip_allowance) || !(opt.heavy_floor_weight > opt.floor_weight) || light.constructions >= opt.max_constructions)
        return light;
    Choice_options heavy_opt = opt;
    heavy_opt.floor_weight = opt.heavy_floor_weight;
    heavy_opt.max_constructions = opt.max_constructions - light.constructions;  // (one budget for both searches)
    Motion_choice heavy;
    try {
        heavy = search(m, tolerance, heavy_opt);
    } catch (const Spline_error&) {
        return light;
    }
    heavy.constructions += light.constructions;
    light.constructions = heavy.constructions;
    // the heavy motion on the terms of replaces()
    return replaces(light.dip_relative, light.length_over_chord, heavy.dip_relative, heavy.length_over_chord, opt) ? heavy : light;
}

}  // namespace

Motion_choice choose_motion(const Motion_freedom& m, double tolerance, const Choice_options& opt) {
    // where the motion still dips deeper than deep_dip, the whole choice again on the fine grid of rolls
    // (Choice_options::fine_rolls), taken on the same terms as the heavy search's
    Motion_choice c = choose_at(m, tolerance, opt);
    if (!(c.dip_relative > opt.deep_dip) || !(opt.fine_rolls > opt.rolls) || c.constructions >= opt.max_constructions) return c;
    Choice_options fine_opt = opt;
    fine_opt.rolls = opt.fine_rolls;
    fine_opt.max_constructions = opt.max_constructions - c.constructions;
    Motion_choice f;
    try {
        f = choose_at(m, tolerance, fine_opt);
    } catch (const Spline_error&) {
        return c;
    }
    f.constructions += c.constructions;
    c.constructions = f.constructions;
    return replaces(c.dip_relative, c.length_over_chord, f.dip_relative, f.length_over_chord, opt) ? f : c;
}

Motion_shape measure_shape(const std::vector<Spline_segment<double>>& sp, const std::vector<Vec3<double>>& keys) {
    Motion_shape s;
    double mean = 0;
    s.lowest_key_z = keys.empty() ? 0 : keys[0].z;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        mean += norm(keys[k]) / static_cast<double>(keys.size());
        s.lowest_key_z = std::min(s.lowest_key_z, keys[k].z);
        if (k + 1 < keys.size()) {
            s.chord += norm(keys[k + 1] - keys[k]);
            // (atan2(|a x b|, a . b): acos of the cosine lost 1e-16 / angle, keys 1e-8 rad apart read 0)
            const V a = keys[k] / norm(keys[k]), b = keys[k + 1] / norm(keys[k + 1]);
            s.great_circle += std::atan2(norm(cross(a, b)), dot(a, b));
        }
    }
    s.lowest_z = s.lowest_key_z;
    for (std::size_t j = 0; j < sp.size(); ++j) {
        // (the rule and the search of the certificate's shape, rmdf/numeric/quadrature.hpp)
        const Solution<double>& sol = sp[j].c.solution[sp[j].chosen];
        const double k = static_cast<double>(sol.rho.k);
        const quadrature::Values<2> m = quadrature::integrate<2>(
            [&](double t) {
                const Frame_jet<double> f = evaluate(sol, t);
                return quadrature::Values<2>{norm(f.velocity), norm(f.do_)};
            },
            k);
        s.length += m[0];
        s.sweep += m[1];
        const std::vector<double> ts = quadrature::samples(k);
        const double at = static_cast<double>(j);
        s.lowest_z = std::min(s.lowest_z, -quadrature::refined_max([&](double t) { return -evaluate_spline(sp, at + t).position.z; }, ts));
        s.horizon_tilt = std::max(s.horizon_tilt, quadrature::refined_max(
                                                      [&](double t) {
                                                          const Frame_jet<double> f = evaluate_spline(sp, at + t);
                                                          return std::asin(std::min(1.0, std::abs(f.u.z) / norm(f.u)));
                                                      },
                                                      ts));
    }
    s.length_over_chord = s.chord > 0 ? s.length / s.chord : 0;
    s.sweep_over_great_circle = s.great_circle > 0 ? s.sweep / s.great_circle : 0;
    s.below_lowest_key = great_circle::dip_below(s.lowest_key_z, s.lowest_z, mean);  // (the certificate's rule)
    s.below_relative = mean > 0 ? s.below_lowest_key / mean : 0;
    return s;
}

}  // namespace rmdf
