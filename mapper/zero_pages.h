// ZeroPages: an array whose memory is allocated on first touch. It is an anonymous mapping of
// the address space (mmap), which the kernel backs with memory one 4 KiB page at a time, when a
// page is first written; until then every element reads as zero. So a grid sized for a 2 km x
// 2 km run costs memory for the pages its scans touched, not for its bounding box (README
// "Benchmarks": the memory of a sparse run), its elements still one flat array (the grid lays its
// cells out in square tiles of a page each: mapper/occupancy_grid.h).
//
// T must be trivially copyable with all-zero bits its zero (float +0.0, integers). The reference
// the lazy mapping is held to (Storage::kDense) is the same array with every page touched at
// construction: the memory a plain std::vector would take.
#ifndef ODOLAB_MAPPER_ZERO_PAGES_H_
#define ODOLAB_MAPPER_ZERO_PAGES_H_

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace odolab::mapper {

enum class Storage { kOnFirstTouch, kDense };

// The untyped mapping.
class ZeroPageBytes {
 public:
  ZeroPageBytes() = default;
  // Throws std::bad_alloc when the address space cannot hold 'bytes'.
  ZeroPageBytes(std::size_t bytes, Storage storage);
  ~ZeroPageBytes();
  // A copy holds the same bytes; it touches only the pages whose bytes are not all zero.
  ZeroPageBytes(const ZeroPageBytes& other);
  ZeroPageBytes& operator=(const ZeroPageBytes& other);
  ZeroPageBytes(ZeroPageBytes&& other) noexcept;
  ZeroPageBytes& operator=(ZeroPageBytes&& other) noexcept;

  void* data() const { return data_; }
  std::size_t bytes() const { return bytes_; }
  Storage storage() const { return storage_; }
  // Every byte back to zero, the memory given back (dense: touched again).
  void Zero();
  // The bytes of the pages mapped now (mincore): those written, and those only read, which map
  // the kernel's shared zero page and cost no memory (the process's resident set does not count
  // them).
  std::size_t ResidentBytes() const;

 private:
  void Release();
  void* data_ = nullptr;
  std::size_t bytes_ = 0;   // as asked
  std::size_t mapped_ = 0;  // rounded up to whole pages
  Storage storage_ = Storage::kOnFirstTouch;
};

template <typename T>
class ZeroPages {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  ZeroPages() = default;
  explicit ZeroPages(std::size_t size, Storage storage = Storage::kOnFirstTouch)
      : bytes_(CheckedBytes(size), storage), size_(size) {}
  ZeroPages(const ZeroPages&) = default;
  ZeroPages& operator=(const ZeroPages&) = default;
  ZeroPages(ZeroPages&& other) noexcept
      : bytes_(std::move(other.bytes_)), size_(std::exchange(other.size_, 0)) {}
  ZeroPages& operator=(ZeroPages&& other) noexcept {
    bytes_ = std::move(other.bytes_);
    size_ = std::exchange(other.size_, 0);
    return *this;
  }

  std::size_t size() const { return size_; }
  T* data() { return static_cast<T*>(bytes_.data()); }
  const T* data() const { return static_cast<const T*>(bytes_.data()); }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }
  void Zero() { bytes_.Zero(); }
  std::size_t ResidentBytes() const { return bytes_.ResidentBytes(); }
  Storage storage() const { return bytes_.storage(); }

 private:
  static std::size_t CheckedBytes(std::size_t size) {
    if (size > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return size * sizeof(T);
  }
  ZeroPageBytes bytes_;
  std::size_t size_ = 0;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_ZERO_PAGES_H_
