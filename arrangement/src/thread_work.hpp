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
/// (At 64 KiB a path of a few hundred segments lost its vertex and node arrays at the end of each
/// call, and glibc gave the pages back: every call paid their page faults again, which callgrind
/// does not see. The bundled high-winding spiral, 784 segments, alone: 0.91x GLU at 64 KiB, 1.12x
/// at 256 KiB, 1.18x at 512 KiB, 1.16x at 1 MiB. What a thread keeps is then the working set of
/// its largest recent path: 0.5 MiB after a 500-segment polygon, 2.8 MiB after a 20,000-segment
/// one, against 0.23 and 0.30 MiB at 64 KiB.)
constexpr std::size_t kKeptBytes = std::size_t{512} << 10;

template <class Vector>
void release_if_large(Vector& v, std::size_t limit = kKeptBytes) {
  if (v.capacity() * sizeof(typename Vector::value_type) > limit) Vector().swap(v);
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
