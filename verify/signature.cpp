#include "rmdf/verify/signature.hpp"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <nettle/sha2.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <memory>
#include <vector>

namespace rmdf {

namespace {

std::string hex(const unsigned char* p, std::size_t n) {
    static const char* d = "0123456789abcdef";
    std::string s;
    for (std::size_t k = 0; k < n; ++k) {
        s += d[p[k] >> 4];
        s += d[p[k] & 15];
    }
    return s;
}

bool unhex(const std::string& s, std::vector<unsigned char>& out) {
    if (s.size() % 2) return false;
    out.clear();
    for (std::size_t k = 0; k < s.size(); k += 2) {
        auto v = [](char c) { return c >= '0' && c <= '9' ? c - '0' : (c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1); };
        const int a = v(s[k]), b = v(s[k + 1]);
        if (a < 0 || b < 0) return false;
        out.push_back(static_cast<unsigned char>(a * 16 + b));
    }
    return true;
}

using Key = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;

/// Whether 32 bytes encode a point of small order (order 1, 2, 4 or 8), canonically or not: the
/// identity, its negative and the torsion points (libsodium's list, each checked to give 8 P = 0;
/// the sign bit ignored).  Under such a public key a signature whose R is small and S = 0 verifies
/// for every message, so a key or an R of small order is refused, as libsodium refuses it.
bool small_order(const unsigned char* b) {
    static const unsigned char list[7][32] = {{0},
                                              {1},
                                              {0x26, 0xe8, 0x95, 0x8f, 0xc2, 0xb2, 0x27, 0xb0, 0x45, 0xc3, 0xf4, 0x89, 0xf2, 0xef, 0x98, 0xf0,
                                               0xd5, 0xdf, 0xac, 0x05, 0xd3, 0xc6, 0x33, 0x39, 0xb1, 0x38, 0x02, 0x88, 0x6d, 0x53, 0xfc, 0x05},
                                              {0xc7, 0x17, 0x6a, 0x70, 0x3d, 0x4d, 0xd8, 0x4f, 0xba, 0x3c, 0x0b, 0x76, 0x0d, 0x10, 0x67, 0x0f,
                                               0x2a, 0x20, 0x53, 0xfa, 0x2c, 0x39, 0xcc, 0xc6, 0x4e, 0xc7, 0xfd, 0x77, 0x92, 0xac, 0x03, 0x7a},
                                              {0xec, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                               0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f},
                                              {0xed, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                               0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f},
                                              {0xee, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                               0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f}};
    for (const auto& e : list) {
        bool same = (b[31] & 0x7f) == e[31];
        for (int i = 0; i < 31 && same; ++i) same = b[i] == e[i];
        if (same) return true;
    }
    return false;
}

/// A key from a PEM file: private when `want_private`, else public (from a private or public file).
Key read_key(const std::string& path, bool want_private) {
    // a regular file of one PEM block: a FIFO or a device would block or never end, and of two keys
    // in one file only the first would count
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) throw Signature_error(path + ": cannot open this key file: " + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw Signature_error(path + ": not a regular file (a key file is a PEM file)");
    if (st.st_size > 65536) throw Signature_error(path + ": larger than 64 KiB: not a PEM key file");
    FILE* f = std::fopen(path.c_str(), "r");
    if (!f) throw Signature_error(path + ": cannot open this key file: " + std::strerror(errno));
    {
        std::string text(static_cast<std::size_t>(st.st_size), '\0');
        const std::size_t got = std::fread(&text[0], 1, text.size(), f);
        text.resize(got);
        std::size_t blocks = 0;
        for (std::size_t at = text.find("-----BEGIN "); at != std::string::npos; at = text.find("-----BEGIN ", at + 1)) ++blocks;
        if (blocks > 1) {
            std::fclose(f);
            throw Signature_error(path + ": holds " + std::to_string(blocks) + " PEM blocks: a key file holds one key");
        }
        std::rewind(f);
    }
    EVP_PKEY* k = PEM_read_PrivateKey(f, nullptr, nullptr, nullptr);
    if (!k && !want_private) {
        std::rewind(f);
        k = PEM_read_PUBKEY(f, nullptr, nullptr, nullptr);
    }
    std::fclose(f);
    if (!k) throw Signature_error(path + (want_private ? ": not a PEM private key" : ": not a PEM key"));
    Key key(k, EVP_PKEY_free);
    if (EVP_PKEY_id(k) != EVP_PKEY_ED25519) throw Signature_error(path + ": not an Ed25519 key (make one with openssl genpkey -algorithm ed25519)");
    return key;
}

std::string raw_public(EVP_PKEY* k) {
    unsigned char buf[64];
    std::size_t n = sizeof buf;
    if (EVP_PKEY_get_raw_public_key(k, buf, &n) != 1) throw Signature_error("cannot read the public key");
    return hex(buf, n);
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
    // (Nettle's, not OpenSSL's EVP_Digest: OpenSSL 3 loads its default provider on the first digest, 15%
    // of a certify process's instructions; the Ed25519 signatures stay OpenSSL's)
    sha256_ctx ctx;
    sha256_init(&ctx);
    sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
    std::uint8_t md[SHA256_DIGEST_SIZE];
    sha256_digest(&ctx, SHA256_DIGEST_SIZE, md);
    return hex(md, SHA256_DIGEST_SIZE);
}

std::string signed_bytes(const Jv& cert) {
    Jv c = cert;
    std::vector<std::pair<std::string, Jv>> kept;
    for (auto& m : c.members)
        if (m.first != "signature") kept.push_back(std::move(m));
    c.members = std::move(kept);
    return canonical(c);
}

std::string public_key_hex(const std::string& pem_path) {
    const std::string h = raw_public(read_key(pem_path, false).get());
    std::vector<unsigned char> b;
    if (unhex(h, b) && b.size() == 32 && small_order(b.data()))
        throw Signature_error(pem_path + ": a public key of small order (the identity or a torsion point): any signature verifies under it");
    return h;
}

void sign_certificate(nlohmann::json& cert, const std::string& private_key_pem_path) {
    const Key key = read_key(private_key_pem_path, true);
    Jv as_read;
    std::string error;
    if (!parse_json_strict(cert.dump(), as_read, error)) throw Signature_error("the certificate does not read back: " + error);
    const std::string msg = signed_bytes(as_read);
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
    unsigned char sig[64];
    std::size_t n = sizeof sig;
    if (!ctx || EVP_DigestSignInit(ctx.get(), nullptr, nullptr, nullptr, key.get()) != 1 ||
        EVP_DigestSign(ctx.get(), sig, &n, reinterpret_cast<const unsigned char*>(msg.data()), msg.size()) != 1)
        throw Signature_error(private_key_pem_path + ": signing failed");
    cert["signature"] = {{"algorithm", "Ed25519"}, {"public_key", raw_public(key.get())}, {"value", hex(sig, n)}};
}

bool signature_valid(const Jv& cert, std::string& why, std::string& signer) {
    const Jv* s = cert.find("signature");
    if (!s) {
        why = "the certificate is not signed";
        return false;
    }
    const Jv* alg = s->find("algorithm");
    const Jv* pk = s->find("public_key");
    const Jv* val = s->find("value");
    std::vector<unsigned char> pub, sig;
    if (!s->is(Jv::Kind::object) || s->members.size() != 3 || !alg || !pk || !val || !alg->is(Jv::Kind::string) || alg->text != "Ed25519" ||
        !pk->is(Jv::Kind::string) || !val->is(Jv::Kind::string) || !unhex(pk->text, pub) || !unhex(val->text, sig) || pub.size() != 32 ||
        sig.size() != 64) {
        why = "malformed (expected exactly {\"algorithm\": \"Ed25519\", \"public_key\": 64 hex digits, \"value\": 128 hex digits})";
        return false;
    }
    if (small_order(pub.data()) || small_order(sig.data())) {
        why = std::string(small_order(pub.data()) ? "the public key" : "the signature's R") +
              " is a point of small order (the identity or a torsion point): such a signature verifies for any certificate";
        return false;
    }
    EVP_PKEY* k = EVP_PKEY_new_raw_public_key(EVP_PKEY_ED25519, nullptr, pub.data(), pub.size());
    if (!k) {
        why = "not an Ed25519 public key";
        return false;
    }
    Key key(k, EVP_PKEY_free);
    const std::string msg = signed_bytes(cert);
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
    const bool ok = ctx && EVP_DigestVerifyInit(ctx.get(), nullptr, nullptr, nullptr, key.get()) == 1 &&
                    EVP_DigestVerify(ctx.get(), sig.data(), sig.size(), reinterpret_cast<const unsigned char*>(msg.data()), msg.size()) == 1;
    if (!ok) why = "the signature does not match the certificate (it was edited after signing, or signed by another key)";
    else signer = pk->text;
    return ok;
}

}  // namespace rmdf
