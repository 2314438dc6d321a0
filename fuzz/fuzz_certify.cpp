// libFuzzer target: construct and certify on arbitrary bytes read as a segment.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/proofs/certify.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 4096) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const rmdf::Segment_input s = rmdf::read_segment(rmdf::parse_json_keeping_numbers(text));
        const rmdf::Prepared<double> p = rmdf::prepare(rmdf::evaluate_double(s), 1e-5);
        rmdf::Context<double> ctx;
        rmdf::Construction<double> c;
        rmdf::Construct_options copt;
        copt.max_degree = 64;
        rmdf::construct(p.data, ctx, c, copt);
        rmdf::Certify_options opt;
        opt.max_degree = 64;
        opt.exact_seconds = 1;
        rmdf::certify(s, opt);
    } catch (const rmdf::Input_error&) {
    } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
    } catch (const rmdf::No_interpolant&) {}
    return 0;
}
