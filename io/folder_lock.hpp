#pragma once
// One run per results folder. A run holds an exclusive flock(2) on its folder for as long as it
// lives; the kernel drops it when the process ends, however it ends (SIGKILL included), so a lock
// is never left stale. A second run on the same folder is refused rather than writing beside it.
#include <string>

namespace sfrdem::io {

class FolderLock {
 public:
  // Locks the existing folder; io::ConfigError naming it when another process holds it.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Whether a live process holds the folder's lock (false for a folder that does not exist).
bool folder_in_use(const std::string& dir);

}  // namespace sfrdem::io
