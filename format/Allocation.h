// Where the decoder core's memory comes from. The C API lets a caller route every allocation
// whose size depends on the input or output through its own allocator, under a byte limit it
// sets (mrmesh_decoder.h). Containers of the core use HookedAllocator, which captures, when
// the container is made, the hook of the innermost AllocationScope active on this thread (or
// none: operator new, as a std::vector would). The scope is thread-local and exists only
// during a C API call, so there is no global state and decoders on other threads are
// unaffected; a container keeps its hook for life, so it frees where it allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <type_traits>
#include <vector>

namespace mrmesh::format {

struct AllocationHook {
    void* (*allocate)(void* user, std::size_t size) = nullptr; // null: operator new
    void (*deallocate)(void* user, void* pointer, std::size_t size) = nullptr;
    void* user = nullptr;
    std::uint64_t limit = std::numeric_limits<std::uint64_t>::max(); // bytes held at once
    std::uint64_t inUse = 0;
    std::uint64_t peak = 0;
    std::uint64_t refused = 0; // allocations refused (limit or allocator), to tell OOM apart
};

// Makes `hook` the current one of this thread until destroyed (scopes nest).
class AllocationScope {
  public:
    explicit AllocationScope(AllocationHook* hook) noexcept : previous_(current_) { current_ = hook; }
    ~AllocationScope() { current_ = previous_; }
    AllocationScope(const AllocationScope&) = delete;
    AllocationScope& operator=(const AllocationScope&) = delete;
    static AllocationHook* current() noexcept { return current_; }

  private:
    AllocationHook* previous_;
    static inline thread_local AllocationHook* current_ = nullptr;
};

// Throws std::bad_alloc past the hook's limit or when its allocator returns null; the core
// turns that into LimitExceeded ("out of memory") at its boundary.
template <class T> struct HookedAllocator {
    using value_type = T;
    using propagate_on_container_move_assignment = std::true_type;
    using propagate_on_container_swap = std::true_type;
    using is_always_equal = std::false_type;

    AllocationHook* hook = AllocationScope::current();

    HookedAllocator() noexcept = default;
    template <class U> HookedAllocator(const HookedAllocator<U>& other) noexcept : hook(other.hook) {}

    T* allocate(std::size_t n) {
        if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_alloc();
        const std::size_t bytes = n * sizeof(T);
        if (!hook) return static_cast<T*>(::operator new(bytes));
        void* p = nullptr;
        if (bytes <= hook->limit - hook->inUse)
            p = hook->allocate ? hook->allocate(hook->user, bytes) : ::operator new(bytes, std::nothrow);
        if (!p) {
            ++hook->refused;
            throw std::bad_alloc();
        }
        hook->inUse += bytes;
        if (hook->inUse > hook->peak) hook->peak = hook->inUse;
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        const std::size_t bytes = n * sizeof(T);
        if (!hook) {
            ::operator delete(p);
            return;
        }
        if (hook->deallocate)
            hook->deallocate(hook->user, p, bytes);
        else if (!hook->allocate)
            ::operator delete(p);
        hook->inUse -= bytes;
    }
    template <class U> bool operator==(const HookedAllocator<U>& o) const noexcept { return hook == o.hook; }
    template <class U> bool operator!=(const HookedAllocator<U>& o) const noexcept { return hook != o.hook; }
};

template <class T> using Vector = std::vector<T, HookedAllocator<T>>;

} // namespace mrmesh::format
