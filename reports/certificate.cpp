// Assembly of the version-1 certificate from a certification.
#include "rmdf/certificate.hpp"

#include "rmdf/certify.hpp"

#ifndef RMDF_VERSION
#define RMDF_VERSION "unknown"
#endif

namespace rmdf {

using json = nlohmann::json;

json certificate_v1(const Certificate& c, const std::string& given_text, const Segment_input& in, const Certify_options& opt) {
    json parsed = json::object();
    for (int n = 0; n < 7; ++n) {
        json v = json::array();
        for (const Expr& e : in.field(n)) v.push_back(canonical(e));
        parsed[Segment_input::field_names[n]] = v;
    }
    json cert = c.to_json();
    cert["format"] = "rmdf-certificate";
    cert["version"] = 1;
    cert["toolkit"] = {{"name", "rmdf"}, {"version", RMDF_VERSION}};
    cert["input"] = {{"given_text", given_text}, {"parsed", parsed}};
    char thr[32];
    std::snprintf(thr, sizeof thr, "%.17g", opt.interpolation_threshold);
    cert["options"] = {{"tolerance", opt.tolerance}, {"max_degree", opt.max_degree}, {"interpolation_threshold", thr}};
    cert["digests"] = section_digests(cert);
    return cert;
}

}  // namespace rmdf
