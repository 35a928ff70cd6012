#pragma once
// Small value types used everywhere: a 3-vector and a symmetric 3x3 tensor.
// 2-D (plane strain) runs keep z = 0 in vectors and the full 3x3 stress.
#include <cmath>

namespace sgf {

struct Vec3 {
    double x = 0, y = 0, z = 0;
    constexpr Vec3() = default;
    constexpr Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
    double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    Vec3& operator+=(const Vec3& o) {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    Vec3& operator-=(const Vec3& o) {
        x -= o.x;
        y -= o.y;
        z -= o.z;
        return *this;
    }
    Vec3& operator*=(double s) {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
};
inline Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
inline Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return a *= s; }
inline Vec3 operator*(Vec3 a, double s) { return a *= s; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double mag2(const Vec3& a) { return dot(a, a); }
inline double mag(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Symmetric tensor in OpenFOAM's component order: xx xy xz yy yz zz.
struct SymmTensor {
    double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    constexpr SymmTensor() = default;
    constexpr SymmTensor(double a, double b, double c, double d, double e, double f)
        : xx(a), xy(b), xz(c), yy(d), yz(e), zz(f) {}
    static constexpr SymmTensor identity() { return {1, 0, 0, 1, 0, 1}; }
    double tr() const { return xx + yy + zz; }
    SymmTensor& operator+=(const SymmTensor& o) {
        xx += o.xx;
        xy += o.xy;
        xz += o.xz;
        yy += o.yy;
        yz += o.yz;
        zz += o.zz;
        return *this;
    }
    SymmTensor& operator-=(const SymmTensor& o) {
        xx -= o.xx;
        xy -= o.xy;
        xz -= o.xz;
        yy -= o.yy;
        yz -= o.yz;
        zz -= o.zz;
        return *this;
    }
    SymmTensor& operator*=(double s) {
        xx *= s;
        xy *= s;
        xz *= s;
        yy *= s;
        yz *= s;
        zz *= s;
        return *this;
    }
    double operator()(int i, int j) const {
        static constexpr int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
        const double* c = &xx;
        return c[idx[i][j]];
    }
};
inline SymmTensor operator+(SymmTensor a, const SymmTensor& b) { return a += b; }
inline SymmTensor operator-(SymmTensor a, const SymmTensor& b) { return a -= b; }
inline SymmTensor operator*(double s, SymmTensor a) { return a *= s; }
inline SymmTensor dev(const SymmTensor& a) {
    const double p = a.tr() / 3.0;
    return {a.xx - p, a.xy, a.xz, a.yy - p, a.yz, a.zz - p};
}
/// Double contraction a:b.
inline double ddot(const SymmTensor& a, const SymmTensor& b) {
    return a.xx * b.xx + a.yy * b.yy + a.zz * b.zz + 2 * (a.xy * b.xy + a.xz * b.xz + a.yz * b.yz);
}
/// sigma . v
inline Vec3 dot(const SymmTensor& s, const Vec3& v) {
    return {s.xx * v.x + s.xy * v.y + s.xz * v.z, s.xy * v.x + s.yy * v.y + s.yz * v.z,
            s.xz * v.x + s.yz * v.y + s.zz * v.z};
}

/// Mirror image R s R of a tensor across a plane of unit normal n, R = I - 2 n n.
inline SymmTensor mirror(const SymmTensor& s, const Vec3& n) {
    const Vec3 sn = dot(s, n);
    const double snn = dot(n, sn);
    auto c = [&](int a, int b) { return s(a, b) - 2.0 * (n[a] * sn[b] + sn[a] * n[b]) + 4.0 * snn * n[a] * n[b]; };
    return {c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)};
}

} // namespace sgf
