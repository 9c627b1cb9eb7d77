#include "io/folder_lock.hpp"

#include "io/config_error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace sfrdem::io {

namespace {
// The folder itself is locked (a directory's descriptor takes flock), so no lock file is ever made,
// left behind or swept away by --force.
int open_folder(const std::string& dir) { return ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); }
}  // namespace

FolderLock::FolderLock(const std::string& dir) : fd_(open_folder(dir)) {
  if (fd_ < 0) throw ConfigError(dir, "", std::string("cannot open the folder to lock it: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw ConfigError(dir, "", "is in use by another sfrdem run: wait for it to end, or stop it first");
    throw ConfigError(dir, "", std::string("cannot lock the folder: ") + std::strerror(error));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

bool folder_in_use(const std::string& dir) {
  const int fd = open_folder(dir);
  if (fd < 0) return false;
  const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return busy;
}

}  // namespace sfrdem::io
