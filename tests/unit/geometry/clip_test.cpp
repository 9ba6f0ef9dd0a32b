// The clipper: acceptance, rejection, each plane, w <= 0, shared edges, user planes, NaN, bounds, lines.

#include "geometry/clip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace swgl::geometry {
namespace {

constexpr int kVaryings = 4;

// Varyings 0..3 hold clipPos itself, so interpolation with the same t keeps them equal to the position.
ClipVertex makeVertex(float x, float y, float z, float w) {
    ClipVertex v{};
    v.clipPos = {x, y, z, w};
    v.eyePos = {x * 2.0f, y * 2.0f, z * 2.0f - 1.0f, 1.0f};
    v.varyings[0] = x;
    v.varyings[1] = y;
    v.varyings[2] = z;
    v.varyings[3] = w;
    v.edgeFlag = true;
    return v;
}

float distanceTo(const ClipVertex& v, int plane) {
    return dot(v.clipPos, kViewVolumePlanes[plane]);
}

bool sameBits(const ClipVertex& a, const ClipVertex& b) {
    return std::memcmp(&a.clipPos, &b.clipPos, sizeof a.clipPos) == 0 &&
           std::memcmp(&a.eyePos, &b.eyePos, sizeof a.eyePos) == 0 &&
           std::memcmp(a.varyings, b.varyings, sizeof(float) * kVaryings) == 0;
}

int clip(const ClipVertex* in, int count, const ClipPlanes& planes, ClipVertex* out) {
    return clipPolygon(in, count, planes, kVaryings, out, kMaxClippedTriangleVertices);
}

void expectInsideAndFinite(const ClipVertex* polygon, int count, float tolerance) {
    for (int i = 0; i < count; ++i) {
        for (int c = 0; c < 4; ++c)
            ASSERT_TRUE(std::isfinite(polygon[i].clipPos[c]));
        EXPECT_GT(polygon[i].clipPos.w, 0.0f);
        for (int plane = 0; plane < kViewVolumePlaneCount; ++plane)
            EXPECT_GE(distanceTo(polygon[i], plane), -tolerance * polygon[i].clipPos.w);
    }
}

TEST(ClipCodes, BitsFollowGalliumPlaneOrder) {
    const ClipPlanes planes;
    EXPECT_EQ(clipCodes(makeVertex(0, 0, 0, 1), planes), 0u);
    EXPECT_EQ(clipCodes(makeVertex(2, 0, 0, 1), planes), 1u << 0);
    EXPECT_EQ(clipCodes(makeVertex(-2, 0, 0, 1), planes), 1u << 1);
    EXPECT_EQ(clipCodes(makeVertex(0, 2, 0, 1), planes), 1u << 2);
    EXPECT_EQ(clipCodes(makeVertex(0, -2, 0, 1), planes), 1u << 3);
    EXPECT_EQ(clipCodes(makeVertex(0, 0, -2, 1), planes), 1u << 4);
    EXPECT_EQ(clipCodes(makeVertex(0, 0, 2, 1), planes), 1u << 5);
    EXPECT_EQ(clipCodes(makeVertex(1, -1, 1, 1), planes), 0u); // on the boundary is inside
    EXPECT_EQ(clipCodes(makeVertex(0, 0, 0, 0), planes), kDegenerateCode);
    EXPECT_NE(clipCodes(makeVertex(0, 0, 0, -1), planes) & kViewVolumeCodes, 0u); // w < 0 is outside
}

// The view-volume bits against each plane's distance as planeDistance defines it (clip.h: a NaN or -inf
// distance is outside), for positions with huge, infinite, NaN and signed-zero components, where the
// plane's zero factors turn inf into NaN.
TEST(ClipCodes, ViewVolumeBitsAreThePlaneDistancesSigns) {
    const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 3.0e38f, -3.0e38f, INFINITY, -INFINITY, NAN};
    std::mt19937 random(99);
    std::uniform_real_distribution<float> any(-3.0f, 3.0f);
    const auto component = [&] { return random() % 3 == 0 ? specials[random() % 10] : any(random); };
    for (int trial = 0; trial < 100000; ++trial) {
        const ClipVertex v = makeVertex(component(), component(), component(), component());
        uint32_t expected = 0;
        for (int plane = 0; plane < kViewVolumePlaneCount; ++plane)
            if (!(dot(v.clipPos, kViewVolumePlanes[plane]) >= 0.0f)) expected |= 1u << plane;
        ASSERT_EQ(clipCodes(v, ClipPlanes{}) & kViewVolumeCodes, expected)
            << v.clipPos.x << " " << v.clipPos.y << " " << v.clipPos.z << " " << v.clipPos.w;
    }
}

TEST(ClipPolygon, InsideTriangleUnchanged) {
    const ClipVertex tri[3] = {makeVertex(-0.5f, -0.5f, 0, 1), makeVertex(0.5f, -0.5f, 0.2f, 1),
                               makeVertex(0, 0.5f, -0.3f, 2)};
    ClipVertex out[kMaxClippedTriangleVertices];
    ASSERT_EQ(clip(tri, 3, ClipPlanes{}, out), 3);
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(sameBits(out[i], tri[i]));
        EXPECT_FALSE(out[i].clipGenerated);
    }
}

TEST(ClipPolygon, OutsideTriangleGone) {
    const ClipVertex tri[3] = {makeVertex(2, 0, 0, 1), makeVertex(3, 1, 0, 1), makeVertex(2.5f, -1, 0, 1)};
    ClipVertex out[kMaxClippedTriangleVertices];
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
}

class CrossingEachPlane : public ::testing::TestWithParam<int> {};

TEST_P(CrossingEachPlane, CutsOneCornerIntoQuad) {
    const int plane = GetParam();
    // Push vertex 0 across `plane` along the plane's inward normal.
    const Vec4 normal = kViewVolumePlanes[plane];
    const Vec4 first = Vec4{-normal.x, -normal.y, -normal.z, 0} * 1.5f + Vec4{0, 0, 0, 1};
    // Spread vertices 1 and 2 sideways so the triangle is not degenerate.
    const Vec4 second = Vec4{0.3f, 0.2f, 0.1f, 1} + Vec4{normal.y, normal.z, normal.x, 0} * 0.4f;
    const Vec4 third = Vec4{-0.2f, -0.3f, -0.1f, 1} - Vec4{normal.z, normal.x, normal.y, 0} * 0.4f;
    auto at = [](Vec4 p) { return makeVertex(p.x, p.y, p.z, p.w); };
    const ClipVertex tri[3] = {at(first), at(second), at(third)};
    ASSERT_EQ(clipCodes(tri[0], ClipPlanes{}), 1u << plane);
    ClipVertex out[kMaxClippedTriangleVertices];
    const int count = clip(tri, 3, ClipPlanes{}, out);
    ASSERT_EQ(count, 4);
    expectInsideAndFinite(out, count, 1e-6f);
    int onPlane = 0;
    for (int i = 0; i < count; ++i) {
        if (!out[i].clipGenerated) continue;
        ++onPlane;
        EXPECT_NEAR(distanceTo(out[i], plane), 0.0f, 1e-6f);
        for (int c = 0; c < 4; ++c)
            EXPECT_FLOAT_EQ(out[i].varyings[c], out[i].clipPos[c]);
    }
    EXPECT_EQ(onPlane, 2);
    // Output order: the generated vertex that starts the edge along the plane has edgeFlag false.
    int hiddenEdges = 0;
    for (int i = 0; i < count; ++i)
        hiddenEdges += !out[i].edgeFlag;
    EXPECT_EQ(hiddenEdges, 1);
}

INSTANTIATE_TEST_SUITE_P(AllViewVolumePlanes, CrossingEachPlane, ::testing::Range(0, kViewVolumePlaneCount));

TEST(ClipPolygon, NearPlaneWithVertexBehindEye) {
    // Vertex 2 is behind the eye (w < 0): what is left must be in front of it, finite and inside.
    const ClipVertex tri[3] = {makeVertex(-0.5f, -0.5f, 0.5f, 1), makeVertex(0.5f, -0.5f, 0.5f, 1),
                               makeVertex(0.0f, 0.5f, 1.0f, -1)};
    ClipVertex out[kMaxClippedTriangleVertices];
    const int count = clip(tri, 3, ClipPlanes{}, out);
    ASSERT_GE(count, 3);
    expectInsideAndFinite(out, count, 1e-6f);
}

TEST(ClipPolygon, AllBehindEyeIsGone) {
    const ClipVertex tri[3] = {makeVertex(0, 0, 0.5f, -1), makeVertex(1, 0, 0.5f, -2),
                               makeVertex(0, 1, 0.2f, -1)};
    ClipVertex out[kMaxClippedTriangleVertices];
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
}

// Finds the clipper-made vertex on the near plane and checks it bit for bit against gallium's rule:
// start from the endpoint nearer the plane and take t = its distance / (its distance - the other's).
void expectNearPlaneVertex(const ClipVertex& inside, const ClipVertex& outside, bool outsideIsBase) {
    const ClipVertex tri[3] = {inside, outside, makeVertex(-0.3f, 0.2f, 0.1f, 1.0f)};
    ClipVertex out[kMaxClippedTriangleVertices];
    const int count = clip(tri, 3, ClipPlanes{}, out);
    ASSERT_EQ(count, 4);
    const float dIn = distanceTo(inside, 4), dOut = distanceTo(outside, 4);
    ASSERT_EQ(-dOut < dIn, outsideIsBase);
    const ClipVertex& base = outsideIsBase ? outside : inside;
    const ClipVertex& other = outsideIsBase ? inside : outside;
    const float dBase = outsideIsBase ? dOut : dIn, dOther = outsideIsBase ? dIn : dOut;
    const float t = dBase / (dBase - dOther);
    const Vec4 expected = lerp(base.clipPos, other.clipPos, t);
    // Double reference: the exact point on z + w = 0.
    const double tExact = double(dIn) / (double(dIn) - double(dOut));
    const double exactX = inside.clipPos.x + tExact * (double(outside.clipPos.x) - inside.clipPos.x);
    const ClipVertex* found = nullptr;
    for (int i = 0; i < count; ++i)
        if (out[i].clipGenerated && std::memcmp(&out[i].clipPos, &expected, sizeof expected) == 0)
            found = &out[i];
    ASSERT_NE(found, nullptr);
    EXPECT_NEAR(found->clipPos.x, exactX, 1e-6);
    EXPECT_NEAR(found->clipPos.z + found->clipPos.w, 0.0f, 1e-6f);
}

TEST(ClipPolygon, NearPlaneIntersectionFollowsGalliumRule) {
    const ClipVertex inside = makeVertex(0.2f, 0.1f, 0.3f, 1.0f);              // z + w = 1.3
    expectNearPlaneVertex(inside, makeVertex(0.1f, 0.2f, -3.0f, 1.5f), false); // z + w = -1.5: far side
    expectNearPlaneVertex(inside, makeVertex(0.1f, 0.2f, -1.6f, 1.5f), true);  // z + w = -0.1: near side
}

TEST(ClipPolygon, SharedEdgeGivesIdenticalVertices) {
    // Two triangles share the edge p - q, which crosses x = w; they walk it in opposite directions.
    const ClipVertex p = makeVertex(0.3f, -0.7f, 0.1f, 1.0f);
    const ClipVertex q = makeVertex(1.9f, 0.6f, -0.2f, 1.3f);
    const ClipVertex r = makeVertex(-0.4f, 0.5f, 0.0f, 1.1f);
    const ClipVertex s = makeVertex(0.2f, -0.9f, 0.3f, 0.9f);
    const ClipVertex first[3] = {p, q, r};
    const ClipVertex second[3] = {q, p, s};
    ClipVertex outFirst[kMaxClippedTriangleVertices], outSecond[kMaxClippedTriangleVertices];
    const int countFirst = clip(first, 3, ClipPlanes{}, outFirst);
    const int countSecond = clip(second, 3, ClipPlanes{}, outSecond);
    ASSERT_EQ(countFirst, 4);
    ASSERT_EQ(countSecond, 4);
    int matches = 0;
    for (int i = 0; i < countFirst; ++i)
        for (int j = 0; j < countSecond; ++j)
            if (outFirst[i].clipGenerated && outSecond[j].clipGenerated &&
                sameBits(outFirst[i], outSecond[j]))
                ++matches;
    EXPECT_EQ(matches, 1);
}

TEST(ClipPolygon, SharedEdgesBitIdenticalOnRandomPairs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-2.5f, 2.5f), wValue(0.5f, 2.0f);
    std::uniform_real_distribution<float> insideCoord(-0.4f, 0.4f);
    // varyings[0] is 1 on p and q and 0 elsewhere, so it stays exactly 1 only on the edge p - q.
    auto edgeVertex = [&](float onEdge, bool inside) {
        ClipVertex v = inside ? makeVertex(insideCoord(rng), insideCoord(rng), insideCoord(rng), 1.0f)
                              : makeVertex(coord(rng), coord(rng), coord(rng), wValue(rng));
        v.varyings[0] = onEdge;
        return v;
    };
    int checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const ClipVertex p = edgeVertex(1, false), q = edgeVertex(1, false);
        const ClipVertex r = edgeVertex(0, true), s = edgeVertex(0, true);
        const ClipVertex first[3] = {p, q, r}, second[3] = {q, p, s};
        ClipVertex a[kMaxClippedTriangleVertices], b[kMaxClippedTriangleVertices];
        const int na = clip(first, 3, ClipPlanes{}, a), nb = clip(second, 3, ClipPlanes{}, b);
        for (int i = 0; i < na; ++i) {
            if (!a[i].clipGenerated || a[i].varyings[0] != 1.0f) continue;
            bool found = false;
            for (int j = 0; j < nb; ++j)
                found |= b[j].clipGenerated && sameBits(a[i], b[j]);
            EXPECT_TRUE(found) << "trial " << trial;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(ClipPolygon, UserPlaneInEyeSpaceAndClipSpace) {
    const ClipVertex tri[3] = {makeVertex(-0.5f, -0.5f, 0, 1), makeVertex(0.5f, -0.5f, 0, 1),
                               makeVertex(0, 0.5f, 0, 1)};
    ClipPlanes planes;
    planes.enabledUserPlanes = 1u << 2;
    planes.userPlanes[2] = {-1, 0, 0, 0}; // eye x <= 0, i.e. clip x <= 0 for makeVertex
    ClipVertex out[kMaxClippedTriangleVertices];
    int count = clip(tri, 3, planes, out);
    ASSERT_EQ(count, 4);
    int shownAlongPlane = 0;
    for (int i = 0; i < count; ++i) {
        EXPECT_LE(out[i].eyePos.x, 1e-6f);
        if (out[i].clipGenerated && out[i].edgeFlag) ++shownAlongPlane;
    }
    EXPECT_EQ(shownAlongPlane, 2); // user planes show their edge; the other new vertex keeps the cut edge's
    planes.userPlaneSpace = UserPlaneSpace::Clip;
    planes.userPlanes[2] = {0, -1, 0, 0}; // clip y <= 0
    count = clip(tri, 3, planes, out);
    ASSERT_EQ(count, 4);
    for (int i = 0; i < count; ++i)
        EXPECT_LE(out[i].clipPos.y, 1e-6f);
    EXPECT_EQ(clipCodes(makeVertex(0, 0.5f, 0, 1), planes), 1u << (kUserPlaneCodeShift + 2));
}

TEST(ClipPolygon, NanAndInfinityAreDropped) {
    ClipVertex tri[3] = {makeVertex(-0.5f, -0.5f, 0, 1), makeVertex(0.5f, -0.5f, 0, 1),
                         makeVertex(0, NAN, 0, 1)};
    EXPECT_NE(clipCodes(tri[2], ClipPlanes{}), 0u);
    ClipVertex out[kMaxClippedTriangleVertices];
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
    tri[2] = makeVertex(INFINITY, 0, 0, 1);
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
    tri[2] = makeVertex(0, 0, 0, NAN);
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
}

TEST(ClipPolygon, DegenerateOriginVertexIsDropped) {
    const ClipVertex tri[3] = {makeVertex(-0.5f, -0.5f, 0, 1), makeVertex(0.5f, -0.5f, 0, 1),
                               makeVertex(0, 0, 0, 0)};
    ClipVertex out[kMaxClippedTriangleVertices];
    EXPECT_EQ(clip(tri, 3, ClipPlanes{}, out), 0);
}

TEST(ClipPolygon, OutputBoundWithTwelvePlanes) {
    // A huge triangle around the origin, cut by the view volume and six user planes at odd angles.
    ClipPlanes planes;
    planes.enabledUserPlanes = 0x3f;
    planes.userPlaneSpace = UserPlaneSpace::Clip;
    for (int j = 0; j < kMaxUserClipPlanes; ++j) {
        const float angle = 0.5f + 1.047f * j;
        planes.userPlanes[j] = {-std::cos(angle), -std::sin(angle), 0.0f, 0.95f};
    }
    const ClipVertex tri[3] = {makeVertex(-30, -20, 0.1f, 1), makeVertex(30, -20, -0.1f, 1),
                               makeVertex(0, 40, 0, 1)};
    ClipVertex out[kMaxClippedTriangleVertices];
    const int count = clip(tri, 3, planes, out);
    EXPECT_GT(count, 6);
    EXPECT_LE(count, kMaxClippedTriangleVertices);
    expectInsideAndFinite(out, count, 1e-5f);

    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coord(-5.0f, 5.0f), wValue(-1.0f, 3.0f);
    for (int trial = 0; trial < 3000; ++trial) {
        ClipVertex random[3];
        for (ClipVertex& v : random)
            v = makeVertex(coord(rng), coord(rng), coord(rng), wValue(rng));
        const int n = clip(random, 3, planes, out);
        ASSERT_LE(n, kMaxClippedTriangleVertices);
        expectInsideAndFinite(out, n, 1e-4f);
    }
}

TEST(ClipPolygon, RefusesWhenOutputDoesNotFit) {
    const ClipVertex tri[3] = {makeVertex(-3, -3, 0, 1), makeVertex(3, -3, 0, 1), makeVertex(0, 3, 0, 1)};
    ClipVertex out[4];
    EXPECT_EQ(clipPolygon(tri, 3, ClipPlanes{}, kVaryings, out, 4), 0);
}

TEST(ClipLine, InsideUnchangedOutsideGone) {
    ClipVertex a = makeVertex(-0.5f, 0, 0, 1), b = makeVertex(0.5f, 0.2f, 0, 1);
    const ClipVertex originalA = a;
    EXPECT_TRUE(clipLine(a, b, ClipPlanes{}, kVaryings));
    EXPECT_TRUE(sameBits(a, originalA));
    a = makeVertex(2, 0, 0, 1);
    b = makeVertex(3, 0, 0, 1);
    EXPECT_FALSE(clipLine(a, b, ClipPlanes{}, kVaryings));
    // Outside different planes and missing the volume: x > w at one end, y > w at the other.
    a = makeVertex(3, 0.5f, 0, 1);
    b = makeVertex(0.5f, 3, 0, 1);
    EXPECT_FALSE(clipLine(a, b, ClipPlanes{}, kVaryings));
}

TEST(ClipLine, CrossingIsCutAtThePlanes) {
    ClipVertex a = makeVertex(-3, 0, 0, 1), b = makeVertex(3, 0.5f, 0, 1);
    ASSERT_TRUE(clipLine(a, b, ClipPlanes{}, kVaryings));
    EXPECT_NEAR(a.clipPos.x, -1.0f, 1e-6f);
    EXPECT_NEAR(b.clipPos.x, 1.0f, 1e-6f);
    EXPECT_NEAR(b.clipPos.y, 0.25f + 0.5f / 6.0f, 1e-6f); // y(t) along the original segment
    EXPECT_FLOAT_EQ(b.varyings[1], b.clipPos.y);
    EXPECT_TRUE(a.clipGenerated && b.clipGenerated);
    // Behind the eye at one end.
    a = makeVertex(0, 0, 0.5f, 1);
    b = makeVertex(0, 0, 0.5f, -1);
    ASSERT_TRUE(clipLine(a, b, ClipPlanes{}, kVaryings));
    EXPECT_GT(b.clipPos.w, 0.0f);
    EXPECT_NEAR(b.clipPos.z, b.clipPos.w, 1e-6f); // stopped at the far plane z = w first
}

TEST(ClipLine, NanDropped) {
    ClipVertex a = makeVertex(NAN, 0, 0, 1), b = makeVertex(0.5f, 0, 0, 1);
    EXPECT_FALSE(clipLine(a, b, ClipPlanes{}, kVaryings));
}

TEST(ClipPoint, DrawnOnlyInside) {
    ClipPlanes planes;
    EXPECT_TRUE(pointVisible(makeVertex(0.9f, -0.9f, 0.9f, 1), planes));
    EXPECT_FALSE(pointVisible(makeVertex(1.1f, 0, 0, 1), planes));
    EXPECT_FALSE(pointVisible(makeVertex(0, 0, 0, 0), planes));
    EXPECT_FALSE(pointVisible(makeVertex(NAN, 0, 0, 1), planes));
    planes.enabledUserPlanes = 1;
    planes.userPlanes[0] = {0, 0, 0, -1}; // everything outside
    EXPECT_FALSE(pointVisible(makeVertex(0, 0, 0, 1), planes));
}

} // namespace
} // namespace swgl::geometry
