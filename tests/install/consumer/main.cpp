// Constructs and certifies the paper's Example 1 through the installed library, and checks the
// certificate with the installed checker.  Prints "k = 3 proved valid" when all is well.
#include <cstdio>

#include "rmdf/api/api.hpp"

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    const std::string text = rmdf::read_file_limited(argv[1]);
    const rmdf::api::Options o;
    const nlohmann::json j = rmdf::api::construct(text, o);
    const rmdf::api::Certified c = rmdf::api::certify(text, o);
    const rmdf::Verification v = rmdf::api::verify(c.certificate.dump(2) + "\n");
    std::printf("k = %s %s %s\n", j["solutions"][0]["k"].dump().c_str(), c.verdict.c_str(), v.ok() ? "valid" : "rejected");
    return v.ok() ? 0 : 1;
}
