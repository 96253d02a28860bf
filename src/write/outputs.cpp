// Writing the outputs of one run together: staged next to their targets,
// then renamed into place, so that a failure leaves every target as it was.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/io.hpp"

namespace alphadecomp {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(int error, const std::string& path) {
  throw InputError(std::string("cannot write: ") + std::strerror(error), path);
}

// The file a path writes to: symlinks followed (a dangling one to where it
// points), then made absolute with every symlink of its folders resolved.
fs::path target_of(const std::string& path) {
  fs::path p = fs::absolute(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) break;
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : canonical;
}

bool same_file(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// A temporary name in the target's folder; the leaf is cut so that it stays
// within the 255 bytes a file name may have.
std::string temp_name_for(const fs::path& target, int attempt) {
  static std::atomic<unsigned> counter{0};
  const std::string leaf = target.filename().string().substr(0, 160);
  return (target.parent_path() / ("." + leaf + ".tmp-" + std::to_string(::getpid()) + "-" +
                                  std::to_string(counter++) + "-" + std::to_string(attempt)))
      .string();
}

// 0 or the errno of the failed write.
int write_all(int fd, const std::string& content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

struct Staged {
  const OutputFile* output = nullptr;
  fs::path target;
  std::string temp;    // empty: written in place (a device or a FIFO)
  bool existed = false;
  std::string backup;  // a hard link to the target as it was, while committing
  bool committed = false;
};

// Removes the temporaries and puts back what was replaced, unless dismissed.
class Rollback {
 public:
  explicit Rollback(std::vector<Staged>& staged) : staged_(staged) {}
  Rollback(const Rollback&) = delete;
  Rollback& operator=(const Rollback&) = delete;
  ~Rollback() {
    for (Staged& s : staged_) {
      if (!s.temp.empty() && !s.committed) ::unlink(s.temp.c_str());
      if (dismissed_) {
        if (!s.backup.empty()) ::unlink(s.backup.c_str());
      } else if (s.committed) {
        // Without a backup (no hard links on this file system) the file
        // replaced is gone; the new one stays rather than nothing.
        if (!s.backup.empty())
          std::rename(s.backup.c_str(), s.target.c_str());
        else if (!s.existed)
          ::unlink(s.target.c_str());
      } else if (!s.backup.empty()) {
        ::unlink(s.backup.c_str());
      }
    }
  }
  void dismiss() { dismissed_ = true; }

 private:
  std::vector<Staged>& staged_;
  bool dismissed_ = false;
};

int open_temp(const fs::path& target, std::string& temp) {
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = temp_name_for(target, attempt);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  return fd;
}

void stage(Staged& s) {
  const std::string& path = s.output->path;
  struct stat st {};
  const bool exists = ::stat(s.target.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw InputError("cannot write: is a folder", path);
  if (exists && !S_ISREG(st.st_mode)) return;  // a device or a FIFO: written in place, last
  s.existed = exists;
  const int fd = open_temp(s.target, s.temp);
  if (fd < 0) {
    const int error = errno;
    s.temp.clear();
    fail(error, path);
  }
  int error = write_all(fd, s.output->content);
  // A replaced file keeps its permissions.
  if (error == 0 && exists && ::fchmod(fd, st.st_mode & 07777) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(error, path);
}

void write_in_place(const Staged& s) {
  const int fd = ::open(s.target.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(errno, s.output->path);
  int error = write_all(fd, s.output->content);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(error, s.output->path);
}

}  // namespace

void check_output_paths(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  std::vector<fs::path> targets;
  bool stdout_taken = false;
  for (const std::string& out : outputs) {
    if (out.empty()) continue;
    if (out == "-") {
      if (stdout_taken) throw InputError("two outputs go to stdout ('-')");
      stdout_taken = true;
      continue;
    }
    if (fs::path(out).filename().empty()) throw InputError("cannot write: the path names no file", out);
    const fs::path t = target_of(out);
    for (const std::string& in : inputs) {
      if (in.empty() || in == "-") continue;
      if (same_file(t, target_of(in))) throw InputError("the output would overwrite the input", out);
    }
    for (const fs::path& other : targets)
      if (same_file(t, other)) throw InputError("two outputs name the same file", out);
    targets.push_back(t);
  }
}

void write_outputs(const std::vector<OutputFile>& outputs) {
  std::vector<std::string> paths;
  for (const OutputFile& o : outputs) paths.push_back(o.path);
  check_output_paths(paths, {});
  std::vector<Staged> staged;
  const OutputFile* to_stdout = nullptr;
  for (const OutputFile& o : outputs) {
    if (o.path == "-") {
      to_stdout = &o;
      continue;
    }
    staged.push_back({&o, target_of(o.path), {}, false, {}, false});
  }
  Rollback rollback(staged);
  for (Staged& s : staged) stage(s);
  // Every file is written: now rename them into place, keeping a link to each
  // file replaced until the last rename succeeded.
  for (Staged& s : staged) {
    if (s.temp.empty()) continue;
    if (s.existed) {
      std::string backup;
      for (int attempt = 0; attempt < 100; ++attempt) {
        backup = temp_name_for(s.target, attempt) + ".old";
        if (::link(s.target.c_str(), backup.c_str()) == 0) {
          s.backup = backup;
          break;
        }
        if (errno != EEXIST) break;
      }
    }
    if (std::rename(s.temp.c_str(), s.target.c_str()) != 0) fail(errno, s.output->path);
    s.committed = true;
  }
  for (const Staged& s : staged)
    if (s.temp.empty()) write_in_place(s);
  rollback.dismiss();
  if (to_stdout != nullptr) {
    std::cout << to_stdout->content << std::flush;
    if (!std::cout) throw InputError("cannot write to stdout");
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  // Here "-" is a file of that name, not stdout.
  write_outputs({{path == "-" ? "./-" : path, content}});
}

}  // namespace alphadecomp
