// The lazy points' recipes come from per-thread free lists (kernel/src/recipe_pool.cpp): blocks
// must be distinct, aligned, intact, reused after release, and handed on when a thread ends.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <memory>
#include <set>
#include <thread>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/huge_pages.hpp>  // ARCSWEEP_HUGE_PAGES_ASAN
#include <arcsweep/kernel/root_point.hpp>

using namespace arcsweep;

namespace {

#if defined(ARCSWEEP_HUGE_PAGES_ASAN)
constexpr bool kPooled = false;  // under ASan every recipe comes from ::operator new
#else
constexpr bool kPooled = true;
#endif

// A recipe of N payload bytes (and alignment A), each byte set to one value.
template <std::size_t N, std::size_t A = 8>
class Padded final : public RootPoint::Recipe {
 public:
  explicit Padded(unsigned char v) { std::memset(bytes_, v, N); }
  bool intact(unsigned char v) const {
    for (std::size_t i = 0; i < N; ++i)
      if (bytes_[i] != v) return false;
    return true;
  }

 protected:
  RootPoint::Exact compute() const override { return {Rational(1), Rational(0), Rational(2), Rational(0), Rational(0)}; }

 private:
  alignas(A) unsigned char bytes_[N];
};

struct Any {
  std::unique_ptr<RootPoint::Recipe> p;
  unsigned char v;
  bool (*intact)(const RootPoint::Recipe&, unsigned char);
  std::size_t align;
};

template <class T>
Any make(unsigned char v) {
  return {std::make_unique<T>(v), v, [](const RootPoint::Recipe& r, unsigned char x) { return static_cast<const T&>(r).intact(x); },
          alignof(T)};
}

// Interleaved recipes of every size class and beyond (16-aligned ones among them), n of each.
std::vector<Any> many(std::size_t n, unsigned seed) {
  std::vector<Any> out;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<unsigned char>((i * 31 + seed) % 251);
    out.push_back(make<Padded<1>>(v));
    out.push_back(make<Padded<8>>(v));
    out.push_back(make<Padded<9>>(v));
    out.push_back(make<Padded<16, 16>>(v));
    out.push_back(make<Padded<24>>(v));
    out.push_back(make<Padded<40>>(v));
    out.push_back(make<Padded<32, 16>>(v));
    out.push_back(make<Padded<73>>(v));
    out.push_back(make<Padded<104>>(v));
    out.push_back(make<Padded<200>>(v));  // past the largest class: ::operator new
  }
  return out;
}

bool all_good(const std::vector<Any>& v) {
  for (const Any& a : v) {
    if (!a.p || reinterpret_cast<std::uintptr_t>(a.p.get()) % a.align != 0 || !a.intact(*a.p, a.v)) return false;
  }
  return true;
}

// How many of n recipes made on a new thread (which then ends) sit at one of the addresses given.
template <class R>
std::size_t made_on_new_thread(std::size_t n, const std::set<const void*>& among) {
  std::size_t found = 0;
  std::thread t([&] {
    std::vector<std::unique_ptr<R>> mine;
    for (std::size_t i = 0; i < n; ++i) mine.push_back(std::make_unique<R>(9));
    for (const auto& p : mine) found += among.count(p.get());
  });
  t.join();
  return found;
}

}  // namespace

TEST_CASE("recipe blocks are distinct, aligned and intact across chunks and reuse", "[kernel][memory]") {
  std::vector<Any> v = many(3000, 1);  // several 64 KiB chunks
  CHECK(v.size() == 30000);
  CHECK(all_good(v));
  std::set<const void*> addresses;
  for (const Any& a : v) addresses.insert(a.p.get());
  CHECK(addresses.size() == v.size());
  // Release every other one, make as many again (from the free lists), check everything.
  for (std::size_t i = 0; i < v.size(); i += 2) v[i].p.reset();
  std::vector<Any> w = many(1500, 7);
  for (std::size_t i = 0; i < v.size(); i += 2) v[i] = std::move(w[i / 2]);
  CHECK(all_good(v));
  addresses.clear();
  for (const Any& a : v) addresses.insert(a.p.get());
  CHECK(addresses.size() == v.size());
}

TEST_CASE("a released recipe block is the next one of its size", "[kernel][memory]") {
  auto a = std::make_unique<Padded<40>>(3);
  const void* where = a.get();
  a.reset();
  auto b = std::make_unique<Padded<36>>(4);  // with the base's 24 bytes, both are 64-byte blocks
  if (kPooled) CHECK(static_cast<const void*>(b.get()) == where);
  CHECK(b->intact(4));
}

TEST_CASE("recipe blocks of an ended thread are handed on; recipes may die on another thread", "[kernel][memory]") {
  // 80-byte blocks: no other thread of the tests makes any, so the shared depot's list of that
  // class holds only these.
  using R = Padded<52>;
  static_assert(sizeof(R) == 80);
  std::vector<std::unique_ptr<R>> kept;
  std::set<const void*> freed_there;
  std::thread t1([&] {
    std::vector<std::unique_ptr<R>> mine;
    for (int i = 0; i < 1000; ++i) mine.push_back(std::make_unique<R>(static_cast<unsigned char>(i)));
    for (int i = 0; i < 1000; ++i) {
      if (i % 2 == 0) {
        freed_there.insert(mine[i].get());
        mine[i].reset();
      } else {
        kept.push_back(std::move(mine[i]));
      }
    }
  });
  t1.join();
  bool intact = true;
  for (std::size_t i = 0; i < kept.size(); ++i) intact = intact && kept[i]->intact(static_cast<unsigned char>(2 * i + 1));
  CHECK(intact);
  kept.clear();  // released on this thread: onto this thread's list
  if (kPooled) CHECK(made_on_new_thread<R>(500, freed_there) == 500);  // all the first thread's released blocks
}

TEST_CASE("recipe blocks released by a thread that made none are handed on when it ends", "[kernel][memory]") {
  using R = Padded<60>;  // 88-byte blocks: no other thread of the tests makes any
  static_assert(sizeof(R) == 88);
  std::vector<std::unique_ptr<R>> made;
  std::set<const void*> where;
  for (int i = 0; i < 300; ++i) {
    made.push_back(std::make_unique<R>(1));
    where.insert(made.back().get());
  }
  std::thread destroyer([&] { made.clear(); });  // only releases
  destroyer.join();
  if (kPooled) CHECK(made_on_new_thread<R>(300, where) == 300);
}

TEST_CASE("an arrangement built on one thread is used and destroyed on another", "[kernel][memory]") {
  std::vector<CurveRecord> curves;
  for (int i = 0; i < 40; ++i) {
    const double y = i * 0.37;
    curves.emplace_back(Segment{{-1.0 + 0.01 * i, y}, {10.0, 15.0 - y}});
    curves.emplace_back(Segment{{0.5 * i, -3.0}, {0.25 * i + 1, 20.0}});
  }
  Arrangement a;
  std::thread t([&] { a = build_arrangement(curves).value(); });
  t.join();
  CHECK(a.validate().empty());
  CHECK(a.number_of_vertices() > 1000);  // its points are mostly crossings, each with a recipe
  Arrangement b = build_arrangement(curves).value();  // here, reusing nothing of the ended thread's lists
  CHECK(a.number_of_vertices() == b.number_of_vertices());
  CHECK(a.number_of_faces() == b.number_of_faces());
  a = Arrangement();
}
