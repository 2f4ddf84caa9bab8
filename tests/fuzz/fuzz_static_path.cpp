// The static-file resolver (web::resolve_static_path) against a web root
// with files, a folder, and symlinks that leave it: never throws, and a path
// it resolves is a regular file under the root, whatever the target's
// spelling (percent escapes, "..", backslashes, NUL).
#include "fuzz_check.hpp"
#include "server/http/static_files.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string_view>

namespace fs = std::filesystem;

namespace {

fs::path root;

bool under(const fs::path& r, const fs::path& p)
{
    const auto [end, unused] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
    return end == r.end();
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    const fs::path base = fs::temp_directory_path() / ("clicker-fuzz-static-" + std::to_string(::getpid()));
    fs::remove_all(base);
    fs::create_directories(base / "web" / "js");
    fs::create_directories(base / "outside");
    std::ofstream(base / "web" / "index.html") << "<!doctype html>";
    std::ofstream(base / "web" / "js" / "main.js") << "export {};";
    std::ofstream(base / "outside" / "secret.txt") << "secret";
    fs::create_symlink(base / "outside", base / "web" / "escape");
    fs::create_symlink(base / "outside" / "secret.txt", base / "web" / "secret.txt");
    root = fs::canonical(base / "web");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view target(reinterpret_cast<const char*>(data), size);
    const auto file = clicker::web::resolve_static_path(root, target);
    if (file.status == clicker::web::Resolution::ok) {
        FUZZ_CHECK(under(root, file.path));
        FUZZ_CHECK(fs::is_regular_file(file.path));
        FUZZ_CHECK(file.path.filename() != "secret.txt");
    }
    (void)clicker::web::mime_type(file.path);
    return 0;
}
