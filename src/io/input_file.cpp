#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "io/limits.h"
#include "io/numbers.h"
#include "model/error.h"

namespace tvplan::io_detail {
namespace {

std::string file_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

std::string mebibytes(std::uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

/// "" or why `st` does not describe an acceptable input file.
std::string check_status(const struct stat& st, std::uint64_t max_bytes, const std::string& kind) {
  if (S_ISDIR(st.st_mode)) return "is a folder, not a " + kind;
  if (!S_ISREG(st.st_mode)) return "is " + file_kind(st.st_mode) + ", not a regular file; tvplan reads " + kind + "s only from regular files";
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    return "is " + mebibytes(static_cast<std::uint64_t>(st.st_size)) + ", over the limit of " + mebibytes(max_bytes) + " for a " + kind;
  return "";
}

}  // namespace

std::string check_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno == ENOENT ? "file not found" : "cannot open the " + kind;
  return check_status(st, max_bytes, kind);
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, "cannot open the " + kind);
  if (std::string why = check_status(st, max_bytes, kind); !why.empty()) throw InputError(path, 0, why);
  // O_NONBLOCK: should the path turn into a FIFO between stat and open, open does not wait for
  // a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path, 0, "cannot open the " + kind);
  std::string text;
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = "cannot read the " + kind;
  } else if (why = check_status(st, max_bytes, kind); why.empty()) {
    // Read at most one byte past the limit: a file that grew since fstat is refused, not read on.
    text.resize(static_cast<std::size_t>(st.st_size) + 1);
    std::size_t got = 0;
    while (got < text.size()) {
      const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        why = "cannot read the " + kind;
        break;
      }
      if (n == 0) break;
      got += static_cast<std::size_t>(n);
      if (got > max_bytes) {
        why = "grew over the limit of " + mebibytes(max_bytes) + " for a " + kind + " while it was read";
        break;
      }
      if (got == text.size()) text.resize(std::min<std::size_t>(text.size() * 2, max_bytes + 1));
    }
    text.resize(got);
  }
  ::close(fd);
  if (!why.empty()) throw InputError(path, 0, why);
  return text;
}

std::string echo(const std::string& text) {
  if (text.size() <= limits::kEchoedCharacters) return text;
  // Cut at character boundaries (UTF-8 continuation bytes are 10xxxxxx).
  std::size_t head = limits::kEchoedCharacters * 2 / 3, tail = text.size() - limits::kEchoedCharacters / 6;
  while (head > 0 && (static_cast<unsigned char>(text[head]) & 0xC0) == 0x80) --head;
  while (tail < text.size() && (static_cast<unsigned char>(text[tail]) & 0xC0) == 0x80) ++tail;
  const std::size_t pieces = split_whitespace(text).size();
  const std::string_view all(text);
  return std::string(trim(all.substr(0, head))) + " … " + std::string(trim(all.substr(tail))) + " (" + std::to_string(pieces) +
         (pieces == 1 ? " value)" : " values)");
}

}  // namespace tvplan::io_detail
