// The study loader and its checker (study::load_study) on any study.json, in
// a copy of tests/fixtures/one-block-study (so the texts and environments it
// names exist): never throws, and either loads a study or says what is wrong.
#include "fuzz_check.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>

namespace fs = std::filesystem;

namespace {

fs::path folder;

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // /dev/shm when there is one: a file write per input.
    const fs::path tmp = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    folder = tmp / ("clicker-fuzz-study-" + std::to_string(::getpid()));
    fs::remove_all(folder);
    fs::copy(fs::path(CLICKER_SOURCE_DIR) / "tests" / "fixtures" / "one-block-study", folder, fs::copy_options::recursive);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    {
        std::ofstream out(folder / "study.json", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    const clicker::study::StudyLoad load = clicker::study::load_study(folder, clicker::phases::standard_catalog());
    FUZZ_CHECK(load.study.has_value() != !load.errors.empty());
    if (load.study) {
        FUZZ_CHECK(!load.study->cells.empty());
        // What the server sends the page must serialise.
        (void)load.study->phases.dump();
        (void)load.study->strings.dump();
    }
    return 0;
}
