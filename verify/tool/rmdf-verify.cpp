// rmdf-verify: the certificate checker as a program of its own, linked with the checker's trusted
// base alone (docs/certificates.md; tests/verify_links.sh checks what it links).
#include "rmdf/verify/verify.hpp"

int main(int argc, char** argv) { return rmdf::verify_main(argc, argv); }
