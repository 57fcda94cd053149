// Helpers for the unit tests only: a fresh temporary folder, and how many entries a folder holds.
#pragma once
#include <dirent.h>
#include <stdlib.h>

#include <string>

namespace rf::testing {

inline std::string tmpdir() {
  char t[] = "/tmp/rf-test-XXXXXX";
  return std::string(mkdtemp(t));
}

// Every entry but . and .. (temporaries start with a dot: they count).
inline int entries(const std::string& dir) {
  int n = 0;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    n += name != "." && name != "..";
  }
  closedir(d);
  return n;
}

}  // namespace rf::testing
