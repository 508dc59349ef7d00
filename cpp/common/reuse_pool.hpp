#pragma once
// Objects kept between uses, so that their memory is not given back and taken
// again each time: a lease takes a free one (or makes one) and gives it back
// when it ends. As many are kept as were ever leased at once. Thread-safe.
//
// Why: a fresh buffer of megabytes costs the kernel a page fault per 4 KB at
// its first touch, and glibc's allocator hands big buffers back to the kernel
// when they are freed; the grounding's buffers for a 4-minute dance (some
// 11 MB) cost a fifth of its time that way (cpp/grounding/GROUNDING.md,
// "Buffers kept").
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace dancevo {

template <typename T>
class ReusePool {
 public:
  class Lease {
   public:
    Lease(ReusePool& pool, std::unique_ptr<T> item) : pool_(&pool), item_(std::move(item)) {}
    Lease(Lease&& other) noexcept = default;  // (the moved-from one gives nothing back)
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Lease& operator=(Lease&&) = delete;
    ~Lease() {
      if (item_) pool_->give_back(std::move(item_));
    }
    T& operator*() const noexcept { return *item_; }
    T* operator->() const noexcept { return item_.get(); }

   private:
    ReusePool* pool_;
    std::unique_ptr<T> item_;
  };

  // A free object (as its last lease left it) or, when none is free, a new one.
  Lease lease() {
    {
      const std::lock_guard lock(lock_);
      if (!free_.empty()) {
        std::unique_ptr<T> item = std::move(free_.back());
        free_.pop_back();
        return Lease(*this, std::move(item));
      }
    }
    return Lease(*this, std::make_unique<T>());
  }

 private:
  void give_back(std::unique_ptr<T> item) noexcept {
    const std::lock_guard lock(lock_);
    try {
      free_.push_back(std::move(item));
    } catch (...) {
      // No room to keep it: it is freed (the next lease makes a new one).
    }
  }

  std::mutex lock_;
  std::vector<std::unique_ptr<T>> free_;
};

}  // namespace dancevo
