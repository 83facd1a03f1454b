#include "chutedyn/port/host/text_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace chutedyn::port::host {

bool read_text_file(const std::string& path, std::string& text, std::string& error) {
  text.clear();
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    std::fclose(f);
    error = path + ": is a folder, not a file";
    return false;
  }
  char buffer[1 << 16];
  bool too_large = false;
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
    if (n == 0) break;
    if (text.size() + n > kMaxInputBytes) {
      too_large = true;
      break;
    }
    text.append(buffer, n);
  }
  const int read_errno = errno;
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (too_large) {
    error = path + ": larger than " + std::to_string(kMaxInputBytes >> 20) +
            " MiB, the limit of an input: refused";
    return false;
  }
  if (failed) {
    error = path + ": read error: " + std::strerror(read_errno != 0 ? read_errno : EIO);
    return false;
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    error = path + ": holds a NUL byte (byte " + std::to_string(nul + 1) + "): not a text file";
    return false;
  }
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  return true;
}

}  // namespace chutedyn::port::host
