// The public-key infrastructure of one secured deployment, made with OpenSSL's libcrypto:
// certificate authorities and the identities they sign, as DDS Security's builtin
// PKI-DH authentication expects them (X.509 v3, ECDSA on P-256 with SHA-256, PEM), and
// S/MIME signatures of the governance and permissions documents, as the builtin
// Access-Permissions plugin verifies them (what `openssl smime -sign -text` writes:
// multipart/signed with a detached PKCS#7 signature; OMG DDS Security 1.1, 9.4.1.2-3).
#pragma once

#include <cstdint>
#include <string>

namespace skyroute {

// A private key and its certificate, both PEM.
struct KeyAndCertificate {
  std::string key_pem;
  std::string certificate_pem;
};

// A self-signed certificate authority "CN=<common_name>,O=skyroute", valid for `days`
// from now (basicConstraints CA:TRUE; keyUsage keyCertSign, cRLSign and digitalSignature,
// since the permissions CA signs the governance and permissions documents itself).
KeyAndCertificate makeAuthority(const std::string& common_name, int days, std::uint64_t serial);

// A key and a certificate "CN=<common_name>,O=skyroute" signed by `authority`, valid for
// `days` (CA:FALSE, keyUsage digitalSignature and keyAgreement).
KeyAndCertificate makeIdentity(const KeyAndCertificate& authority, const std::string& common_name,
                               int days, std::uint64_t serial);

// The certificate's subject as a permissions document names it, in RFC 2253's order,
// e.g. "O=skyroute,CN=world".
std::string subjectName(const std::string& certificate_pem);

// `document` signed by `signer`: an S/MIME message (multipart/signed, text/plain part,
// detached signature) that `openssl smime -verify -CAfile <signer's CA>` accepts.
std::string signSmime(const std::string& document, const KeyAndCertificate& signer);

}  // namespace skyroute
