// libFuzzer target: the input path (JSON with literal numbers, expressions, segment and
// spline readers, evaluation in double).  Any input must end in a value or a clean
// Input_error: no crash, no undefined behaviour, no unbounded memory.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/input/exact_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 16)) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const nlohmann::json j = rmdf::parse_json_keeping_numbers(text);
        try {
            const rmdf::Segment_input s = rmdf::read_segment(j);
            rmdf::evaluate_double(s);
            if (rmdf::is_rational(s)) rmdf::evaluate_rational(s);
        } catch (const rmdf::Input_error&) {
        } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
        }
        try {
            rmdf::evaluate_nodes_double(rmdf::read_spline(j));
        } catch (const rmdf::Input_error&) {
        } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
        }
    } catch (const rmdf::Input_error&) {
    } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
    }
    return 0;
}
