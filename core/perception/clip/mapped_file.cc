#include "core/perception/clip/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "core/perception/clip/safetensors.h"

namespace vlpg {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw SafetensorsError(SafetensorsError::Reason::kUnreadable,
                         path.string() + ": " + what + ": " + std::strerror(errno));
}

// Closes the descriptor when the constructor leaves (the mapping outlives it).
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) {
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) fail(path, "cannot open for reading");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail(path, "cannot stat");
  size_ = static_cast<std::size_t>(info.st_size);
  if (size_ == 0) return;  // mmap refuses an empty length; an empty view needs no mapping.
  void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, file.fd, 0);
  if (mapped == MAP_FAILED) fail(path, "cannot map");
  data_ = static_cast<const char*>(mapped);
  // The loaders read each tensor once, front to back.
  ::madvise(mapped, size_, MADV_SEQUENTIAL);
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), size_);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  std::swap(data_, other.data_);
  std::swap(size_, other.size_);
  return *this;
}

void MappedFile::release(const void* data, std::size_t size) const {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto base = reinterpret_cast<std::uintptr_t>(data_);
  auto begin = reinterpret_cast<std::uintptr_t>(data);
  auto end = begin + size;
  if (data_ == nullptr || end <= base || begin >= base + size_) return;
  begin = std::max(begin, base);
  end = std::min(end, base + size_);
  begin = (begin + page - 1) / page * page;  // Whole pages inside the range only: a neighbour's
  end = end / page * page;                   // bytes on a shared page stay resident.
  if (begin < end) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
}

}  // namespace vlpg
