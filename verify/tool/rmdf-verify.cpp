// rmdf-verify: the certificate checker as a program of its own, linked with the checker's trusted
// base alone (docs/certificates.md; tests/verify_links.sh checks what it links).
#include "rmdf/verify/verify.hpp"

#include <csignal>

int main(int argc, char** argv) {
    std::signal(SIGPIPE, SIG_IGN);  // (a closed pipe: exit 11 naming standard output, as rmdf's)
    return rmdf::verify_main(argc, argv);
}
