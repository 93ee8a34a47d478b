// SHA-256 (OpenSSL) as lower-case hex, incrementally or of a whole buffer: the checksums of
// uploaded files and the content address of stored scenes.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace ls {

class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;
    void update(std::string_view bytes);
    std::string hex(); // finishes the digest

private:
    struct State;
    std::unique_ptr<State> state_;
};

std::string sha256Hex(std::string_view bytes);

} // namespace ls
