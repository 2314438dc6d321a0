// libFuzzer target: the checker (rmdf-verify) on arbitrary bytes read as a certificate: its strict
// JSON reader, the typed reading of every field, the derivations.  Any input must end in a verdict
// (valid, invalid with the field named, or cannot verify): no crash, no undefined behaviour, no
// unbounded memory.  It links the checker alone, as rmdf-verify does.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/verify/verify.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 18)) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    const rmdf::Verification v = rmdf::verify_certificate(text);
    (void)v.ok();
    return 0;
}
