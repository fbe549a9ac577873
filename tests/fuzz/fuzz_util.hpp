#pragma once
// Shared by the fuzz targets (tests/fuzz/fuzz_*.cpp). The parsers under test read files, so each
// input is written into a private scratch folder first; the helpers also split one fuzz input into
// the several files a parser reads together.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

namespace shm::fuzz {

/// A fresh folder under the temp directory, made on first use by this process and removed at exit.
const std::filesystem::path& scratchDir();

/// Writes `bytes` to `path`, replacing it.
void writeFile(const std::filesystem::path& path, std::string_view bytes);

/// The input up to its first NUL byte and the rest after it (empty when there is none): one fuzz
/// input holding two files.
std::pair<std::string_view, std::string_view> splitAtNul(const std::uint8_t* data, std::size_t size);

}  // namespace shm::fuzz
