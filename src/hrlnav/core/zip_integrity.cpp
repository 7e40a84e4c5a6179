#include "hrlnav/core/zip_integrity.hpp"

#include <zip.h>

#include <array>
#include <memory>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"

namespace hrlnav {

namespace {

std::string zip_problem(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

struct ArchiveCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct EntryCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

}  // namespace

void check_zip_archive(const std::filesystem::path& path, const ZipLimits& limits) {
  const std::string source = path.string();
  (void)check_regular_file(path, limits.max_file_bytes);
  int code = 0;
  // ZIP_CHECKCONS: the central directory must agree with the local headers and the file's end.
  std::unique_ptr<zip_t, ArchiveCloser> archive(zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code));
  if (!archive)
    throw InputError(source, "file", "not a readable archive (" + zip_problem(code) + "; corrupt or truncated?)");
  const zip_int64_t entries = zip_get_num_entries(archive.get(), 0);
  if (entries < 1) throw InputError(source, "file", "archive holds no entries");
  if (entries > limits.max_entries) {
    throw InputError(source, "file",
                     "archive holds " + std::to_string(entries) + " entries, over the limit of " +
                         std::to_string(limits.max_entries));
  }
  std::uint64_t total = 0;
  for (zip_int64_t i = 0; i < entries; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(archive.get(), static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) {
      throw InputError(source, "entry " + std::to_string(i), "unreadable directory record");
    }
    const std::string entry = (st.valid & ZIP_STAT_NAME) && st.name ? st.name : "entry " + std::to_string(i);
    total += st.size;
    if (total > limits.max_total_bytes) {
      throw InputError(source, entry,
                       "entries add up to more than " + std::to_string(limits.max_total_bytes) + " bytes");
    }
    std::unique_ptr<zip_file_t, EntryCloser> file(zip_fopen_index(archive.get(), static_cast<zip_uint64_t>(i), 0));
    if (!file) throw InputError(source, entry, std::string("cannot open: ") + zip_strerror(archive.get()));
    // Reading to the end is what makes libzip compare the CRC-32 and the stored size.
    std::array<char, 1 << 16> chunk;
    std::uint64_t read = 0;
    for (;;) {
      const zip_int64_t n = zip_fread(file.get(), chunk.data(), chunk.size());
      if (n < 0) {
        throw InputError(source, entry, std::string(zip_file_strerror(file.get())) + " (corrupt or truncated?)");
      }
      if (n == 0) break;
      read += static_cast<std::uint64_t>(n);
    }
    if (read != st.size) {
      throw InputError(source, entry,
                       "holds " + std::to_string(read) + " bytes, its record says " + std::to_string(st.size));
    }
  }
}

}  // namespace hrlnav
