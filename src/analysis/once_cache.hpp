// A thread-safe get-or-build map from a string key to a shared immutable
// value, the building block of PreparationCache and InputCache.
//
//  * Each key is built once: the first request builds it outside the lock;
//    concurrent requests for the same key wait for that build and share its
//    result (or its exception); requests for different keys build
//    concurrently.
//  * A failed build is not kept: its waiters get the exception, the next
//    request builds again (a file may appear, a message should be current).
//  * Optional bound: with a capacity > 0, inserting beyond it forgets the
//    least recently used entries. A forgotten value lives on in the hands of
//    whoever holds it; only a later request rebuilds it.
//  * hits() counts requests served without building (waiters included),
//    builds() the builds started.
#pragma once

#include <cstddef>
#include <cstdint>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

namespace bladesail::analysis {

template <class Value>
class OnceCache {
 public:
  using Ptr = std::shared_ptr<const Value>;

  /// `capacity` 0: unbounded.
  explicit OnceCache(std::size_t capacity = 0) : capacity_(capacity) {}
  OnceCache(const OnceCache&) = delete;
  OnceCache& operator=(const OnceCache&) = delete;

  /// The value of `key`, built by `build()` (returning Ptr) if not held.
  template <class Build>
  Ptr get(const std::string& key, Build&& build) {
    std::promise<Ptr> promise;
    std::shared_future<Ptr> future;
    std::uint64_t id = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = entries_.find(key); it != entries_.end()) {
        ++hits_;
        order_.splice(order_.begin(), order_, it->second.position);
        future = it->second.future;
      } else {
        ++builds_;
        id = ++last_id_;
        future = promise.get_future().share();
        order_.push_front(key);
        entries_.emplace(key, Entry{future, order_.begin(), id});
        evict();
      }
    }
    if (id != 0) {
      try {
        promise.set_value(build());
      } catch (...) {
        promise.set_exception(std::current_exception());
        forget(key, id);
      }
    }
    return future.get();
  }

  std::size_t hits() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return hits_;
  }
  std::size_t builds() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return builds_;
  }
  std::size_t size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

 private:
  struct Entry {
    std::shared_future<Ptr> future;
    std::list<std::string>::iterator position;  ///< In order_, most recent first.
    std::uint64_t id = 0;                       ///< Tells a rebuilt entry from a forgotten one.
  };

  /// Drops least recently used entries beyond the capacity (lock held).
  void evict() {
    while (capacity_ > 0 && entries_.size() > capacity_) {
      entries_.erase(order_.back());
      order_.pop_back();
    }
  }

  /// Drops the entry of a failed build, unless it was replaced meanwhile.
  void forget(const std::string& key, std::uint64_t id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = entries_.find(key); it != entries_.end() && it->second.id == id) {
      order_.erase(it->second.position);
      entries_.erase(it);
    }
  }

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Entry> entries_;
  std::list<std::string> order_;
  std::size_t hits_ = 0, builds_ = 0;
  std::uint64_t last_id_ = 0;
};

}  // namespace bladesail::analysis
