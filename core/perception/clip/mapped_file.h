#ifndef VLPG_CORE_PERCEPTION_CLIP_MAPPED_FILE_H_
#define VLPG_CORE_PERCEPTION_CLIP_MAPPED_FILE_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace vlpg {

// A whole file mapped read-only into memory (private, so the bytes seen never change under a
// reader). Pages are read from the page cache on first touch and count in this process's RSS
// until release() drops them. Not copyable; movable. Throws SafetensorsError(kUnreadable) when
// the file cannot be opened or mapped.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

  // Reads the pages of [data, data + size) in at once (one system call instead of a fault per
  // few pages; a no-op on kernels before 5.14). Bytes outside the mapping are ignored.
  void populate(const void* data, std::size_t size) const;

  // Drops the resident pages wholly inside [data, data + size) from this process (a later read
  // of them faults them back in from the file), so that a loader holds one copy of what it has
  // converted. Bytes outside the mapping are ignored.
  void release(const void* data, std::size_t size) const;

 private:
  // [begin, end) of whole pages of the mapping that cover [data, data + size) ('outward') or lie
  // inside it; false when that is empty.
  bool clip(const void* data, std::size_t size, bool outward, std::uintptr_t& begin,
            std::uintptr_t& end) const;

  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_MAPPED_FILE_H_
