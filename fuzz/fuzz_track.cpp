// libFuzzer target: `rmdf audit-track` on arbitrary bytes read as glTF (JSON or GLB), CSV and
// JSON tracks.  No file is opened (separate buffers are refused without a directory).  Any input
// must end in a measurement or a clean Input_error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rmdf/api/api.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 16)) return 0;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    for (const char* format : {"gltf", "csv", "json"}) {
        try {
            rmdf::api::audit_track(bytes, format);
        } catch (const rmdf::Input_error&) {
        } catch (const rmdf::Double_limit&) {  // (valid data beyond what double can: said, exit 12)
        }
    }
    return 0;
}
