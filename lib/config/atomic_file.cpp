#include "lib/config/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <system_error>

#include "lib/config/input_error.hpp"

namespace sptune {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string(), "cannot write output file (is the folder writable?)");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();  // a full disk can show only here, when the last buffer goes out
    if (!out) {
      std::filesystem::remove(tmp);
      throw InputError(path.string(), "writing the output file failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw InputError(path.string(), "cannot replace output file: " + ec.message());
  }
}

}  // namespace sptune
