#pragma once
// A thread-safe least-recently-used map bounded by the bytes its entries
// declare. Values are shared, immutable: a reader keeps its copy alive even
// when the entry is evicted under it.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace milstol::api {

template <typename Value>
class LruCache {
 public:
  using Pointer = std::shared_ptr<const Value>;

  explicit LruCache(size_t capacity_bytes) : capacity_(capacity_bytes) {}

  Pointer find(const std::string& key) {
    std::lock_guard lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) {
      ++misses_;
      return nullptr;
    }
    ++hits_;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->value;
  }

  // Inserts or refreshes; returns false when the key was already present.
  // An entry larger than the whole capacity is not kept.
  bool insert(const std::string& key, Pointer value, size_t bytes) {
    std::lock_guard lock(mutex_);
    const auto it = index_.find(key);
    if (it != index_.end()) {
      order_.splice(order_.begin(), order_, it->second);
      return false;
    }
    if (bytes > capacity_) return true;
    order_.push_front(Entry{key, std::move(value), bytes});
    index_[key] = order_.begin();
    used_ += bytes;
    while (used_ > capacity_) {
      const Entry& victim = order_.back();
      used_ -= victim.bytes;
      index_.erase(victim.key);
      order_.pop_back();
      ++evictions_;
    }
    return true;
  }

  struct Stats {
    size_t entries, bytes, capacity_bytes;
    unsigned long long hits, misses, evictions;
  };
  Stats stats() const {
    std::lock_guard lock(mutex_);
    return {index_.size(), used_, capacity_, hits_, misses_, evictions_};
  }
  std::vector<std::string> keys() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const Entry& e : order_) out.push_back(e.key);
    return out;
  }

 private:
  struct Entry {
    std::string key;
    Pointer value;
    size_t bytes;
  };
  mutable std::mutex mutex_;
  std::list<Entry> order_;
  std::unordered_map<std::string, typename std::list<Entry>::iterator> index_;
  size_t capacity_;
  size_t used_ = 0;
  unsigned long long hits_ = 0, misses_ = 0, evictions_ = 0;
};

}  // namespace milstol::api
