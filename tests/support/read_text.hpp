#pragma once
// A whole file as text (binary mode: bytes as stored); empty if unreadable.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace clicker::testing {

inline std::string read_text(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace clicker::testing
