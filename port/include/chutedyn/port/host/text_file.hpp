// Reading a text file whole, with every way it can go wrong named (host
// backend): the wind logs here, and every input of the CLI (a case, a
// table or grid, a CSV for diff or animate).
#ifndef CHUTEDYN_PORT_HOST_TEXT_FILE_HPP
#define CHUTEDYN_PORT_HOST_TEXT_FILE_HPP

#include <cstddef>
#include <string>

namespace chutedyn::port::host {

// The most a text file may hold: far beyond any case, table or recorded run
// (a 10^5-row CSV is 15 MB), and small enough that /dev/zero or
// /dev/urandom given as an input is refused in a moment.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

// Reads path into text. False with a message that names the path if it
// cannot be opened, is a folder, holds more than kMaxInputBytes, fails part
// way (the stream's error state is checked: EIO is an error, not the end),
// or holds a NUL byte (no input of the tool is binary; text after a NUL
// would otherwise be ignored by some readers and not others). A UTF-8 byte
// order mark at the start is removed, for every kind of input alike.
bool read_text_file(const std::string& path, std::string& text, std::string& error);

}  // namespace chutedyn::port::host

#endif  // CHUTEDYN_PORT_HOST_TEXT_FILE_HPP
