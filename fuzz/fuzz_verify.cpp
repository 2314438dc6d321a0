// libFuzzer target: `rmdf verify` on arbitrary bytes read as a certificate (segment or spline).
// Any input must end in a verdict (valid or rejected with the field named): no crash, no
// undefined behaviour, no unbounded memory.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/api/api.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 16)) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const rmdf::Verification v = rmdf::api::verify(text);
        (void)v.ok();
    } catch (const rmdf::Input_error&) {
    }
    return 0;
}
