// The fuzz campaign: deterministic for a seed whatever the jobs, shards concatenate.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "support.hpp"

#include "rmdf/campaign.hpp"
#include "rmdf/exact_input.hpp"

using namespace rmdf;
using namespace rmdf::test;
using json = nlohmann::json;

namespace {

/// The lines of a JSONL file without their timing, sorted by case.
std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::pair<long, std::string>> v;
    std::string l;
    while (std::getline(in, l)) {
        json j = json::parse(l);
        j.erase("seconds");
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
    CHECK(run_campaign(o) == 16);
    const auto one = lines(o.out);
    Campaign_options o2 = o;
    o2.jobs = 2;
    o2.out = tmp("j2");
    CHECK(run_campaign(o2) == 16);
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
    // the cases are what they claim: o_f at the stated distance from the stated pole
    for (const std::string& l : one) {
        const json j = json::parse(l);
        CHECK(j["eps"].get<double>() >= o.eps_min * 0.999);
        CHECK(j["eps"].get<double>() <= o.eps_max * 1.001);
        CHECK(j.contains("verdicts"));
        if (j["verdicts"].contains("constraint-12"))  // (absent when the data admit no interpolant)
            CHECK(j["verdicts"]["constraint-12"] == "proved");  // the emitted curves are exact whatever the data
    }
    std::string html;
    const std::string report = campaign_report(read_file_limited(o.out), &html);
    CHECK(report.find("+i") != std::string::npos);
    CHECK(report.find("-i") != std::string::npos);
    CHECK(html.find("<svg") != std::string::npos);
    CHECK(report.find("Conditioning") != std::string::npos);
    const std::string lines_text = read_file_limited(o.out);
    const std::string vs = campaign_report(lines_text, nullptr, &lines_text);
    CHECK(vs.find("Before / after") != std::string::npos);
    CHECK_THROWS_AS(campaign_report("{\"eps\": -1}\n", nullptr), Input_error);
    CHECK_THROWS_AS(campaign_report("not json\n", nullptr), Input_error);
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
    // at eps ~ 1e-7 was about 1e6 times the forced error (README, "Fuzzing"), and before beta = arg(e^{i eta} -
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
