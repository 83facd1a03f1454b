// The files one command writes, all of them whole or none.
//
// Every target is checked before any work starts (add), written to a
// temporary file next to it (write, or a program such as gnuplot writing
// the staged path), and renamed over its target only when every output of
// the command is ready (commit). What happens to a target:
//   - a new file: created with the usual mode (0666 less the umask);
//   - an existing regular file: replaced, keeping its permission bits;
//   - a symbolic link: its (resolved) target is written, the link stays;
//   - refused, before any work, with a message that names it: anything
//     that is not a regular file (a device such as /dev/full, a fifo, a
//     socket, a folder), a read-only file (no write bit: root too), a file
//     with other hard links (a new file would break them), a dangling
//     link, a file that is one of the command's inputs, and a file named
//     twice among its outputs.
// A command that fails (a run that fails, gnuplot missing) commits nothing:
// the destructor removes what was staged and every target is as it was.
#ifndef CHUTEDYN_EXAMPLES_CLI_OUTPUT_SET_HPP
#define CHUTEDYN_EXAMPLES_CLI_OUTPUT_SET_HPP

#include <sys/types.h>

#include <string>
#include <vector>

namespace chutedyn::host {

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  // A file the command reads: no output may be it. A path that does not
  // exist (yet) is no input.
  void add_input(const std::string& path);

  // Checks a target and creates its staged file (empty); staged is the path
  // to write. False with a message naming the target if it is refused.
  bool add(const std::string& target, std::string& staged, std::string& error);

  // Writes the whole of content to a staged file, checked to the close.
  static bool write(const std::string& staged, const std::string& content, std::string& error);

  // Renames every staged file over its target, once every target has been
  // checked again and every staged file is non-empty (an empty one was not
  // produced). A rename that fails names the outputs already in place.
  bool commit(std::string& error);

 private:
  struct Identity {
    dev_t device;
    ino_t inode;
  };
  struct Output {
    std::string target;    // as given, for messages
    std::string resolved;  // the file written: a link's target
    std::string staged;
    bool committed = false;
  };
  bool check(const Output& o, std::string& error) const;

  std::vector<Identity> inputs_;
  std::vector<Output> outputs_;
};

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_OUTPUT_SET_HPP
