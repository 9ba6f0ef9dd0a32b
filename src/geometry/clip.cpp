// The clipper: Sutherland-Hodgman over a list of planes for polygons, Liang-Barsky for lines, following
// gallium's draw_pipe_clip.c (the clipper llvmpipe uses, with no guard band for desktop GL) so that the
// vertices it makes carry the same bits as Mesa's.

#include "geometry/clip.h"

#include <bit>
#include <cmath>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace swgl::geometry {

namespace {

// Every pass adds at most two vertices to a convex polygon; near-degenerate input can make more sign
// changes, so the pool has slack and running out drops the primitive (as gallium does).
constexpr int kGeneratedCapacity = 2 * kMaxClipPlanes + 6;
constexpr int kListCapacity = kMaxClipInputVertices + 2 * kMaxClipPlanes;

bool isUserPlane(int plane) {
    return plane >= kViewVolumePlaneCount;
}

// Signed distance of `v` from plane `plane` (code-bit numbering), >= 0 inside.
float planeDistance(const ClipVertex& v, const ClipPlanes& planes, int plane) {
    if (!isUserPlane(plane)) return dot(v.clipPos, kViewVolumePlanes[plane]);
    const Vec4& position = planes.userPlaneSpace == UserPlaneSpace::Eye ? v.eyePos : v.clipPos;
    return dot(position, planes.userPlanes[plane - kViewVolumePlaneCount]);
}

// gallium drops a primitive as soon as a distance it needs is NaN or infinite.
bool usable(float distance) {
    return std::isfinite(distance);
}

ClipVertex interpolate(const ClipVertex& from, const ClipVertex& to, float t, int numVaryings) {
    ClipVertex result;
    result.clipPos = lerp(from.clipPos, to.clipPos, t);
    result.eyePos = lerp(from.eyePos, to.eyePos, t);
    for (int i = 0; i < numVaryings; ++i)
        result.varyings[i] = lerp(from.varyings[i], to.varyings[i], t);
    for (int i = numVaryings; i < kMaxVaryings; ++i)
        result.varyings[i] = 0.0f;
    result.edgeFlag = from.edgeFlag;
    result.clipGenerated = true;
    return result;
}

// The point where edge (inside, outside) meets the plane. gallium starts from the endpoint nearer the
// plane (the inside one on a tie) and measures t from it; the result depends only on the unordered pair,
// so both polygons sharing the edge get the same bits whichever way they walk it.
ClipVertex intersect(const ClipVertex& inside, const ClipVertex& outside, float insideDistance,
                     float outsideDistance, int numVaryings) {
    if (-outsideDistance < insideDistance) {
        const float t = outsideDistance / (outsideDistance - insideDistance);
        return interpolate(outside, inside, t, numVaryings);
    }
    const float t = insideDistance / (insideDistance - outsideDistance);
    return interpolate(inside, outside, t, numVaryings);
}

struct VertexPool {
    ClipVertex vertices[kGeneratedCapacity];
    int used = 0;
    ClipVertex* take() { return used < kGeneratedCapacity ? &vertices[used++] : nullptr; }
};

struct PlanePass {
    const ClipPlanes& planes;
    int plane;
    int numVaryings;
    VertexPool& pool;

    // Clips `in` (n vertices) into `out`; returns the new count, or -1 to drop the primitive.
    int run(const ClipVertex* const* in, int n, const ClipVertex** out) const {
        const ClipVertex* previous = in[0];
        float previousDistance = planeDistance(*previous, planes, plane);
        if (!usable(previousDistance)) return -1;
        int outCount = 0;
        for (int i = 1; i <= n; ++i) {
            const ClipVertex* current = in[i % n];
            const float distance = planeDistance(*current, planes, plane);
            if (!usable(distance)) return -1;
            const bool previousInside = previousDistance >= 0.0f;
            if (previousInside && !push(out, outCount, previous)) return -1;
            const bool crosses = previousInside ? distance < 0.0f : distance >= 0.0f;
            if (crosses && !pushIntersection(out, outCount, *previous, *current, previousDistance, distance))
                return -1;
            previous = current;
            previousDistance = distance;
        }
        return outCount;
    }

    static bool push(const ClipVertex** out, int& count, const ClipVertex* v) {
        if (count >= kListCapacity) return false;
        out[count++] = v;
        return true;
    }

    bool pushIntersection(const ClipVertex** out, int& count, const ClipVertex& previous,
                          const ClipVertex& current, float previousDistance, float distance) const {
        ClipVertex* made = pool.take();
        if (!made) return false;
        const bool leaving = distance < 0.0f;
        if (leaving) {
            *made = intersect(previous, current, previousDistance, distance, numVaryings);
            // The new edge runs along the plane: hidden for the view volume, shown for user planes.
            made->edgeFlag = isUserPlane(plane);
        } else {
            *made = intersect(current, previous, distance, previousDistance, numVaryings);
            // The new vertex starts the remaining part of the cut edge, which keeps that edge's flag.
            made->edgeFlag = previous.edgeFlag;
        }
        return push(out, count, made);
    }
};

uint32_t polygonCodes(const ClipVertex* in, int count, const ClipPlanes& planes) {
    uint32_t codes = 0;
    for (int i = 0; i < count; ++i)
        codes |= clipCodes(in[i], planes);
    return codes;
}

// Bits 0..5 of clipCodes: outside the view-volume planes, planeDistance's products and sums in its
// order, four planes a register where SSE2 is (every vertex is tested, often many per draw).
uint32_t viewVolumeCodes(const Vec4& position) {
#if defined(__SSE2__)
    const auto distances = [&position](int firstPlane) {
        const Vec4* plane = kViewVolumePlanes + firstPlane;
        const auto column = [plane](float Vec4::*component) {
            return _mm_setr_ps(plane[0].*component, plane[1].*component, plane[2].*component,
                               plane[3].*component);
        };
        __m128 sum = _mm_mul_ps(_mm_set1_ps(position.x), column(&Vec4::x));
        sum = _mm_add_ps(sum, _mm_mul_ps(_mm_set1_ps(position.y), column(&Vec4::y)));
        sum = _mm_add_ps(sum, _mm_mul_ps(_mm_set1_ps(position.z), column(&Vec4::z)));
        sum = _mm_add_ps(sum, _mm_mul_ps(_mm_set1_ps(position.w), column(&Vec4::w)));
        // Not inside: not >= 0 (NaN included).
        return uint32_t(_mm_movemask_ps(_mm_cmpnge_ps(sum, _mm_setzero_ps())));
    };
    static_assert(kViewVolumePlaneCount == 6);
    // Planes 2..5 in the second register; 2 and 3 are the first register's too, the same bits.
    return distances(0) | distances(2) << 2;
#else
    uint32_t codes = 0;
    for (int plane = 0; plane < kViewVolumePlaneCount; ++plane)
        if (!(dot(position, kViewVolumePlanes[plane]) >= 0.0f)) codes |= 1u << plane;
    return codes;
#endif
}

} // namespace

uint32_t clipCodes(const ClipVertex& v, const ClipPlanes& planes) {
    uint32_t codes = viewVolumeCodes(v.clipPos);
    for (int user = 0; planes.enabledUserPlanes != 0 && user < kMaxUserClipPlanes; ++user) {
        const int plane = kViewVolumePlaneCount + user;
        if ((planes.enabledUserPlanes >> user & 1u) && !(planeDistance(v, planes, plane) >= 0.0f))
            codes |= 1u << plane;
    }
    // Inside every view-volume plane with w <= 0 is only possible at the origin, (0, 0, 0, 0).
    if ((codes & kViewVolumeCodes) == 0 && !(v.clipPos.w > 0.0f)) codes |= kDegenerateCode;
    return codes;
}

int clipPolygon(const ClipVertex* in, int count, const ClipPlanes& planes, int numVaryings, ClipVertex* out,
                int maxOut) {
    if (count < 3 || count > kMaxClipInputVertices) return 0;
    uint32_t pending = polygonCodes(in, count, planes);
    if (pending & kDegenerateCode) return 0;

    VertexPool pool;
    const ClipVertex* lists[2][kListCapacity];
    const ClipVertex** current = lists[0];
    const ClipVertex** next = lists[1];
    for (int i = 0; i < count; ++i)
        current[i] = &in[i];
    int n = count;
    while (pending != 0 && n >= 3) {
        const int plane = std::countr_zero(pending);
        pending &= pending - 1;
        n = PlanePass{planes, plane, numVaryings, pool}.run(current, n, next);
        if (n < 0) return 0;
        std::swap(current, next);
    }
    if (n < 3 || n > maxOut) return 0;
    for (int i = 0; i < n; ++i)
        out[i] = *current[i];
    return n;
}

bool clipLine(ClipVertex& a, ClipVertex& b, const ClipPlanes& planes, int numVaryings) {
    const uint32_t codesA = clipCodes(a, planes);
    const uint32_t codesB = clipCodes(b, planes);
    if ((codesA | codesB) & kDegenerateCode) return false;
    if (codesA & codesB) return false;
    uint32_t pending = codesA | codesB;
    if (pending == 0) return true;

    // tA, tB: how far each end moves toward the other, as fractions of the original segment.
    float tA = 0.0f, tB = 0.0f;
    while (pending != 0) {
        const int plane = std::countr_zero(pending);
        pending &= pending - 1;
        const float distanceA = planeDistance(a, planes, plane);
        const float distanceB = planeDistance(b, planes, plane);
        if (!usable(distanceA) || !usable(distanceB)) return false;
        if (distanceB < 0.0f) tB = std::fmax(tB, distanceB / (distanceB - distanceA));
        if (distanceA < 0.0f) tA = std::fmax(tA, distanceA / (distanceA - distanceB));
        if (tA + tB >= 1.0f) return false;
    }
    const ClipVertex originalA = a, originalB = b;
    if (codesA) a = interpolate(originalA, originalB, tA, numVaryings);
    if (codesB) b = interpolate(originalB, originalA, tB, numVaryings);
    return true;
}

} // namespace swgl::geometry
