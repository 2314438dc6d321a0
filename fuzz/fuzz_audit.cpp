// libFuzzer target: `rmdf audit` of Example 1's data against arbitrary bytes read as the curve
// (quaternion form, rotation matrix form, control points).  Any input must end in verdicts or a
// clean Input_error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/api/api.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 8192) return 0;
    static const std::string example1 =
        R"J({"p_i": [3, 0, 0], "u_i": [0, -1, 0], "v_i": [0, 0, -1], "p_f": [0, 2, 0], "u_f": [0, 0, -1], "v_f": [-1, 0, 0],)J"
        R"J( "t_i": ["-1/sqrt(14)", "-2/sqrt(14)", "3/sqrt(14)"]})J";
    const std::string text(reinterpret_cast<const char*>(data), size);
    rmdf::api::Options o;
    o.exact_seconds = 1;
    try {
        rmdf::api::audit(example1, text, o);
    } catch (const rmdf::Input_error&) {
    } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
    } catch (const rmdf::No_interpolant&) {}
    return 0;
}
