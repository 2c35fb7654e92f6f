#pragma once
// Output files are written whole or not at all: the text goes to a temporary
// file beside the target, which is then renamed over it (atomic on POSIX).
// A crash or error never leaves a half-written output.
#include <filesystem>
#include <string_view>

namespace sptune {

// Throws InputError naming the path when the folder is missing or unwritable.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace sptune
