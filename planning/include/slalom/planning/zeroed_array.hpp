#pragma once

#include <cassert>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace slalom::planning {

// A fixed-size array of trivially copyable T with every byte zero, from calloc: at lattice sizes the
// pages come zeroed from the kernel and are faulted in only when touched, so a per-cell cache that a
// query touches sparsely costs what the query touches, not the lattice's size (std::vector writes every
// element).
template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  explicit ZeroedArray(std::size_t size) : data_(static_cast<T*>(std::calloc(size, sizeof(T)))), size_(size) {
    if (data_ == nullptr && size > 0) throw std::bad_alloc();
  }

  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) {
    assert(i < size_);
    return data_.get()[i];
  }
  const T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_.get()[i];
  }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_;
};

}  // namespace slalom::planning
