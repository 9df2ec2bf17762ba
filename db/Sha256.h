#pragma once
// SHA-256 (FIPS 180-4) of bytes, as lower-case hex: the records hash of a database (the same
// records give the same hash on either backend, docs/database.md, "Records hash").
#include <cstddef>
#include <cstdint>
#include <string>

namespace flutter::db {

class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t bytes);
    void update(const std::string& s) { update(s.data(), s.size()); }
    // The digest as 64 lower-case hex digits; the object is spent afterwards.
    std::string hex();

private:
    void block(const unsigned char* p);
    std::uint32_t h_[8];
    unsigned char buf_[64];
    std::size_t used_ = 0;
    std::uint64_t bits_ = 0;
};

std::string sha256Hex(const std::string& bytes);

}  // namespace flutter::db
