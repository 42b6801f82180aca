#pragma once
// Private to the arrangement library: work buffers kept per thread between calls. A scene is many
// small calls (the tiger is 130 paths of about 50 segments), and each call's few dozen work
// vectors, allocated and freed every time, cost about a tenth of its time; kept, they are cleared
// and refilled in the capacity they already have.
//
//   ThreadWork<W> w;   // this thread's W, or a fresh one when that is in use (re-entry)
//   w->some_vector ... // W's buffers hold whatever the last call left: clear or assign them first
//
// When the call ends, W::trim() runs on the kept instance: it releases buffers that grew past a
// limit (release_if_large), so a large input does not leave its memory behind.
#include <cstddef>
#include <memory>
#include <utility>

namespace arcsweep::detail {

/// Buffers at most this many bytes are kept between calls; larger ones go back to the allocator.
constexpr std::size_t kKeptBytes = std::size_t{64} << 10;

template <class Vector>
void release_if_large(Vector& v) {
  if (v.capacity() * sizeof(typename Vector::value_type) > kKeptBytes) Vector().swap(v);
  else v.clear();
}

template <class W>
class ThreadWork {
 public:
  ThreadWork() {
    Slot& s = slot();
    if (!s.busy) {
      s.busy = true;
      work_ = &s.work;
    } else {
      own_ = std::make_unique<W>();
      work_ = own_.get();
    }
  }
  ~ThreadWork() {
    if (own_) return;
    work_->trim();
    slot().busy = false;
  }
  ThreadWork(const ThreadWork&) = delete;
  ThreadWork& operator=(const ThreadWork&) = delete;

  W& operator*() const { return *work_; }
  W* operator->() const { return work_; }

 private:
  struct Slot {
    W work;
    bool busy = false;
  };
  static Slot& slot() {
    thread_local Slot s;
    return s;
  }
  W* work_ = nullptr;
  std::unique_ptr<W> own_;
};

}  // namespace arcsweep::detail
