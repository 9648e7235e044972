#include "security/pki.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <memory>
#include <stdexcept>

namespace skyroute {
namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Certificate = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

// OpenSSL's own reason for the failure, so that a message says more than "failed".
[[noreturn]] void fail(const std::string& what) {
  char reason[256] = "no reason given";
  if (const unsigned long code = ERR_get_error()) ERR_error_string_n(code, reason, sizeof reason);
  ERR_clear_error();
  throw std::runtime_error("OpenSSL: " + what + ": " + reason);
}

template <class T>
T* check(T* p, const std::string& what) {
  if (!p) fail(what);
  return p;
}

void check(int ok, const std::string& what) {
  if (ok != 1) fail(what);
}

std::string textOf(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(size));
}

Bio memoryOf(const std::string& text) {
  return Bio(check(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())), "BIO"));
}

Key newKey() {
  return Key(check(EVP_EC_gen("P-256"), "an ECDSA P-256 key"));
}

Key keyOf(const std::string& pem) {
  const Bio bio = memoryOf(pem);
  return Key(check(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr), "a key"));
}

Certificate certificateOf(const std::string& pem) {
  const Bio bio = memoryOf(pem);
  return Certificate(check(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr), "a cert"));
}

void addExtension(X509* certificate, X509* issuer, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer, certificate, nullptr, nullptr, 0);
  X509_EXTENSION* extension =
      check(X509V3_EXT_conf_nid(nullptr, &context, nid, value), std::string("extension ") + value);
  const int ok = X509_add_ext(certificate, extension, -1);
  X509_EXTENSION_free(extension);
  check(ok, "adding an extension");
}

// A certificate of `subject_key` for "CN=<common_name>,O=skyroute", issued by `issuer`
// (itself when null) and signed with `issuer_key`.
KeyAndCertificate issue(EVP_PKEY* subject_key, const std::string& common_name, X509* issuer,
                        EVP_PKEY* issuer_key, bool authority, int days, std::uint64_t serial) {
  const Certificate certificate(check(X509_new(), "a certificate"));
  X509* c = certificate.get();
  check(X509_set_version(c, 2), "version 3");
  check(ASN1_INTEGER_set_uint64(X509_get_serialNumber(c), serial), "serial");
  check(X509_gmtime_adj(X509_getm_notBefore(c), 0) != nullptr, "not before");
  check(X509_gmtime_adj(X509_getm_notAfter(c), 86400L * days) != nullptr, "not after");
  check(X509_set_pubkey(c, subject_key), "public key");
  X509_NAME* name = X509_get_subject_name(c);
  check(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(common_name.c_str()), -1,
                                   -1, 0),
        "common name");
  check(X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>("skyroute"), -1, -1, 0),
        "organisation");
  check(X509_set_issuer_name(c, issuer ? X509_get_subject_name(issuer) : name), "issuer");
  X509* issuer_or_self = issuer ? issuer : c;
  if (authority) {
    addExtension(c, issuer_or_self, NID_basic_constraints, "critical,CA:TRUE");
    addExtension(c, issuer_or_self, NID_key_usage, "critical,digitalSignature,keyCertSign,cRLSign");
  } else {
    addExtension(c, issuer_or_self, NID_basic_constraints, "critical,CA:FALSE");
    addExtension(c, issuer_or_self, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  addExtension(c, issuer_or_self, NID_subject_key_identifier, "hash");
  check(X509_sign(c, issuer_key, EVP_sha256()) > 0 ? 1 : 0, "signing " + common_name);

  KeyAndCertificate out;
  const Bio key_pem(check(BIO_new(BIO_s_mem()), "BIO"));
  check(PEM_write_bio_PrivateKey(key_pem.get(), subject_key, nullptr, nullptr, 0, nullptr, nullptr),
        "writing a key");
  out.key_pem = textOf(key_pem.get());
  const Bio certificate_pem(check(BIO_new(BIO_s_mem()), "BIO"));
  check(PEM_write_bio_X509(certificate_pem.get(), c), "writing a certificate");
  out.certificate_pem = textOf(certificate_pem.get());
  return out;
}

}  // namespace

KeyAndCertificate makeAuthority(const std::string& common_name, int days, std::uint64_t serial) {
  const Key key = newKey();
  return issue(key.get(), common_name, nullptr, key.get(), true, days, serial);
}

KeyAndCertificate makeIdentity(const KeyAndCertificate& authority, const std::string& common_name,
                               int days, std::uint64_t serial) {
  const Key key = newKey();
  const Key authority_key = keyOf(authority.key_pem);
  const Certificate authority_certificate = certificateOf(authority.certificate_pem);
  return issue(key.get(), common_name, authority_certificate.get(), authority_key.get(), false,
               days, serial);
}

std::string subjectName(const std::string& certificate_pem) {
  const Certificate certificate = certificateOf(certificate_pem);
  const Bio bio(check(BIO_new(BIO_s_mem()), "BIO"));
  // RFC 2253: the last RDN first ("O=skyroute,CN=world"), as Fast DDS prints the
  // certificate's own subject to compare it with the permissions' (some versions compare
  // attribute by attribute in order).
  check(X509_NAME_print_ex(bio.get(), X509_get_subject_name(certificate.get()), 0,
                           XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB) >= 0
            ? 1
            : 0,
        "printing a subject");
  return textOf(bio.get());
}

std::string signSmime(const std::string& document, const KeyAndCertificate& signer) {
  const Key key = keyOf(signer.key_pem);
  const Certificate certificate = certificateOf(signer.certificate_pem);
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;
  const Bio content = memoryOf(document);
  const Pkcs7 signature(
      check(PKCS7_sign(certificate.get(), key.get(), nullptr, content.get(), flags), "signing"));
  const Bio again = memoryOf(document);  // the signed part is written from the document
  const Bio out(check(BIO_new(BIO_s_mem()), "BIO"));
  check(SMIME_write_PKCS7(out.get(), signature.get(), again.get(), flags), "writing S/MIME");
  return textOf(out.get());
}

}  // namespace skyroute
