// The fuzz campaign: deterministic for a seed whatever the jobs, shards concatenate.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "../support.hpp"

#include "rmdf/campaign/campaign.hpp"
#include "rmdf/input/exact_input.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

/// The lines of a JSONL file without their timing and shard, sorted by case.
std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::pair<long, std::string>> v;
    std::string l;
    while (std::getline(in, l)) {
        json j = json::parse(l);
        j.erase("seconds");
        j.erase("shard");
        v.emplace_back(j["case"].get<long>(), j.dump());
    }
    std::sort(v.begin(), v.end());
    std::vector<std::string> out;
    for (auto& x : v) out.push_back(x.second);
    return out;
}

std::string tmp(const std::string& name) {
    const std::string p = std::string(RMDF_TEST_TMP) + "/" + name + std::to_string(getpid()) + ".jsonl";
    std::remove(p.c_str());
    return p;
}

}  // namespace

TEST_CASE("the campaign is deterministic for a seed whatever the jobs, and shards concatenate", "[fuzz]") {
    Campaign_options o;
    o.cases = 16;
    o.seed = 7;
    o.out = tmp("j1");
    CHECK(run_campaign(o).written == 16);
    const auto one = lines(o.out);
    Campaign_options o2 = o;
    o2.jobs = 2;
    o2.out = tmp("j2");
    CHECK(run_campaign(o2).written == 16);
    CHECK(lines(o2.out) == one);
    // in the file the lines are in case order
    {
        std::ifstream in(o2.out);
        std::string l;
        long k = 0;
        while (std::getline(in, l)) CHECK(json::parse(l)["case"] == k++);
    }
    const std::string cat = tmp("cat");
    for (long s = 0; s < 3; ++s) {
        Campaign_options os = o;
        os.shard = s;
        os.shards = 3;
        os.out = cat;  // appended: the shard files concatenate
        run_campaign(os);
    }
    CHECK(lines(cat) == one);
    // the conditioning's sample holds cases near both poles (near both alternates the poles with the index:
    // every 4th index alone picked only +i), two of every 8 cases
    {
        int conditioned[2] = {0, 0};
        for (const std::string& l : one) {
            const json j = json::parse(l);
            const bool has = j.contains("conditioning");
            CHECK(has == conditioning_sampled(o, j["case"].get<long>()));
            if (has) ++conditioned[j["near"] == "+i" ? 0 : 1];
        }
        CHECK(conditioned[0] == 2);
        CHECK(conditioned[1] == 2);
    }
    // the cases are what they claim: o_f at the stated distance from the stated pole
    for (const std::string& l : one) {
        const json j = json::parse(l);
        CHECK(j["eps"].get<double>() >= o.eps_min * 0.999);
        CHECK(j["eps"].get<double>() <= o.eps_max * 1.001);
        CHECK(j.contains("verdicts"));
        if (j["verdicts"].contains("constraint-12"))            // (absent when the data admit no interpolant)
            CHECK(j["verdicts"]["constraint-12"] == "proved");  // the emitted curves are exact whatever the data
    }
    std::string html;
    const std::string report = campaign_report({o.out}, &html);
    CHECK(report.find("+i") != std::string::npos);
    CHECK(report.find("-i") != std::string::npos);
    CHECK(html.find("<svg") != std::string::npos);
    CHECK(report.find("Conditioning") != std::string::npos);
    const std::vector<std::string> earlier{o.out};
    const std::string vs = campaign_report({o.out}, nullptr, &earlier);
    CHECK(vs.find("Before / after") != std::string::npos);
    for (const char* bad : {"{\"case\": 0, \"eps\": -1}\n", "not json\n", "{\"eps\": 1e-3}\n"}) {
        const std::string f = tmp("bad");
        std::ofstream(f) << bad;
        CHECK_THROWS_AS(campaign_report({f}, nullptr), Input_error);
    }
}

TEST_CASE("campaign data: o_f is exactly at angle 2 atan(s) from the pole, the frames exactly orthonormal", "[fuzz]") {
    Campaign_options o;
    o.seed = 11;
    for (long i = 0; i < 6; ++i) {
        double eps;
        std::string near;
        const json d = campaign_case_data(o, i, eps, near);
        const Segment_input in = read_segment(parse_json_keeping_numbers(d.dump()));
        const Segment<Rational> s = evaluate_rational(in);
        // o_i . o_f = +-cos(eps) (cos(2 atan s) = (1 - s^2)/(1 + s^2)), up to the rounding of the check
        const double c = Rational(dot(s.p_i, s.p_f)).get_d() / std::sqrt(Rational(norm2(s.p_i) * norm2(s.p_f)).get_d());
        CHECK(std::abs(std::abs(c) - std::cos(eps)) < 1e-15);
        CHECK((near == "+i") == (c > 0));
        CHECK(norm2(s.u_f) == 1);
        CHECK(dot(s.u_f, s.v_f) == 0);
        CHECK(dot(s.u_f, s.p_f) == 0);
    }
}

TEST_CASE("near both poles the double run loses no more than one ulp of the data forces (the stable formulas)", "[fuzz]") {
    // Before the stable forms of 1 - delta^2 and |w| + w_x (construction.hpp), the double run's error near +i
    // at eps ~ 1e-7 was about 1e6 times the forced error (docs/campaigns.md), and before beta = arg(e^{i eta} -
    // delta) it picked the wrong root of the squared (51) near its double root; the same check near -i guards
    // the form of 1 + o_x.  Coefficients and camera frames, both parametrizations, eps down to 1e-12.
    for (const Parametrization par : {Parametrization::paper, Parametrization::balanced})
        for (const char* pole : {"+i", "-i"}) {
            Campaign_options o;
            o.near = pole;
            o.seed = 5;
            o.eps_min = 1e-12;
            o.eps_max = 1e-5;
            o.parametrization = par;
            int measured = 0;
            for (long i = 0; i < 24; ++i) {
                double eps;
                std::string near;
                const json data = campaign_case_data(o, i, eps, near);
                const Segment_input in = read_segment(parse_json_keeping_numbers(data.dump()));
                Certify_options opt;
                opt.parametrization = par;
                Certificate cert;
                try {
                    cert = certify(in, opt);
                } catch (const Input_error&) {  // e.g. a tangent parallel to o_i
                    continue;
                }
                if (!cert.construction || !cert.construction->decided) continue;
                Decision_log known = cert.data_decisions;
                for (int b = 0; b < 2; ++b) known.set_exponent(b, cert.construction->c.log.get_exponent(b));
                const json c = campaign_conditioning(in, o, i, 1e-5, &*cert.double_run, &known);
                if (c["count_changes"] == true || !c.contains("double_coefficients")) continue;
                ++measured;
                INFO(to_string(par) << " " << pole << " case " << i << " eps " << eps << ": " << c.dump());
                CHECK(c["double_coefficients"].get<double>() <= 100 * std::max(c["forced_coefficients"].get<double>(), 1e-16));
                CHECK(c["double_frames"].get<double>() <= 100 * std::max(c["forced_frames"].get<double>(), 1e-16));
            }
            CHECK(measured >= 8);
        }
}

namespace {

std::vector<std::string> raw_lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> v;
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

void write_lines(const std::string& path, const std::vector<std::string>& v, std::size_t from, std::size_t to, const char* tail = "") {
    std::ofstream f(path, std::ios::app);
    for (std::size_t i = from; i < to; ++i) f << v[i] << "\n";
    f << tail;
}

}  // namespace

TEST_CASE("a resumed campaign runs only the cases its output lacks, and gathers a killed run's worker files", "[fuzz]") {
    Campaign_options o;
    o.cases = 12;
    o.seed = 5;
    o.out = tmp("full");
    REQUIRE(run_campaign(o).complete());
    const auto full = raw_lines(o.out);
    REQUIRE(full.size() == 12);
    // a run killed while writing: cases 0..4 complete, case 5 half written; a worker file of a
    // dead process (pid far beyond pid_max) holding case 9
    Campaign_options r = o;
    r.out = tmp("resumed");
    r.resume = true;
    r.jobs = 2;
    write_lines(r.out, full, 0, 5, full[5].substr(0, 40).c_str());
    const std::string part = r.out + ".part-999999999-1";
    write_lines(part, full, 9, 10);
    const Campaign_run run = run_campaign(r);
    CHECK(run.complete());
    CHECK(run.already == 6);  // (5 held, 1 recovered)
    CHECK(run.recovered == 1);
    CHECK(run.written == 6);
    CHECK(lines(r.out) == lines(o.out));
    CHECK(raw_lines(r.out).size() == 12);  // nothing repeated, the unfinished line cut off
    CHECK(access(part.c_str(), F_OK) != 0);
    // resuming a complete campaign runs nothing
    CHECK(run_campaign(r).written == 0);
    // another campaign's file is not resumed
    Campaign_options other = r;
    other.seed = 6;
    CHECK_THROWS_AS(run_campaign(other), Input_error);
}

TEST_CASE("merging shards: complete, a shard missing, a shard doubled, a conflict, another campaign", "[fuzz]") {
    Campaign_options o;
    o.cases = 9;
    o.seed = 3;
    o.shards = 3;
    std::vector<std::string> shard_files;
    for (long s = 0; s < 3; ++s) {
        Campaign_options os = o;
        os.shard = s;
        os.out = tmp("shard" + std::to_string(s) + "-");
        REQUIRE(run_campaign(os).complete());
        shard_files.push_back(os.out);
    }
    Campaign_options whole = o;
    whole.shards = 1;
    whole.out = tmp("whole");
    run_campaign(whole);
    {
        const Campaign_set set = gather_campaign(shard_files);
        CHECK(set.complete());
        CHECK(set.cases.size() == 9);
        CHECK(set.shards.size() == 3);
        const std::string merged = tmp("merged");
        {
            std::ofstream f(merged);
            write_merged(set, f);
        }
        CHECK(lines(merged) == lines(whole.out));  // the merge is the unsharded campaign, case for case
        long k = 0;
        for (const std::string& l : raw_lines(merged)) CHECK(json::parse(l)["case"] == k++);  // in case order
    }
    {
        const Campaign_set set = gather_campaign({shard_files[0], shard_files[2]});
        CHECK_FALSE(set.complete());
        CHECK(set.missing_count() == 3);
        CHECK(set.summary().find("shard 1/3: 3 of its 3 cases missing") != std::string::npos);
    }
    {
        const Campaign_set set = gather_campaign({shard_files[0], shard_files[1], shard_files[2], shard_files[1]});
        CHECK(set.complete());
        CHECK(set.repeated == 3);
        CHECK(set.summary().find("3 repeated lines") != std::string::npos);
    }
    {
        // case 4 with a different result
        auto v = raw_lines(shard_files[1]);
        json j = json::parse(v[1]);
        REQUIRE(j["case"] == 4);
        j["eps"] = j["eps"].get<double>() * 2;
        const std::string forged = tmp("forged");
        std::ofstream(forged) << j.dump() << "\n";
        const Campaign_set set = gather_campaign({shard_files[0], shard_files[1], shard_files[2], forged});
        CHECK(set.conflict_count == 1);
        CHECK(set.conflicts.front().find("case 4: two different results") != std::string::npos);
        CHECK_FALSE(set.complete());
    }
    {
        Campaign_options os = o;
        os.seed = 4;
        os.shard = 1;
        os.out = tmp("seed4-");
        run_campaign(os);
        const Campaign_set set = gather_campaign({shard_files[0], os.out, shard_files[2]});
        CHECK(set.conflict_count == 3);
        CHECK(set.conflicts.front().find("another campaign (seed 4, not 3)") != std::string::npos);
        CHECK(set.missing_count() == 3);
    }
    // a glob gathers the shards; a pattern that matches nothing is an error
    const std::string dir = std::string(RMDF_TEST_TMP);
    CHECK(gather_campaign({dir + "/shard*-" + std::to_string(getpid()) + ".jsonl"}).complete());
    CHECK_THROWS_AS(gather_campaign({dir + "/nothing-matches-*.jsonl"}), Input_error);
}
