#pragma once
/*---------------------------------------------------------------------------*\
Description
    Run-time values to compile-time constants: the pair loops are compiled for
    the terms a case switches on (the dimension, artificial stress, the kernel
    correction), and one call picks the variant.

Usage
    withConstants<2, 2, 3>({dim == 3, as, k}, [&](auto is3, auto as, auto k) {
        loop<is3 ? 3 : 2, as, k>(...);  // is3, as, k: std::integral_constant<int, ...>
    });
    Each value must lie in [0, N) of its place; one outside is an error.
\*---------------------------------------------------------------------------*/
#include <array>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace sgf {

namespace detail {
template <int N, int I, class F> void constantFor(int v, F&& f) {
    if constexpr (I < N) {
        if (v == I)
            f(std::integral_constant<int, I>{});
        else
            constantFor<N, I + 1>(v, std::forward<F>(f));
    } else {
        throw std::logic_error("withConstants: value out of range");
    }
}
template <int N, int... Ns, class F, class... Cs> void withConstantsFrom(const int* v, F&& f, Cs... done) {
    constantFor<N, 0>(v[0], [&](auto c) {
        if constexpr (sizeof...(Ns) == 0)
            f(done..., c);
        else
            withConstantsFrom<Ns...>(v + 1, f, done..., c);
    });
}
} // namespace detail

/// f(integral_constant<int, v0>, integral_constant<int, v1>, ...) with v_k in [0, N_k).
template <int... Ns, class F> void withConstants(const std::array<int, sizeof...(Ns)>& values, F&& f) {
    detail::withConstantsFrom<Ns...>(values.data(), std::forward<F>(f));
}

} // namespace sgf
