// Camera motions a person would fly: the free parameters of a G1 RMDF spline chosen by rmdf, and
// the measures of a motion's shape a camera operator judges it by.
//
// A rotation-minimizing camera picks up roll equal to the solid angle its view direction encloses,
// so keyed level horizons demand roll the scheme can only produce through the path's shape (long
// detours).  Left free, the roll at a node, the initial tangent t_i and the branch of each segment
// (beta_A or beta_B, where both satisfy (35)) decide the shape.  The measure minimized is the
// path length over the chord polyline through the keys: it is what an operator sees first (a path
// twice the polyline loops), it is cheap and smooth in the free parameters, and on natural scenes
// the view sweep over the great-circle angles follows it (docs/motions.md: the table
// of scripts/natural_keys.py).  Everything here is double: the choice is then written as exact
// decimals and certified as any keyed spline.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "rmdf/numeric/spline.hpp"

namespace rmdf {

/// What a spline's input fixes: every position; the frame (u, v) of node 0 and of every keyed
/// node (std::nullopt: its roll is free); the initial tangent (std::nullopt: free).
struct Motion_freedom {
    std::vector<Vec3<double>> p;
    std::vector<std::optional<std::array<Vec3<double>, 2>>> frame;
    std::optional<Vec3<double>> t_i;
};

/// rmdf's choice: the initial tangent, every node's frame (keyed ones as given), the branch
/// label of each segment, and the measure reached.
struct Motion_choice {
    Vec3<double> t_i;
    std::vector<Vec3<double>> u, v;
    std::vector<char> labels;
    double length_over_chord = 0;
    double dip_relative = 0;  ///< how far it dips below the lowest key (sampled), over the keys' mean distance
    int constructions = 0;    ///< how many segment constructions the search ran
};

/// The most nodes whose free rolls and t_i the search chooses: its time grows steeply with the count
/// (a rising orbit: 16 keys 0.5 s, 32 keys 4.6 s, 48 keys 39 s; Choice_options::max_constructions
/// bounds it).
inline constexpr std::size_t max_chosen_nodes = 32;

/// The search's effort: R rolls per free node on a grid (beam of B partial motions kept by
/// length), tangents on a (2T + 1)^2 grid of angles around the first chord (keyed rolls: a finer
/// grid and `keyed_sphere` directions spread over the sphere), then coordinate descent on every
/// continuous parameter (steps 0.05 rad halved to 1e-5).
struct Choice_options {
    /// The search's budget, in segment constructions (about 3 us each): past it the descents take no
    /// more steps and the motion found so far is the choice (a natural scene of 3-5 keys takes 20,000 to
    /// 100,000; 32 keys of an orbit took 14.7 million, 46 s).  Counted, not timed: the same input
    /// gives the same choice on every machine.
    int max_constructions = 1 << 20;
    int rolls = 96;
    /// A motion that still dips deeper than `deep_dip` is chosen again with this many rolls per free node
    /// (the dip and the length depend on the roll more finely than 96 steps resolve), and that motion
    /// taken on the terms of the heavy search.
    int fine_rolls = 360;
    int beam = 8;
    int tangent_grid = 1;
    int keyed_tangent_grid = 4;
    int keyed_sphere = 400;
    /// The cost of dipping below the lowest key (world up +Z): the length plus this weight times the
    /// dip, in the same units (0: the length alone).  scripts/natural_keys.py measures the price.
    double floor_weight = 10;
    /// A motion that dips deeper than this fraction of the keys' mean distance is searched again
    /// with `heavy_floor_weight`, and that motion taken when it dips less and is at most
    /// `dip_length_price` times as long -- at any length when it brings a dip deeper than `deep_dip`
    /// within it.
    double dip_allowance = 1e-5;
    double heavy_floor_weight = 1000;
    double dip_length_price = 1.2;
    double deep_dip = 1e-3;
    /// A motion that still dips has its tangent at the lowest key made horizontal where that tangent is
    /// free (t_i at node 0, else the lowest node's roll), and then the descent runs again with that
    /// tangent held horizontal (the roll, or t_i's elevation, solved for it after each move); where it
    /// still dips, the tangent next to the deepest dip is held too (up to three nodes); each taken on the
    /// same terms.
    bool flatten_lowest_tangent = true;
    /// How many level rolls of a newly held node (the nearest first) each start a held descent, the
    /// shortest motion taken (1: the nearest alone).
    int level_starts = 1;
    Construct_options construct = flying_options();
};

/// Chooses the free parameters of the least cost (length over the chord polyline, plus the floor's
/// penalty: Choice_options::floor_weight) among the motions
/// whose every segment admits an interpolant.  Deterministic.
/// \throws Spline_error naming the first segment that blocks every motion tried, and saying which
///         node's roll to free; Input_error for bad data (a node's frame, a tangent along o_0).
Motion_choice choose_motion(const Motion_freedom& m, double tolerance, const Choice_options& opt = {});

/// The level frame at position p (z up): u = (z x o)/|z x o| (the image x-axis horizontal), v =
/// o x u (image up has a positive z component); at o = +-z, u = (x x o)/|x x o|.
std::array<Vec3<double>, 2> level_frame(const Vec3<double>& p);

/// The shape of a motion as a camera operator judges it.
struct Motion_shape {
    double length = 0, chord = 0, length_over_chord = 0;              ///< path length, polyline through the keys
    double sweep = 0, great_circle = 0, sweep_over_great_circle = 0;  ///< integral of |o'|, sum of angles(o_k, o_k+1)
    double horizon_tilt = 0;  ///< max over the motion of the angle between u (image x) and the plane z = 0, rad
    double lowest_key_z = 0, lowest_z = 0;
    double below_lowest_key = 0;  ///< max(0, lowest key's z - the motion's lowest z)
    double below_relative = 0;    ///< that over the keys' mean distance from the target
};

/// Measured on the spline's chosen curves: lengths by 16-point Gauss-Legendre per segment,
/// tilt and height at 65 samples per segment.
Motion_shape measure_shape(const std::vector<Spline_segment<double>>& sp, const std::vector<Vec3<double>>& keys);

}  // namespace rmdf
