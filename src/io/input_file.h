// tvplan io — reading an input file whole, bounded: only regular files, at most a given size.
#pragma once

#include <cstdint>
#include <string>

namespace tvplan::io_detail {

/// The bytes of the regular file `path`. Checks with stat() before opening, so a FIFO or a
/// device never blocks or streams: throws InputError(path, 0, …) for a folder, anything that is
/// not a regular file, a file over `max_bytes` (naming the limit in MiB) or one that cannot be
/// opened or read. `kind` names the file in messages ("scene file", "CSV file").
std::string read_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind);

/// "" if `path` is a regular file of at most `max_bytes`, else why not ("not a regular file
/// (a FIFO)", "the file is 300 MiB, over the limit of 256 MiB for mesh files").
std::string check_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind);

/// `text` cut to `limits::kEchoedCharacters` for a message: longer values keep their start
/// and end in "… (N values)" with N their count of white-space separated pieces.
std::string echo(const std::string& text);

}  // namespace tvplan::io_detail
