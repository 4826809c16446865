// Force-included in the WebAssembly build (web/wasm/CMakeLists.txt). Debian 12's emscripten
// (3.1.6) ships libc++ 13, which lacks C++20's std::bit_cast (libc++ 14 has it); its clang 14
// has the builtin the real one is made of, so this is the same function.
#pragma once

#ifdef __cplusplus
#include <version>
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 14000 && !defined(__cpp_lib_bit_cast)
#include <type_traits>
namespace std {
template <class To, class From>
requires(sizeof(To) == sizeof(From) && is_trivially_copyable_v<To> &&
         is_trivially_copyable_v<From>) constexpr To bit_cast(const From& from) noexcept {
    return __builtin_bit_cast(To, from);
}
} // namespace std
#endif
#endif
