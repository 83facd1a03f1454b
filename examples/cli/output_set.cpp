#include "output_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace chutedyn::host {
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// The folder part and the name part of a path ("a.csv" is in ".").
void split(const std::string& path, std::string& folder, std::string& name) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    folder = ".";
    name = path;
  } else {
    folder = slash == 0 ? "/" : path.substr(0, slash);
    name = path.substr(slash + 1);
  }
}

bool real_path(const std::string& path, std::string& out) {
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer) == nullptr) return false;
  out = buffer;
  return true;
}

}  // namespace

OutputSet::~OutputSet() {
  for (const Output& o : outputs_)
    if (!o.committed) ::unlink(o.staged.c_str());
}

void OutputSet::add_input(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) inputs_.push_back({st.st_dev, st.st_ino});
}

bool OutputSet::check(const Output& o, std::string& error) const {
  struct stat st {};
  if (::stat(o.resolved.c_str(), &st) != 0) {
    if (errno == ENOENT) return true;  // a new file
    error = o.target + ": cannot write: " + errno_text();
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    error = o.target +
            ": not a regular file (a device, a fifo, a socket or a folder): refused as an output";
    return false;
  }
  if (st.st_nlink > 1) {
    error = o.target + ": has " + std::to_string(st.st_nlink) +
            " hard links; a new file would break them: refused as an output";
    return false;
  }
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 ||
      ::access(o.resolved.c_str(), W_OK) != 0) {
    error = o.target + ": is read-only: refused as an output";
    return false;
  }
  for (const Identity& in : inputs_) {
    if (in.device == st.st_dev && in.inode == st.st_ino) {
      error = o.target + ": is an input of this command: refused as an output";
      return false;
    }
  }
  return true;
}

bool OutputSet::add(const std::string& target, std::string& staged, std::string& error) {
  if (target.empty()) {
    error = "an output's file name is empty";
    return false;
  }
  Output o;
  o.target = target;
  // A link is followed to the file it names; that file's folder is where
  // the staged file goes (a rename stays within one file system).
  std::string path = target;
  struct stat lst {};
  if (::lstat(target.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode) && !real_path(target, path)) {
    error = target + ": a symbolic link to nothing that can be written (" + errno_text() +
            "): refused as an output";
    return false;
  }
  std::string folder, name, real_folder;
  split(path, folder, name);
  if (name.empty() || name == "." || name == "..") {
    error = target + ": not a file name: refused as an output";
    return false;
  }
  if (!real_path(folder, real_folder)) {
    error = target + ": cannot write: its folder " + folder + ": " + errno_text();
    return false;
  }
  o.resolved = (real_folder == "/" ? "" : real_folder) + "/" + name;
  for (const Output& other : outputs_) {
    if (other.resolved == o.resolved) {
      error = target + ": named twice among this command's outputs";
      return false;
    }
  }
  if (!check(o, error)) return false;

  o.staged = (real_folder == "/" ? "" : real_folder) + "/." + name + ".chutedyn-" +
             std::to_string(::getpid()) + "-" + std::to_string(outputs_.size()) + ".tmp";
  const int fd = ::open(o.staged.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    error = target + ": cannot write: " + errno_text();
    return false;
  }
  struct stat st {};
  bool ok = true;
  if (::stat(o.resolved.c_str(), &st) == 0) ok = ::fchmod(fd, st.st_mode & 07777) == 0;
  if (::close(fd) != 0) ok = false;
  if (!ok) {
    error = target + ": cannot write: " + errno_text();
    ::unlink(o.staged.c_str());
    return false;
  }
  staged = o.staged;
  outputs_.push_back(o);
  return true;
}

bool OutputSet::write(const std::string& staged, const std::string& content, std::string& error) {
  const int fd = ::open(staged.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    error = staged + ": cannot write: " + errno_text();
    return false;
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = staged + ": cannot write: " + (n < 0 ? errno_text() : std::string("no progress"));
      ::close(fd);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    error = staged + ": cannot write: " + errno_text();
    return false;
  }
  return true;
}

bool OutputSet::commit(std::string& error) {
  for (const Output& o : outputs_) {
    if (!check(o, error)) return false;
    // Every output of the CLI has a header at least: an empty staged file
    // is one its writer (gnuplot) did not produce.
    struct stat st {};
    if (::stat(o.staged.c_str(), &st) != 0 || st.st_size == 0) {
      error = o.target + ": was not produced: nothing written";
      return false;
    }
  }
  std::string written;
  for (Output& o : outputs_) {
    if (::rename(o.staged.c_str(), o.resolved.c_str()) != 0) {
      error = o.target + ": cannot write: " + errno_text() +
              (written.empty() ? std::string() : "; already written:" + written);
      return false;
    }
    o.committed = true;
    written += " " + o.target;
  }
  return true;
}

}  // namespace chutedyn::host
