// libFuzzer harness: the scene reader on arbitrary bytes. Every input must either parse or
// raise InputError; anything else (a crash, a sanitizer report, another exception, a hang
// caught by -timeout) is a finding. Mesh paths resolve under a folder that does not exist.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tvplan::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/tvplan-fuzz/scene.xml");
  } catch (const tvplan::InputError&) {
  }
  return 0;
}
