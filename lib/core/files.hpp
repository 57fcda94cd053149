// Reading inputs and writing outputs atomically (temporary file in the target's folder, fsync, rename).
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rf {

// Whole file (or standard input for "-") as a string. Throws rf::Error naming the file.
std::string read_text(const std::string& path);

// Calls write(tmp_path) to produce the file under a temporary name in the same folder, then fsyncs it,
// renames it over `path` and fsyncs the folder. On any failure the temporary is removed and `path` is
// untouched. This is the only way the project writes an output file. A writer that leaves an empty file (a library
// that cannot report a full disk) is an error too.
void write_atomic(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);

// Bytes to a file through write_atomic, every write and the close checked: a full disk is an error naming the file,
// never a short or empty file in place of the old one. Every output the project encodes itself goes this way.
void write_bytes(const std::string& path, const std::string& bytes);
// The same for bytes in parts, written one after the other (a header and a large buffer, with no copy into one).
void write_parts(const std::string& path, const std::vector<std::string_view>& parts);

// Several outputs of one step, all or none: each (path, bytes) is written to its temporary and fsynced first; only
// when every one is written are they renamed into place, in the order given (put the step's make target last). A
// failure before the renames leaves every target as it was. "-" as a path writes to standard output, after the rest.
void write_all(const std::vector<std::pair<std::string, std::string>>& files);

// Text output: "-" writes to standard output, anything else goes through write_bytes.
void write_text(const std::string& path, const std::string& text);

bool file_exists(const std::string& path);

// Removes the temporaries of outputs this process is writing; async-signal-safe (the tools call it on SIGTERM,
// SIGINT and SIGHUP before they die, so a stopped run leaves no temporary behind).
void remove_temps_now();

}  // namespace rf
