// Server flags for the credential tests (tls_test, https_port_test): a token file, the TLS flags
// of the test certificates, and the check that a server refuses to start with given flags.
#pragma once

#include "server/test_certificates.h"

#include <string>
#include <vector>

namespace ls::test {

// "--token-file=PATH" of this process's token file, now holding `token`.
std::string tokenFileFlag(const std::string& token);

// `more` with --tls-cert/--tls-key of the test server certificate appended.
std::vector<std::string> tlsFlags(const TestCertificates& c, std::vector<std::string> more = {});

// Starting a server with these flags fails with status 1, printing `message`.
void expectRefused(const std::vector<std::string>& flags, const std::string& message);

} // namespace ls::test
