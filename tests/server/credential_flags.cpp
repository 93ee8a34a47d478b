// Credential flags for server tests; see credential_flags.h.
#include "server/credential_flags.h"

#include "server/server_process.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace ls::test {

std::string tokenFileFlag(const std::string& token) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("lightscope-test-tokens-" + std::to_string(::getpid()));
    std::ofstream(path) << token << "\n";
    return "--token-file=" + path.string();
}

std::vector<std::string> tlsFlags(const TestCertificates& c, std::vector<std::string> more) {
    more.push_back("--tls-cert=" + c.serverCert.string());
    more.push_back("--tls-key=" + c.serverKey.string());
    return more;
}

void expectRefused(const std::vector<std::string>& flags, const std::string& message) {
    try {
        ServerProcess refused(flags);
        ADD_FAILURE() << "the server started with " << flags.front() << " ...";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("exited early (status 1)"), std::string::npos) << what;
        EXPECT_NE(what.find(message), std::string::npos) << what;
    }
}

} // namespace ls::test
