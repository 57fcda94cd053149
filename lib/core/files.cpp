#include "core/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <sstream>

#include "core/error.hpp"

namespace rf {
namespace {
std::string errno_text() { return std::strerror(errno); }

std::string parent_dir(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

void fsync_path(const std::string& path, int flags) {
  int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw Error(path, "", "cannot open for fsync: " + errno_text());
  int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0 && flags != O_RDONLY) throw Error(path, "", "fsync failed: " + errno_text());
}
}  // namespace

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string read_text(const std::string& path) {
  std::ostringstream ss;
  if (path == "-") {
    ss << std::cin.rdbuf();
    return ss.str();
  }
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw Error(path, "", "cannot read: " + errno_text());
  if (S_ISDIR(st.st_mode)) throw Error(path, "", "is a folder, expected a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(path, "", "cannot read: " + errno_text());
  // read into a string of the file's size (and on, if it grew meanwhile), not through a stream that grows by copies
  std::string text(static_cast<size_t>(st.st_size) + 1, '\0');
  size_t got = 0;
  for (;;) {
    if (got == text.size()) text.resize(2 * text.size());
    const ssize_t n = ::read(fd, &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw Error(path, "", "cannot read: " + why);
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

namespace {
// The temporaries this process has open, for remove_temps_now (a signal handler): fixed slots of strdup'ed paths.
std::array<std::atomic<char*>, 256> live_temps{};

void track_temp(const std::string& tmp) {
  char* p = ::strdup(tmp.c_str());
  for (auto& slot : live_temps) {
    char* empty = nullptr;
    if (slot.compare_exchange_strong(empty, p)) return;
  }
  std::free(p);  // more than 256 at once: not tracked (none of the tools comes near)
}

void untrack_temp(const std::string& tmp) {
  for (auto& slot : live_temps) {
    char* p = slot.load();
    if (p && tmp == p && slot.compare_exchange_strong(p, nullptr)) {
      std::free(p);
      return;
    }
  }
}

void remove_temp(const std::string& tmp) {
  ::unlink(tmp.c_str());
  untrack_temp(tmp);
}

// A new empty temporary beside path (".NAME.tmp.PID.XXXXXX", mode 0644): the process id tells a sweep whether its
// writer is still running.
std::string make_temp(const std::string& path) {
  const std::string dir = parent_dir(path);
  const std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::string tmpl = dir + "/." + base + ".tmp." + std::to_string(::getpid()) + ".XXXXXX";
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw Error(path, "", "cannot create a temporary file in " + dir + ": " + errno_text());
  ::fchmod(fd, 0644);
  ::close(fd);
  track_temp(tmpl);
  return tmpl;
}

}  // namespace

void remove_temps_now() {
  for (auto& slot : live_temps)
    if (char* p = slot.load()) ::unlink(p);
}

void write_atomic(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string dir = parent_dir(path);
  const std::string tmp = make_temp(path);
  try {
    write(tmp);
    struct stat st;
    if (::stat(tmp.c_str(), &st) != 0 || st.st_size == 0)
      throw Error(path, "", "nothing was written (is the disk full?)");
    fsync_path(tmp, O_RDWR);
    if (::rename(tmp.c_str(), path.c_str()) != 0) throw Error(path, "", "cannot rename into place: " + errno_text());
    untrack_temp(tmp);
  } catch (...) {
    remove_temp(tmp);
    throw;
  }
  fsync_path(dir, O_RDONLY);
}

namespace {
// The bytes into an existing temporary, every write and the close checked; errors name `path`.
void write_fd(const std::string& tmp, const std::string& path, const std::vector<std::string_view>& parts) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw Error(path, "", "cannot write: " + errno_text());
  for (const std::string_view bytes : parts) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        const std::string why = k < 0 ? errno_text() : "no progress";
        ::close(fd);
        throw Error(path, "", "cannot write: " + why);
      }
      done += static_cast<size_t>(k);
    }
  }
  if (::close(fd) != 0) throw Error(path, "", "cannot write: " + errno_text());
}

// One output: its path and its bytes, in parts (written one after the other, never copied into one string).
struct Output {
  const std::string& path;
  std::vector<std::string_view> parts;
};

void write_outputs(const std::vector<Output>& files) {
  std::vector<std::string> tmps;
  auto remove_tmps = [&](size_t from) {
    for (size_t i = from; i < tmps.size(); ++i)
      if (!tmps[i].empty()) remove_temp(tmps[i]);
  };
  try {
    for (const auto& [path, parts] : files) {
      if (path == "-") {
        tmps.emplace_back();
        continue;
      }
      struct stat st;
      if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw Error(path, "", "is a folder, expected a file");
      tmps.push_back(make_temp(path));
      write_fd(tmps.back(), path, parts);
      fsync_path(tmps.back(), O_RDWR);
    }
  } catch (...) {
    remove_tmps(0);
    throw;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (files[i].path == "-") continue;
    if (::rename(tmps[i].c_str(), files[i].path.c_str()) != 0) {
      const std::string why = errno_text();
      remove_tmps(i);
      throw Error(files[i].path, "", "cannot rename into place: " + why);
    }
    untrack_temp(tmps[i]);
    fsync_path(parent_dir(files[i].path), O_RDONLY);
  }
  for (const auto& [path, parts] : files)
    if (path == "-") {
      for (const std::string_view bytes : parts) std::cout << bytes;
      std::cout << std::flush;
      if (!std::cout) throw Error("-", "", "cannot write to standard output");
    }
}
}  // namespace

void write_bytes(const std::string& path, const std::string& bytes) { write_outputs({{path, {bytes}}}); }

void write_parts(const std::string& path, const std::vector<std::string_view>& parts) {
  write_outputs({{path, parts}});
}

void write_all(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<Output> outputs;
  for (const auto& [path, bytes] : files) outputs.push_back({path, {bytes}});
  write_outputs(outputs);
}

void write_text(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw Error("-", "", "cannot write to standard output");
    return;
  }
  write_bytes(path, text);
}

}  // namespace rf
