// Integrity and authenticity of certificates, through OpenSSL's libcrypto: SHA-256 digests of
// the sections (they make an accidental edit visible, and protect nothing: anyone can recompute
// them), and an Ed25519 signature over the whole certificate (`certify --sign KEY.pem`,
// `verify --trust PUBLIC.pem`), which a forger cannot recompute without the private key.
//
// Make a key pair with OpenSSL:
//     openssl genpkey -algorithm ed25519 -out key.pem
//     openssl pkey -in key.pem -pubout -out public.pem
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "rmdf/verify/json.hpp"

namespace rmdf {

/// SHA-256 of a byte string, in lowercase hexadecimal.
std::string sha256_hex(const std::string& bytes);

struct Signature_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The bytes a signature covers: the certificate without its "signature" member, as compact JSON
/// (keys sorted: the same bytes for the same certificate).
std::string signed_bytes(const Jv& cert);

/// Adds {"signature": {"algorithm": "Ed25519", "public_key": hex, "value": hex}} to cert.
/// \throws Signature_error when the PEM file is not an Ed25519 private key (naming the file).
void sign_certificate(nlohmann::json& cert, const std::string& private_key_pem_path);

/// The raw 32-byte Ed25519 public key of a PEM file (private or public), in hex.
/// \throws Signature_error.
std::string public_key_hex(const std::string& pem_path);

/// Whether cert's signature -- exactly {"algorithm": "Ed25519", "public_key": 64 hex digits,
/// "value": 128 hex digits} -- is a valid Ed25519 signature of signed_bytes(cert) by its embedded
/// public key (then `signer` is that key); `why` says what failed.
bool signature_valid(const Jv& cert, std::string& why, std::string& signer);

}  // namespace rmdf
