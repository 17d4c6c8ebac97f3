#pragma once
// Where an output's bytes really go. A symlink is followed to the file it names (so the link
// survives), a device or FIFO is written in place (renaming over /dev/null would turn it into
// a regular file), "-" is stdout, and a regular file (or a new one) is replaced whole.
#include <sys/types.h>

#include <string>

namespace quadgrasp::host {

enum class OutputKind {
  Stdout,    // "-"
  InPlace,   // an existing device, FIFO or socket: opened and written, never replaced
  Replace,   // a regular file or a new one: a temporary beside it, renamed over it
};

struct OutputTarget {
  OutputKind kind = OutputKind::Replace;
  std::string path;       // after following symlinks ("-" for stdout)
  std::string folder;     // Replace: the folder holding `path`
  std::string name;       // Replace: the file name inside `folder`
  bool exists = false;    // the file (or device) is there now
  mode_t mode = 0;        // its permission bits when it exists
  uid_t owner = 0;        // kept on the replacement where the process may
  gid_t group = 0;
  bool character_device = false;  // /dev/null and its kind: bytes may be shared
  dev_t device = 0;       // its identity when it exists, to tell two names of one file
  ino_t inode = 0;
};

// False with a one-line `error` ("<path>: <problem>") for an empty name, a folder, a symlink
// loop or a chain too long.
bool resolve_output(const std::string& path, OutputTarget& target, std::string& error);

// True when `a` and `b` name the same file (through links, "." and ".." alike).
bool same_output(const OutputTarget& a, const OutputTarget& b);

}  // namespace quadgrasp::host
