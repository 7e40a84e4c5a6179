// libFuzzer target for the archive check that guards every model and checkpoint load
// (check_zip_archive: the zip container LibTorch reads, its CRC-32s and sizes). Every
// input must either pass or raise InputError; the LibTorch reader behind it cannot be
// built here (clang 14 and 16 reject LibTorch's headers as C++20 against libstdc++ 12),
// so tests/learn/policy_file_test.cpp damages real model files under the sanitizers.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/zip_integrity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An in-memory file: libzip opens a path, and the disk is not what is being tested.
  const int fd = ::memfd_create("archive", MFD_CLOEXEC);
  if (fd < 0) return 0;
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  try {
    hrlnav::check_zip_archive("/proc/self/fd/" + std::to_string(fd));
  } catch (const hrlnav::InputError&) {
    // refused with a message: fine
  }
  ::close(fd);
  return 0;
}
