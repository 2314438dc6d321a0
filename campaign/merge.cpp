// `rmdf fuzz-merge` and the reading side of `rmdf fuzz-report`: the lines of one campaign
// gathered from many files (shards, resumed or repeated runs), checked for completeness.
#include <cmath>
#include <glob.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/input/json_shape.hpp"
#include "rmdf/numeric/errors.hpp"

namespace rmdf {

nlohmann::json parse_campaign_line(const std::string& line) {
    Json_shape_sax shape({std::size_t(1) << 20});  // (a line of rmdf fuzz holds about a hundred values)
    if (!nlohmann::json::sax_parse(line, &shape))
        throw std::invalid_argument(shape.shape.why().empty() ? "not a JSON line of rmdf fuzz" : "not a line of rmdf fuzz: it " + shape.shape.why());
    return nlohmann::json::parse(line);
}

using json = nlohmann::json;

namespace {

constexpr std::size_t max_line = std::size_t(1) << 24;  // a campaign line is about 1 KB
constexpr std::size_t max_listed = 10;                  // conflicts named one by one

/// The next line of `in` without its newline; false at the end.  `finished`: it ended with a
/// newline (a last line without one was being written when its run was killed).
bool read_line(std::istream& in, std::string& l, bool& finished, const std::string& where) {
    l.clear();
    finished = false;
    for (int c; (c = in.get()) != EOF;) {
        if (c == '\n') {
            finished = true;
            return true;
        }
        l.push_back(static_cast<char>(c));
        if (l.size() > max_line) throw Input_error(where, "a line longer than 16 MiB is not a line of rmdf fuzz");
    }
    return !l.empty();
}

/// Paths with a glob pattern (* ? [) expanded, in order; a pattern that matches nothing is an error.
std::vector<std::string> expand(const std::vector<std::string>& paths) {
    std::vector<std::string> out;
    for (const std::string& p : paths) {
        if (p.find_first_of("*?[") == std::string::npos) {
            out.push_back(p);
            continue;
        }
        glob_t g{};
        const int r = glob(p.c_str(), 0, nullptr, &g);
        if (r != 0) {
            globfree(&g);
            throw Input_error(p, "no file matches this pattern");
        }
        for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
        globfree(&g);
    }
    return out;
}

/// How identity `b` differs from `a`: "seed 2, not 1; near +i, not both".
std::string difference(const json& a, const json& b) {
    if (a.is_null() || b.is_null()) return a.is_null() ? "it records its campaign, the first line did not" : "it records no campaign";
    std::string d;
    for (const auto& [k, v] : a.items()) {
        const json w = b.contains(k) ? b[k] : json();
        if (w != v) d += (d.empty() ? "" : "; ") + k + " " + w.dump() + ", not " + v.dump();
    }
    for (const auto& [k, w] : b.items())
        if (!a.contains(k)) d += (d.empty() ? "" : "; ") + k + " " + w.dump() + " (not recorded by the first line)";
    return d;
}

std::string ranges(const std::vector<std::pair<long, long>>& r) {
    std::string s;
    for (std::size_t i = 0; i < r.size() && i < max_listed; ++i)
        s += (i ? ", " : "") +
             (r[i].first == r[i].second ? std::to_string(r[i].first) : std::to_string(r[i].first) + ".." + std::to_string(r[i].second));
    if (r.size() > max_listed) s += ", ... (" + std::to_string(r.size()) + " ranges)";
    return s;
}

/// What a line of rmdf fuzz holds as `rmdf fuzz` writes it: its campaign's identity (cases in
/// [1, 1e8], near +i, -i or both, 0 < eps_min <= eps_max <= 1.5, as the command's options allow),
/// the case's pole, its eps within the campaign's range, its shard K/M with 0 <= K < M.  A line
/// outside these is not one rmdf wrote, and what a report would say of it would be false.
void check_line(const json& j, const std::string& where) {
    auto number_in = [](const json& x, double lo, double hi) { return x.is_number() && x.get<double>() >= lo && x.get<double>() <= hi; };
    double eps_min = 1e-300, eps_max = 1.5;
    if (j.contains("campaign")) {
        const json& c = j["campaign"];
        if (!c.is_object()) throw Input_error(where + ".campaign", "not an object (not a line of rmdf fuzz)");
        if (!c.contains("cases") || !c["cases"].is_number_integer() || c["cases"].get<long>() < 1 || c["cases"].get<long>() > 100000000)
            throw Input_error(where + ".campaign.cases", "missing or not an integer in [1, 1e8] (not a line of rmdf fuzz)");
        if (!c.contains("near") || !c["near"].is_string() || (c["near"] != "+i" && c["near"] != "-i" && c["near"] != "both"))
            throw Input_error(where + ".campaign.near", "missing or not one of +i, -i, both (not a line of rmdf fuzz)");
        if (!c.contains("eps_min") || !number_in(c["eps_min"], 1e-300, 1.0))
            throw Input_error(where + ".campaign.eps_min", "missing or not a number in [1e-300, 1] (not a line of rmdf fuzz)");
        if (!c.contains("eps_max") || !number_in(c["eps_max"], c["eps_min"].get<double>(), 1.5))
            throw Input_error(where + ".campaign.eps_max", "missing or not a number in [eps_min, 1.5] (not a line of rmdf fuzz)");
        eps_min = c["eps_min"].get<double>();
        eps_max = c["eps_max"].get<double>();
        if (j.contains("near") && c["near"] != "both" && j["near"] != c["near"])
            throw Input_error(where + ".near", "is not the campaign's pole " + c["near"].get<std::string>() + " (not a line of rmdf fuzz)");
    }
    // (a line without a verdict, or with "maybe", was counted as decided: the sixteenth red team's F2b)
    const json* verdict = j.contains("verdict") ? &j["verdict"] : nullptr;
    if (!verdict || !verdict->is_string() || (*verdict != "proved" && *verdict != "refuted" && *verdict != "undecided" && *verdict != "error"))
        throw Input_error(where + ".verdict",
                          std::string(verdict ? "not" : "missing, not") + " one of proved, refuted, undecided, error (not a line of rmdf fuzz)");
    if (j.contains("near") && (!j["near"].is_string() || (j["near"] != "+i" && j["near"] != "-i")))
        throw Input_error(where + ".near", "not +i or -i (not a line of rmdf fuzz)");
    // (the case's eps is 2 atan(tan(e / 2)) of an e drawn in [eps_min, eps_max]: within rounding of that range)
    if (j.contains("eps") && !number_in(j["eps"], eps_min * (1 - 1e-9), eps_max * (1 + 1e-9)))
        throw Input_error(where + ".eps", "not a number within the campaign's [eps_min, eps_max] (not a line of rmdf fuzz)");
    if (j.contains("seconds") && !number_in(j["seconds"], 0, 1e9))
        throw Input_error(where + ".seconds", "not a time in [0, 1e9] s (not a line of rmdf fuzz)");
    // (the measured errors are distances and residuals: non-negative, or null where not measured)
    for (const char* group : {"double_errors", "conditioning"})
        if (j.contains(group) && j[group].is_object())
            for (const auto& [k, v] : j[group].items())
                if (v.is_number() && !(v.get<double>() >= 0 && std::isfinite(v.get<double>())))
                    throw Input_error(where + "." + group + "." + k, "not a finite non-negative number (not a line of rmdf fuzz)");
    if (j.contains("shard")) {
        const json& sh = j["shard"];
        if (!sh.is_array() || sh.size() != 2 || !sh[0].is_number_integer() || !sh[1].is_number_integer() || sh[0].get<long>() < 0 ||
            sh[1].get<long>() < 1 || sh[0].get<long>() >= sh[1].get<long>())
            throw Input_error(where + ".shard", "not [K, M] with 0 <= K < M (not a line of rmdf fuzz)");
    }
}

}  // namespace

long Campaign_set::expected() const {
    return identity.is_object() && identity.contains("cases") && identity["cases"].is_number_integer() ? identity["cases"].get<long>() : -1;
}

long Campaign_set::missing_count() const {
    long n = 0;
    for (const auto& [a, b] : missing) n += b - a + 1;
    return n;
}

std::string Campaign_set::summary() const {
    std::string s = "campaign: ";
    if (identity.is_object()) {
        const json& c = identity;
        // (a member of another type is shown as JSON: nlohmann's value() would throw a type_error)
        auto text = [&](const char* k) { return !c.contains(k) ? std::string("?") : c[k].is_string() ? c[k].get<std::string>() : c[k].dump(); };
        char b[400];
        std::snprintf(b, sizeof b, "seed %s, %s cases, near %s, eps [%s, %s], parametrization %s, rmdf %s", c.value("seed", json()).dump().c_str(),
                      c.value("cases", json()).dump().c_str(), text("near").c_str(), c.value("eps_min", json()).dump().c_str(),
                      c.value("eps_max", json()).dump().c_str(), text("parametrization").c_str(), text("rmdf").c_str());
        s += b;
    } else {
        s += "not recorded (lines of an rmdf before 0.1.0)";
    }
    s += "\nread: " + std::to_string(files.size()) + (files.size() == 1 ? " file, " : " files, ") + std::to_string(lines) + " lines, " +
         std::to_string(cases.size()) + " cases";
    if (!shards.empty()) {
        s += " (shards";
        for (const auto& [k, m] : shards) s += " " + std::to_string(k) + "/" + std::to_string(m);
        s += ")";
    }
    if (repeated) s += "; " + std::to_string(repeated) + " repeated lines with identical results dropped (a shard run twice?)";
    if (unfinished) s += "; " + std::to_string(unfinished) + " unfinished last lines ignored (a run killed while writing)";
    s += "\n";
    if (conflict_count) {
        s += "CONFLICTS: " + std::to_string(conflict_count) + "\n";
        for (const std::string& c : conflicts) s += "  " + c + "\n";
    }
    if (!missing.empty()) {
        s += "INCOMPLETE: " + std::to_string(missing_count()) + " of " + std::to_string(expected()) + " cases missing: " + ranges(missing) + "\n";
        // name the shards that lost cases, when every shard seen has the same M
        std::set<long> ms;
        for (const auto& sh : shards) ms.insert(sh.second);
        if (ms.size() == 1 && *ms.begin() > 1) {
            const long m = *ms.begin();
            std::vector<long> lost(static_cast<std::size_t>(m), 0);
            for (const auto& [a, b] : missing)
                for (long i = a; i <= b; ++i) ++lost[static_cast<std::size_t>(i % m)];
            for (long k = 0; k < m; ++k)
                if (lost[static_cast<std::size_t>(k)]) {
                    const long of = (expected() - k + m - 1) / m;
                    s += "  shard " + std::to_string(k) + "/" + std::to_string(m) + ": " + std::to_string(lost[static_cast<std::size_t>(k)]) +
                         " of its " + std::to_string(of) + " cases missing\n";
                }
        }
    }
    if (complete()) s += "complete: every case 0.." + std::to_string(expected() - 1) + " exactly once\n";
    return s;
}

Campaign_set gather_campaign(const std::vector<std::string>& paths, const std::function<void(const json&, const std::string&)>& each) {
    Campaign_set set;
    set.files = expand(paths);
    std::vector<Campaign_set::Ref> refs;
    std::set<std::pair<long, long>> shards;
    std::vector<bool> seen;  // cases already passed to `each`
    bool first = true;
    auto conflict = [&](const std::string& what) {
        if (set.conflicts.size() < max_listed) set.conflicts.push_back(what);
        ++set.conflict_count;
    };
    for (std::size_t f = 0; f < set.files.size(); ++f) {
        const std::string& path = set.files[f];
        struct stat st {};
        if (path == "-")  // (its lines are read again by their offsets: "cannot open this file", the eighteenth red team's C8)
            throw Input_error(path, "a campaign is read from its files (rmdf fuzz --out FILE), not from standard input");
        if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw Input_error(path, "a directory, not a file of rmdf fuzz's JSON lines");
        errno = 0;
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Input_error(path, std::string("cannot open this file: ") + std::strerror(errno ? errno : ENOENT));
        std::string l;
        bool finished = false;
        long n = 0;
        for (;;) {
            const std::uint64_t offset = static_cast<std::uint64_t>(in.tellg());
            const std::string where = path + ":" + std::to_string(n + 1);
            if (!read_line(in, l, finished, where)) break;
            ++n;
            if (!finished) {
                ++set.unfinished;
                break;
            }
            if (l.empty()) continue;
            json j;
            try {
                j = parse_campaign_line(l);
            } catch (const std::invalid_argument& e) {
                throw Input_error(where, e.what());
            } catch (const std::exception&) {
                throw Input_error(where, "not a JSON line of rmdf fuzz");
            }
            if (!j.is_object() || !j.contains("case") || !j["case"].is_number_integer() || j["case"].get<long>() < 0 ||
                j["case"].get<long>() >= 100000000)
                throw Input_error(where + ".case", "missing or not an integer in [0, 1e8) (not a line of rmdf fuzz)");
            check_line(j, where);
            ++set.lines;
            const json id = j.contains("campaign") ? j["campaign"] : json();
            if (first) {
                set.identity = id;
                first = false;
            } else if (id != set.identity) {
                conflict(where + ": a line of another campaign (" + difference(set.identity, id) + ")");
                continue;
            }
            const long index = j["case"].get<long>();
            if (set.expected() >= 0 && index >= set.expected()) {
                conflict(where + ": case " + std::to_string(index) + " beyond the campaign's " + std::to_string(set.expected()) + " cases");
                continue;
            }
            if (j.contains("shard")) shards.insert({j["shard"][0].get<long>(), j["shard"][1].get<long>()});
            json normal = j;
            normal.erase("seconds");
            normal.erase("shard");
            refs.push_back({index, f, offset, std::hash<std::string>()(normal.dump())});
            if (static_cast<std::size_t>(index) >= seen.size()) seen.resize(static_cast<std::size_t>(index) + 1, false);
            if (each && !seen[static_cast<std::size_t>(index)]) each(j, where);
            seen[static_cast<std::size_t>(index)] = true;
        }
    }
    // a set of files that holds no line at all is not a campaign (an empty file, a file of blank lines)
    if (set.lines == 0)
        throw Input_error(set.files.size() == 1 ? set.files.front() : std::to_string(set.files.size()) + " files",
                          set.unfinished ? "no complete line: expected the JSON lines of rmdf fuzz (one line per case, each ending in a newline)"
                                         : "empty: expected the JSON lines of rmdf fuzz (one line per case)");
    // one line per case: identical repetitions dropped, different ones are conflicts
    std::stable_sort(refs.begin(), refs.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
    for (std::size_t i = 0; i < refs.size(); ++i) {
        if (!set.cases.empty() && set.cases.back().index == refs[i].index) {
            if (set.cases.back().digest == refs[i].digest) ++set.repeated;
            else
                conflict("case " + std::to_string(refs[i].index) + ": two different results (" + set.files[set.cases.back().file] + " and " +
                         set.files[refs[i].file] + ")");
            continue;
        }
        set.cases.push_back(refs[i]);
    }
    set.shards.assign(shards.begin(), shards.end());
    // the cases of 0 .. cases-1 that no file holds (for lines without identity: up to the largest seen)
    const long expected = set.expected() >= 0 ? set.expected() : (set.cases.empty() ? 0 : set.cases.back().index + 1);
    long next = 0;
    for (const auto& r : set.cases) {
        if (r.index > next) set.missing.push_back({next, r.index - 1});
        next = r.index + 1;
    }
    if (next < expected) set.missing.push_back({next, expected - 1});
    return set;
}

void write_merged(const Campaign_set& set, std::ostream& out) {
    std::vector<std::ifstream> in(set.files.size());
    std::string l;
    bool finished = false;
    for (const Campaign_set::Ref& r : set.cases) {
        std::ifstream& f = in[r.file];
        if (!f.is_open()) f.open(set.files[r.file], std::ios::binary);
        f.clear();
        f.seekg(static_cast<std::streamoff>(r.offset));
        if (!f || !read_line(f, l, finished, set.files[r.file]) || !finished)
            throw Input_error(set.files[r.file], "changed while it was being merged");
        out << l << '\n';
    }
}

}  // namespace rmdf
